# A generated home: python -m scenarios.homes.generate --seed 1
# home 9, sub-seed '1:9:0'; layout: hallway east-west.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_1_9
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 11.4, y_m: 0.6, yaw_rad: 0.8299}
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
    polygon_m: [[0.0, 0.0], [11.95, 0.0], [11.95, 1.9], [0.0, 1.9]]
  - id: bedroom
    names: [bedroom, master bedroom]
    polygon_m: [[0.0, -4.0], [4.6, -4.0], [4.6, 0.0], [0.0, 0.0]]
  - id: kitchen
    names: [kitchen]
    polygon_m: [[4.6, -3.75], [7.699999999999999, -3.75], [7.699999999999999, 0.0], [4.6, 0.0]]
  - id: dining_room
    names: [dining room, diner, eating area]
    polygon_m: [[7.7, -3.35], [11.95, -3.35], [11.95, 0.0], [7.7, 0.0]]
  - id: study
    names: [study, library, den]
    polygon_m: [[0.0, 1.9], [3.15, 1.9], [3.15, 5.6], [0.0, 5.6]]
doors:
  - id: bedroom_door
    between: [hallway, bedroom]
    wall_y_m: 0.0
    x_from_m: 1.1
    x_to_m: 2.05
  - id: kitchen_door
    between: [hallway, kitchen]
    wall_y_m: 0.0
    x_from_m: 6.0
    x_to_m: 7.0
  - id: dining_room_door
    between: [hallway, dining_room]
    wall_y_m: 0.0
    x_from_m: 9.35
    x_to_m: 10.35
  - id: study_door
    between: [hallway, study]
    wall_y_m: 1.9
    x_from_m: 1.85
    x_to_m: 2.85
  - id: bedroom_kitchen_door
    between: [bedroom, kitchen]
    wall_x_m: 4.6
    y_from_m: -3.15
    y_to_m: -2.2
furniture:
  - id: hallway_console_table
    room: hallway
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [10.17, 1.705]
    size_m: [0.95, 0.35]
    front_yaw_rad: -1.5708
  - id: hallway_bookshelf
    room: hallway
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [0.17, 1.13]
    size_m: [0.3, 1.2]
    front_yaw_rad: 0.0
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [2.01, -2.93]
    size_m: [1.55, 2.1]
    front_yaw_rad: 1.5708
  - id: bedroom_nightstand
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [3.06, -3.78]
    size_m: [0.45, 0.4]
    front_yaw_rad: 1.5708
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [3.83, -0.27]
    size_m: [1.05, 0.5]
    front_yaw_rad: -1.5708
  - id: bedroom_bookshelf
    room: bedroom
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [0.17, -1.55]
    size_m: [0.3, 0.85]
    front_yaw_rad: 0.0
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [7.38, -2.525]
    size_m: [0.6, 0.6]
    front_yaw_rad: 3.1416
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [7.33, -1.83]
    size_m: [0.7, 0.75]
    front_yaw_rad: 3.1416
  - id: dining_room_dining_table
    room: dining_room
    category: dining table
    names: [dining table, table, kitchen table]
    center_m: [9.9, -1.71]
    size_m: [0.8, 1.4]
    front_yaw_rad: 0.0
  - id: dining_room_chair_1
    room: dining_room
    category: chair
    names: [chair]
    center_m: [9.225, -2.06]
    size_m: [0.45, 0.45]
    front_yaw_rad: 0.0
  - id: dining_room_chair_2
    room: dining_room
    category: chair
    names: [chair]
    center_m: [10.575, -2.06]
    size_m: [0.45, 0.45]
    front_yaw_rad: 3.1416
  - id: dining_room_chair_3
    room: dining_room
    category: chair
    names: [chair]
    center_m: [9.225, -1.36]
    size_m: [0.45, 0.45]
    front_yaw_rad: 0.0
  - id: dining_room_chair_4
    room: dining_room
    category: chair
    names: [chair]
    center_m: [10.575, -1.36]
    size_m: [0.45, 0.45]
    front_yaw_rad: 3.1416
  - id: dining_room_sideboard
    room: dining_room
    category: sideboard
    names: [sideboard, buffet, credenza]
    center_m: [7.945, -0.78]
    size_m: [0.45, 1.45]
    front_yaw_rad: 0.0
  - id: dining_room_bookshelf
    room: dining_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [8.47, -3.155]
    size_m: [0.85, 0.35]
    front_yaw_rad: 1.5708
  - id: study_desk
    room: study
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [0.32, 4.06]
    size_m: [0.6, 1.4]
    front_yaw_rad: 0.0
  - id: study_chair
    room: study
    category: chair
    names: [chair]
    center_m: [0.97, 4.06]
    size_m: [0.5, 0.5]
    front_yaw_rad: 3.1416
  - id: study_bookshelf_1
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [1.48, 5.405]
    size_m: [0.9, 0.35]
    front_yaw_rad: -1.5708
  - id: study_bookshelf_2
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [2.955, 3.54]
    size_m: [0.35, 0.85]
    front_yaw_rad: 3.1416
scenarios:
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': study_desk
    offset_m: [0.05, 0.5]
    object_height_m: 0.03
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': dining_room_sideboard
    offset_m: [-0.05, 0.25]
    object_height_m: 0.04
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': bedroom_dresser
    offset_m: [-0.4, 0.1]
    object_height_m: 0.05
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': hallway_console_table
    offset_m: [0.0, 0.1]
    object_height_m: 0.03
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': bedroom_bed
    offset_m: [-0.4, 0.75]
    object_height_m: 0.03
distractors:
  - object: bowl
    'on': bedroom_nightstand
    offset_m: [0.0, 0.0]
    object_height_m: 0.08
  - object: tissue box
    'on': dining_room_dining_table
    offset_m: [0.2, 0.55]
    object_height_m: 0.12
