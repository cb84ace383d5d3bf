# A generated home: python -m scenarios.homes.generate --seed 1
# home 6, sub-seed '1:6:0'; layout: hallway east-west.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_1_6
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 0.8, y_m: -0.45, yaw_rad: 0.7654}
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
    polygon_m: [[0.0, 0.0], [11.2, 0.0], [11.2, 1.7], [0.0, 1.7]]
  - id: bedroom
    names: [bedroom, master bedroom]
    polygon_m: [[0.0, -4.45], [4.2, -4.45], [4.2, 0.0], [0.0, 0.0]]
  - id: kitchen
    names: [kitchen, galley]
    polygon_m: [[4.2, -4.15], [8.3, -4.15], [8.3, 0.0], [4.2, 0.0]]
  - id: study
    names: [study, office, den]
    polygon_m: [[8.3, -3.15], [11.200000000000001, -3.15], [11.200000000000001, 0.0], [8.3, 0.0]]
doors:
  - id: bedroom_door
    between: [hallway, bedroom]
    wall_y_m: 0.0
    x_from_m: 2.55
    x_to_m: 3.5
  - id: kitchen_door
    between: [hallway, kitchen]
    wall_y_m: 0.0
    x_from_m: 7.05
    x_to_m: 7.85
  - id: study_door
    between: [hallway, study]
    wall_y_m: 0.0
    x_from_m: 9.0
    x_to_m: 10.0
furniture:
  - id: hallway_console_table
    room: hallway
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [11.03, 1.02]
    size_m: [0.3, 1.0]
    front_yaw_rad: 3.1416
  - id: hallway_bookshelf
    room: hallway
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [0.17, 0.71]
    size_m: [0.3, 1.05]
    front_yaw_rad: 0.0
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [2.17, -3.38]
    size_m: [1.5, 2.1]
    front_yaw_rad: 1.5708
  - id: bedroom_nightstand
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [1.145, -4.23]
    size_m: [0.45, 0.4]
    front_yaw_rad: 1.5708
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [0.245, -1.98]
    size_m: [0.45, 1.1]
    front_yaw_rad: 0.0
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [5.375, -3.805]
    size_m: [0.75, 0.65]
    front_yaw_rad: 1.5708
  - id: kitchen_counter_1
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [6.495, -3.83]
    size_m: [1.45, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [7.54, -3.83]
    size_m: [0.6, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_counter_2
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [7.98, -2.855]
    size_m: [0.6, 1.05]
    front_yaw_rad: 3.1416
  - id: kitchen_counter_3
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [7.98, -1.835]
    size_m: [0.6, 0.95]
    front_yaw_rad: 3.1416
  - id: kitchen_island
    room: kitchen
    category: island
    names: [island, kitchen island, counter]
    center_m: [6.0, -2.15]
    size_m: [1.55, 0.8]
    front_yaw_rad: 1.5707963267948966
  - id: study_desk
    room: study
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [10.905, -1.85]
    size_m: [0.55, 1.15]
    front_yaw_rad: 3.1416
  - id: study_chair
    room: study
    category: chair
    names: [chair]
    center_m: [10.305, -1.85]
    size_m: [0.45, 0.45]
    front_yaw_rad: 0.0
  - id: study_bookshelf_1
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [8.47, -1.69]
    size_m: [0.3, 1.05]
    front_yaw_rad: 0.0
  - id: study_bookshelf_2
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [8.95, -2.98]
    size_m: [0.95, 0.3]
    front_yaw_rad: 1.5708
scenarios:
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': bedroom_bed
    offset_m: [-0.45, 0.95]
    object_height_m: 0.03
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': study_desk
    offset_m: [-0.1, -0.05]
    object_height_m: 0.04
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': bedroom_dresser
    offset_m: [0.0, -0.35]
    object_height_m: 0.02
distractors:
  - object: candle
    'on': bedroom_nightstand
    offset_m: [0.1, -0.05]
    object_height_m: 0.12
  - object: lamp
    'on': kitchen_counter_1
    offset_m: [-0.45, -0.1]
    object_height_m: 0.45
