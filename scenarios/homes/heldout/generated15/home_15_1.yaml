# A generated home: python -m scenarios.homes.generate --seed 15
# home 1, sub-seed '15:1:0'; layout: hallway north-south.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_15_1
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 0.8, y_m: 2.0, yaw_rad: 1.1492}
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
    names: [hallway, hall, corridor]
    polygon_m: [[0.0, 0.0], [1.75, 0.0], [1.75, 4.9], [0.0, 4.9]]
  - id: living_room
    names: [lounge, living room, sitting room]
    polygon_m: [[-4.95, 0.0], [0.0, 0.0], [0.0, 4.9], [-4.95, 4.9]]
doors:
  - id: living_room_door
    between: [hallway, living_room]
    wall_x_m: 0.0
    y_from_m: 2.65
    y_to_m: 3.45
furniture:
  - id: hallway_bookshelf
    room: hallway
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [1.58, 1.33]
    size_m: [0.3, 1.1]
    front_yaw_rad: 3.1416
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [-2.56, 4.455]
    size_m: [2.0, 0.85]
    front_yaw_rad: -1.5708
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [-2.56, 3.38]
    size_m: [1.2, 0.5]
    front_yaw_rad: -1.5708
  - id: living_room_armchair
    room: living_room
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [-4.53, 2.13]
    size_m: [0.8, 0.85]
    front_yaw_rad: 0.0
  - id: living_room_side_table
    room: living_room
    category: side table
    names: [side table, small table, little table, table]
    center_m: [-4.68, 2.83]
    size_m: [0.5, 0.45]
    front_yaw_rad: 0.0
  - id: living_room_bookshelf
    room: living_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [-4.755, 4.45]
    size_m: [0.35, 0.8]
    front_yaw_rad: 0.0
scenarios:
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': living_room_side_table
    offset_m: [0.0, 0.1]
    object_height_m: 0.03
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': living_room_coffee_table
    offset_m: [-0.05, -0.15]
    object_height_m: 0.04
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': living_room_side_table
    offset_m: [0.0, 0.05]
    object_height_m: 0.03
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': living_room_coffee_table
    offset_m: [-0.4, 0.1]
    object_height_m: 0.02
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': living_room_side_table
    offset_m: [-0.1, 0.1]
    object_height_m: 0.05
distractors: []
