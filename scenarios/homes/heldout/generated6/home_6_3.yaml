# A generated home: python -m scenarios.homes.generate --seed 6
# home 3, sub-seed '6:3:0'; layout: hallway east-west.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_6_3
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 5.1, y_m: 0.9, yaw_rad: -1.3725}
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
    polygon_m: [[0.0, 0.0], [8.8, 0.0], [8.8, 1.65], [0.0, 1.65]]
  - id: living_room
    names: [family room, living room, den]
    polygon_m: [[0.0, -4.75], [5.0, -4.75], [5.0, 0.0], [0.0, 0.0]]
  - id: study
    names: [office, study, home office]
    polygon_m: [[0.0, 1.65], [3.25, 1.65], [3.25, 4.75], [0.0, 4.75]]
  - id: dining_room
    names: [dining room, diner, eating area]
    polygon_m: [[5.0, -3.45], [8.8, -3.45], [8.8, 0.0], [5.0, 0.0]]
doors:
  - id: living_room_door
    between: [hallway, living_room]
    wall_y_m: 0.0
    x_from_m: 3.95
    x_to_m: 4.8
  - id: study_door
    between: [hallway, study]
    wall_y_m: 1.65
    x_from_m: 1.5
    x_to_m: 2.5
  - id: dining_room_door
    between: [hallway, dining_room]
    wall_y_m: 0.0
    x_from_m: 6.4
    x_to_m: 7.2
furniture:
  - id: hallway_console_table
    room: hallway
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [8.605, 0.87]
    size_m: [0.35, 1.1]
    front_yaw_rad: 3.1416
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [2.8, -4.305]
    size_m: [2.0, 0.85]
    front_yaw_rad: 1.5708
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [2.8, -3.255]
    size_m: [1.15, 0.45]
    front_yaw_rad: 1.5708
  - id: living_room_end_table
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [1.475, -4.48]
    size_m: [0.55, 0.5]
    front_yaw_rad: 1.5708
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [0.88, -0.245]
    size_m: [1.35, 0.45]
    front_yaw_rad: -1.5708
  - id: living_room_armchair
    room: living_room
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [4.555, -2.86]
    size_m: [0.85, 0.8]
    front_yaw_rad: 3.1416
  - id: living_room_side_table
    room: living_room
    category: side table
    names: [side table, small table, little table, table]
    center_m: [4.755, -2.185]
    size_m: [0.45, 0.45]
    front_yaw_rad: 3.1416
  - id: study_desk
    room: study
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [0.345, 2.82]
    size_m: [0.65, 1.2]
    front_yaw_rad: 0.0
  - id: study_chair
    room: study
    category: chair
    names: [chair]
    center_m: [0.995, 2.82]
    size_m: [0.45, 0.45]
    front_yaw_rad: 3.1416
  - id: study_bookshelf
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [0.8, 4.58]
    size_m: [0.95, 0.3]
    front_yaw_rad: -1.5708
  - id: study_armchair
    room: study
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [2.855, 3.76]
    size_m: [0.75, 0.85]
    front_yaw_rad: 3.1416
  - id: study_side_table
    room: study
    category: side table
    names: [side table, small table, little table, table]
    center_m: [3.005, 4.46]
    size_m: [0.45, 0.45]
    front_yaw_rad: 3.1416
  - id: dining_room_dining_table
    room: dining_room
    category: dining table
    names: [dining table, table, kitchen table]
    center_m: [6.84, -2.11]
    size_m: [0.8, 1.4]
    front_yaw_rad: 0.0
  - id: dining_room_chair_1
    room: dining_room
    category: chair
    names: [chair]
    center_m: [6.165, -2.46]
    size_m: [0.45, 0.45]
    front_yaw_rad: 0.0
  - id: dining_room_chair_2
    room: dining_room
    category: chair
    names: [chair]
    center_m: [7.515, -2.46]
    size_m: [0.45, 0.45]
    front_yaw_rad: 3.1416
  - id: dining_room_chair_3
    room: dining_room
    category: chair
    names: [chair]
    center_m: [6.165, -1.76]
    size_m: [0.45, 0.45]
    front_yaw_rad: 0.0
  - id: dining_room_chair_4
    room: dining_room
    category: chair
    names: [chair]
    center_m: [7.515, -1.76]
    size_m: [0.45, 0.45]
    front_yaw_rad: 3.1416
scenarios:
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': living_room_tv_stand
    offset_m: [0.25, -0.05]
    object_height_m: 0.03
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': study_side_table
    offset_m: [-0.1, 0.1]
    object_height_m: 0.04
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': living_room_side_table
    offset_m: [0.1, -0.15]
    object_height_m: 0.05
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': living_room_coffee_table
    offset_m: [0.3, 0.0]
    object_height_m: 0.02
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': living_room_end_table
    offset_m: [-0.1, 0.1]
    object_height_m: 0.03
distractors:
  - object: bowl
    'on': dining_room_dining_table
    offset_m: [0.0, -0.6]
    object_height_m: 0.08
  - object: tissue box
    'on': study_desk
    offset_m: [-0.15, 0.35]
    object_height_m: 0.12
  - object: candle
    'on': hallway_console_table
    offset_m: [0.05, -0.25]
    object_height_m: 0.12
