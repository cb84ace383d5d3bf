# A generated home: python -m scenarios.homes.generate --seed 2
# home 3, sub-seed '2:3:0'; layout: hallway east-west.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_2_3
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 4.2, y_m: 1.3, yaw_rad: 2.5794}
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
    polygon_m: [[0.0, 0.0], [6.95, 0.0], [6.95, 1.95], [0.0, 1.95]]
  - id: living_room
    names: [living room, lounge, sitting room]
    polygon_m: [[0.0, -3.9], [4.65, -3.9], [4.65, 0.0], [0.0, 0.0]]
  - id: study
    names: [office, study, home office]
    polygon_m: [[0.0, 1.95], [3.45, 1.95], [3.45, 5.75], [0.0, 5.75]]
  - id: guest_room
    names: [guest room, spare bedroom, second bedroom]
    polygon_m: [[3.45, 1.95], [6.95, 1.95], [6.95, 5.45], [3.45, 5.45]]
doors:
  - id: living_room_door
    between: [hallway, living_room]
    wall_y_m: 0.0
    x_from_m: 3.45
    x_to_m: 4.4
  - id: study_door
    between: [hallway, study]
    wall_y_m: 1.95
    x_from_m: 1.85
    x_to_m: 2.65
  - id: guest_room_door
    between: [hallway, guest_room]
    wall_y_m: 1.95
    x_from_m: 5.65
    x_to_m: 6.6
furniture:
  - id: hallway_bookshelf
    room: hallway
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [0.195, 0.85]
    size_m: [0.35, 1.15]
    front_yaw_rad: 0.0
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [0.495, -1.63]
    size_m: [0.95, 1.9]
    front_yaw_rad: 0.0
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [1.645, -1.63]
    size_m: [0.55, 1.15]
    front_yaw_rad: 0.0
  - id: living_room_end_table_1
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [0.295, -0.355]
    size_m: [0.55, 0.55]
    front_yaw_rad: 0.0
  - id: living_room_end_table_2
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [0.245, -2.88]
    size_m: [0.45, 0.5]
    front_yaw_rad: 0.0
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [4.43, -3.01]
    size_m: [0.4, 1.25]
    front_yaw_rad: 3.1416
  - id: living_room_bookshelf
    room: living_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [1.47, -3.73]
    size_m: [1.0, 0.3]
    front_yaw_rad: 1.5708
  - id: study_desk
    room: study
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [0.32, 4.3]
    size_m: [0.6, 1.3]
    front_yaw_rad: 0.0
  - id: study_chair
    room: study
    category: chair
    names: [chair]
    center_m: [0.945, 4.3]
    size_m: [0.45, 0.45]
    front_yaw_rad: 3.1416
  - id: study_bookshelf
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [3.28, 3.55]
    size_m: [0.3, 1.15]
    front_yaw_rad: 3.1416
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [5.88, 4.39]
    size_m: [2.1, 0.95]
    front_yaw_rad: 3.1416
  - id: guest_room_nightstand_1
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [6.73, 5.115]
    size_m: [0.4, 0.4]
    front_yaw_rad: 3.1416
  - id: guest_room_nightstand_2
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [6.73, 3.665]
    size_m: [0.4, 0.4]
    front_yaw_rad: 3.1416
  - id: guest_room_desk
    room: guest_room
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [3.795, 3.05]
    size_m: [0.65, 1.35]
    front_yaw_rad: 0.0
  - id: guest_room_chair
    room: guest_room
    category: chair
    names: [chair]
    center_m: [4.445, 3.05]
    size_m: [0.45, 0.45]
    front_yaw_rad: 3.1416
scenarios:
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': living_room_tv_stand
    offset_m: [-0.1, 0.55]
    object_height_m: 0.05
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': study_desk
    offset_m: [0.15, 0.5]
    object_height_m: 0.03
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': guest_room_desk
    offset_m: [0.05, -0.1]
    object_height_m: 0.04
distractors:
  - object: plant
    'on': living_room_coffee_table
    offset_m: [-0.1, -0.35]
    object_height_m: 0.35
  - object: bowl
    'on': guest_room_nightstand_2
    offset_m: [0.0, 0.05]
    object_height_m: 0.08
