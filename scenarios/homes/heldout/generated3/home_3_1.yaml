# A generated home: python -m scenarios.homes.generate --seed 3
# home 1, sub-seed '3:1:0'; layout: hallway east-west.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_3_1
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 1.6, y_m: 0.5, yaw_rad: 0.8468}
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
    polygon_m: [[0.0, 0.0], [7.5, 0.0], [7.5, 1.5], [0.0, 1.5]]
  - id: bedroom
    names: [bedroom, master bedroom]
    polygon_m: [[0.0, -4.0], [3.95, -4.0], [3.95, 0.0], [0.0, 0.0]]
  - id: guest_room
    names: [guest room, spare bedroom, second bedroom]
    polygon_m: [[0.0, 1.5], [3.4, 1.5], [3.4, 4.6], [0.0, 4.6]]
  - id: study
    names: [study, library, den]
    polygon_m: [[3.95, -3.75], [7.5, -3.75], [7.5, 0.0], [3.95, 0.0]]
doors:
  - id: bedroom_door
    between: [hallway, bedroom]
    wall_y_m: 0.0
    x_from_m: 2.0
    x_to_m: 2.9
  - id: guest_room_door
    between: [hallway, guest_room]
    wall_y_m: 1.5
    x_from_m: 1.9
    x_to_m: 2.75
  - id: study_door
    between: [hallway, study]
    wall_y_m: 0.0
    x_from_m: 5.55
    x_to_m: 6.5
  - id: bedroom_study_door
    between: [bedroom, study]
    wall_x_m: 3.95
    y_from_m: -3.1
    y_to_m: -2.1
furniture:
  - id: hallway_bookshelf
    room: hallway
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [7.33, 0.82]
    size_m: [0.3, 0.85]
    front_yaw_rad: 3.1416
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [1.07, -2.24]
    size_m: [2.1, 1.5]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [0.22, -1.19]
    size_m: [0.4, 0.5]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [0.22, -3.29]
    size_m: [0.4, 0.5]
    front_yaw_rad: 0.0
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [3.02, -3.755]
    size_m: [1.05, 0.45]
    front_yaw_rad: 1.5708
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [2.38, 3.7]
    size_m: [2.0, 1.55]
    front_yaw_rad: 3.1416
  - id: guest_room_nightstand
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [3.155, 2.625]
    size_m: [0.45, 0.5]
    front_yaw_rad: 3.1416
  - id: guest_room_bookshelf
    room: guest_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [0.7, 1.67]
    size_m: [1.2, 0.3]
    front_yaw_rad: 1.5708
  - id: study_desk
    room: study
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [6.07, -3.43]
    size_m: [1.35, 0.6]
    front_yaw_rad: 1.5708
  - id: study_chair
    room: study
    category: chair
    names: [chair]
    center_m: [6.07, -2.805]
    size_m: [0.5, 0.45]
    front_yaw_rad: -1.5708
  - id: study_bookshelf_1
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [7.305, -2.03]
    size_m: [0.35, 1.0]
    front_yaw_rad: 3.1416
  - id: study_bookshelf_2
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [4.12, -0.98]
    size_m: [0.3, 1.2]
    front_yaw_rad: 0.0
scenarios:
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': guest_room_bed
    offset_m: [0.45, -0.5]
    object_height_m: 0.03
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': bedroom_bed
    offset_m: [0.25, 0.6]
    object_height_m: 0.04
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': bedroom_nightstand_2
    offset_m: [-0.05, 0.05]
    object_height_m: 0.03
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': guest_room_nightstand
    offset_m: [-0.15, 0.1]
    object_height_m: 0.05
distractors:
  - object: plant
    'on': bedroom_dresser
    offset_m: [-0.2, -0.05]
    object_height_m: 0.35
  - object: picture frame
    'on': study_desk
    offset_m: [0.15, 0.05]
    object_height_m: 0.2
