# A generated home: python -m scenarios.homes.generate --seed 6
# home 0, sub-seed '6:0:0'; layout: hallway east-west.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_6_0
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 1.9, y_m: 0.8, yaw_rad: 0.4726}
  sensor:
    model: Kinect
    height_m: 1.0
    horizontal_fov_deg: 57.0
    vertical_fov_deg: 43.0
    min_range_m: 0.8
    max_range_m: 4.0
    furniture_recognition_range_m: 4.0
    small_object_recognition_range_m: 2.5
rooms:
  - id: hallway
    names: [hall, hallway, passage]
    polygon_m: [[0.0, 0.0], [3.95, 0.0], [3.95, 1.55], [0.0, 1.55]]
  - id: living_room
    names: [living room, lounge, sitting room]
    polygon_m: [[0.0, -4.35], [3.95, -4.35], [3.95, 0.0], [0.0, 0.0]]
doors:
  - id: living_room_door
    between: [hallway, living_room]
    wall_y_m: 0.0
    x_from_m: 1.6
    x_to_m: 2.45
furniture:
  - id: hallway_console_table
    room: hallway
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [0.17, 0.87]
    size_m: [0.3, 1.1]
    front_yaw_rad: 0.0
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [2.86, -3.855]
    size_m: [2.0, 0.95]
    front_yaw_rad: 1.5708
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [2.86, -2.705]
    size_m: [1.05, 0.55]
    front_yaw_rad: 1.5708
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [3.705, -0.9]
    size_m: [0.45, 1.6]
    front_yaw_rad: 3.1416
  - id: living_room_armchair
    room: living_room
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [0.59, -3.905]
    size_m: [0.85, 0.85]
    front_yaw_rad: 1.5708
  - id: living_room_console_table
    room: living_room
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [0.195, -0.83]
    size_m: [0.35, 1.1]
    front_yaw_rad: 0.0
scenarios:
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': living_room_coffee_table
    offset_m: [-0.3, -0.1]
    object_height_m: 0.03
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': living_room_tv_stand
    offset_m: [0.05, 0.35]
    object_height_m: 0.1
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': living_room_console_table
    offset_m: [0.05, -0.3]
    object_height_m: 0.03
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': hallway_console_table
    offset_m: [0.0, 0.0]
    object_height_m: 0.04
distractors: []
