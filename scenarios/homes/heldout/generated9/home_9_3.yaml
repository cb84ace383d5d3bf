# A generated home: python -m scenarios.homes.generate --seed 9
# home 3, sub-seed '9:3:0'; layout: hallway north-south.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_9_3
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: -4.15, y_m: 2.6, yaw_rad: 1.5992}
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
    polygon_m: [[0.0, 0.0], [1.8, 0.0], [1.8, 5.25], [0.0, 5.25]]
  - id: living_room
    names: [family room, living room, den]
    polygon_m: [[-5.35, 0.0], [0.0, 0.0], [0.0, 5.25], [-5.35, 5.25]]
  - id: study
    names: [study, library, den]
    polygon_m: [[1.8, 0.0], [5.2, 0.0], [5.2, 3.55], [1.8, 3.55]]
doors:
  - id: living_room_door
    between: [hallway, living_room]
    wall_x_m: 0.0
    y_from_m: 1.25
    y_to_m: 2.25
  - id: study_door
    between: [hallway, study]
    wall_x_m: 1.8
    y_from_m: 1.3
    y_to_m: 2.2
furniture:
  - id: hallway_console_table
    room: hallway
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [0.62, 5.08]
    size_m: [1.1, 0.3]
    front_yaw_rad: -1.5708
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [-3.5, 0.495]
    size_m: [2.1, 0.95]
    front_yaw_rad: 1.5708
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [-3.5, 1.67]
    size_m: [1.1, 0.6]
    front_yaw_rad: 1.5708
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [-3.24, 5.03]
    size_m: [1.25, 0.4]
    front_yaw_rad: -1.5708
  - id: study_desk
    room: study
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [3.22, 3.205]
    size_m: [1.2, 0.65]
    front_yaw_rad: -1.5708
  - id: study_chair
    room: study
    category: chair
    names: [chair]
    center_m: [3.22, 2.555]
    size_m: [0.45, 0.45]
    front_yaw_rad: 1.5708
  - id: study_bookshelf_1
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [3.79, 0.17]
    size_m: [1.1, 0.3]
    front_yaw_rad: 1.5708
  - id: study_bookshelf_2
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [5.03, 2.69]
    size_m: [0.3, 0.85]
    front_yaw_rad: 3.1416
scenarios:
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': living_room_tv_stand
    offset_m: [-0.5, -0.1]
    object_height_m: 0.03
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': study_desk
    offset_m: [-0.05, -0.2]
    object_height_m: 0.04
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': living_room_coffee_table
    offset_m: [-0.15, 0.15]
    object_height_m: 0.02
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': hallway_console_table
    offset_m: [-0.15, 0.05]
    object_height_m: 0.03
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': living_room_tv_stand
    offset_m: [0.15, -0.1]
    object_height_m: 0.04
distractors: []
