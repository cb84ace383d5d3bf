# A generated home: python -m scenarios.homes.generate --seed 4
# home 0, sub-seed '4:0:2'; layout: hallway east-west.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_4_0
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 7.9, y_m: -0.75, yaw_rad: -2.3685}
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
    polygon_m: [[0.0, 0.0], [11.75, 0.0], [11.75, 2.0], [0.0, 2.0]]
  - id: living_room
    names: [sitting room, living room, lounge]
    polygon_m: [[0.0, -3.7], [3.85, -3.7], [3.85, 0.0], [0.0, 0.0]]
  - id: study
    names: [office, study, home office]
    polygon_m: [[3.85, -3.55], [7.2, -3.55], [7.2, 0.0], [3.85, 0.0]]
  - id: dining_room
    names: [dining room, diner, eating area]
    polygon_m: [[7.2, -3.45], [11.75, -3.45], [11.75, 0.0], [7.2, 0.0]]
doors:
  - id: living_room_door
    between: [hallway, living_room]
    wall_y_m: 0.0
    x_from_m: 1.9
    x_to_m: 2.85
  - id: study_door
    between: [hallway, study]
    wall_y_m: 0.0
    x_from_m: 4.15
    x_to_m: 5.0
  - id: dining_room_door
    between: [hallway, dining_room]
    wall_y_m: 0.0
    x_from_m: 7.55
    x_to_m: 8.55
furniture:
  - id: hallway_console_table
    room: hallway
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [11.58, 1.01]
    size_m: [0.3, 0.9]
    front_yaw_rad: 3.1416
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [2.16, -3.23]
    size_m: [2.1, 0.9]
    front_yaw_rad: 1.5708
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [2.16, -2.13]
    size_m: [0.95, 0.5]
    front_yaw_rad: 1.5708
  - id: living_room_end_table
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [3.51, -3.455]
    size_m: [0.5, 0.45]
    front_yaw_rad: 1.5708
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [0.22, -1.53]
    size_m: [0.4, 1.25]
    front_yaw_rad: 0.0
  - id: living_room_bookshelf
    room: living_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [3.68, -1.3]
    size_m: [0.3, 0.85]
    front_yaw_rad: 3.1416
  - id: study_desk
    room: study
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [6.42, -3.255]
    size_m: [1.3, 0.55]
    front_yaw_rad: 1.5708
  - id: study_chair
    room: study
    category: chair
    names: [chair]
    center_m: [6.42, -2.655]
    size_m: [0.5, 0.45]
    front_yaw_rad: -1.5708
  - id: study_bookshelf_1
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [6.19, -0.195]
    size_m: [0.95, 0.35]
    front_yaw_rad: -1.5708
  - id: study_bookshelf_2
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [4.02, -2.11]
    size_m: [0.3, 1.0]
    front_yaw_rad: 0.0
  - id: dining_room_dining_table
    room: dining_room
    category: dining table
    names: [dining table, table, kitchen table]
    center_m: [9.62, -1.59]
    size_m: [0.8, 1.4]
    front_yaw_rad: 0.0
  - id: dining_room_chair_1
    room: dining_room
    category: chair
    names: [chair]
    center_m: [8.945, -1.94]
    size_m: [0.45, 0.45]
    front_yaw_rad: 0.0
  - id: dining_room_chair_2
    room: dining_room
    category: chair
    names: [chair]
    center_m: [10.295, -1.94]
    size_m: [0.45, 0.45]
    front_yaw_rad: 3.1416
  - id: dining_room_chair_3
    room: dining_room
    category: chair
    names: [chair]
    center_m: [8.945, -1.24]
    size_m: [0.45, 0.45]
    front_yaw_rad: 0.0
  - id: dining_room_chair_4
    room: dining_room
    category: chair
    names: [chair]
    center_m: [10.295, -1.24]
    size_m: [0.45, 0.45]
    front_yaw_rad: 3.1416
  - id: dining_room_bookshelf
    room: dining_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [10.07, -3.255]
    size_m: [1.15, 0.35]
    front_yaw_rad: 1.5708
scenarios:
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': study_desk
    offset_m: [0.15, 0.05]
    object_height_m: 0.03
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': living_room_coffee_table
    offset_m: [0.05, 0.0]
    object_height_m: 0.05
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': living_room_tv_stand
    offset_m: [-0.1, 0.45]
    object_height_m: 0.04
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': hallway_console_table
    offset_m: [0.05, 0.05]
    object_height_m: 0.04
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': dining_room_dining_table
    offset_m: [0.1, 0.25]
    object_height_m: 0.03
distractors:
  - object: vase
    'on': living_room_end_table
    offset_m: [-0.1, -0.1]
    object_height_m: 0.3
