# A generated home: python -m scenarios.homes.generate --seed 9
# home 2, sub-seed '9:2:0'; layout: hallway east-west.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_9_2
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 3.4, y_m: 0.5, yaw_rad: 0.3138}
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
    polygon_m: [[0.0, 0.0], [4.95, 0.0], [4.95, 1.85], [0.0, 1.85]]
  - id: living_room
    names: [sitting room, living room, lounge]
    polygon_m: [[0.0, -4.65], [4.95, -4.65], [4.95, 0.0], [0.0, 0.0]]
doors:
  - id: living_room_door
    between: [hallway, living_room]
    wall_y_m: 0.0
    x_from_m: 0.85
    x_to_m: 1.8
furniture:
  - id: hallway_console_table
    room: hallway
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [0.62, 1.68]
    size_m: [1.1, 0.3]
    front_yaw_rad: -1.5708
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [4.48, -2.01]
    size_m: [0.9, 2.15]
    front_yaw_rad: 3.1416
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [3.405, -2.01]
    size_m: [0.45, 1.1]
    front_yaw_rad: 3.1416
  - id: living_room_end_table_1
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [4.655, -0.61]
    size_m: [0.55, 0.55]
    front_yaw_rad: 3.1416
  - id: living_room_end_table_2
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [4.655, -3.36]
    size_m: [0.55, 0.45]
    front_yaw_rad: 3.1416
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [0.245, -1.65]
    size_m: [0.45, 1.3]
    front_yaw_rad: 0.0
  - id: living_room_armchair
    room: living_room
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [1.92, -4.255]
    size_m: [0.8, 0.75]
    front_yaw_rad: 1.5708
  - id: living_room_side_table
    room: living_room
    category: side table
    names: [side table, small table, little table, table]
    center_m: [2.595, -4.405]
    size_m: [0.45, 0.45]
    front_yaw_rad: 1.5708
scenarios:
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': living_room_end_table_2
    offset_m: [-0.15, -0.1]
    object_height_m: 0.04
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': hallway_console_table
    offset_m: [0.15, 0.0]
    object_height_m: 0.02
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': living_room_end_table_1
    offset_m: [0.0, -0.2]
    object_height_m: 0.05
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': living_room_side_table
    offset_m: [-0.1, 0.1]
    object_height_m: 0.04
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': living_room_coffee_table
    offset_m: [-0.15, 0.05]
    object_height_m: 0.1
distractors:
  - object: plant
    'on': living_room_tv_stand
    offset_m: [0.0, 0.5]
    object_height_m: 0.35
