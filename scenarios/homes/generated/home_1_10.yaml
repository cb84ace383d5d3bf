# A generated home: python -m scenarios.homes.generate --seed 1
# home 10, sub-seed '1:10:0'; layout: hallway east-west.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_1_10
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 5.3, y_m: 1.1, yaw_rad: 1.2747}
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
    polygon_m: [[0.0, 0.0], [8.6, 0.0], [8.6, 1.95], [0.0, 1.95]]
  - id: living_room
    names: [lounge, living room, sitting room]
    polygon_m: [[0.0, -3.6], [3.65, -3.6], [3.65, 0.0], [0.0, 0.0]]
  - id: study
    names: [office, study, home office]
    polygon_m: [[3.65, -3.25], [6.55, -3.25], [6.55, 0.0], [3.65, 0.0]]
  - id: dining_room
    names: [dining room, dining area]
    polygon_m: [[0.0, 1.95], [4.15, 1.95], [4.15, 6.25], [0.0, 6.25]]
  - id: kitchen
    names: [kitchen, galley]
    polygon_m: [[4.15, 1.95], [8.600000000000001, 1.95], [8.600000000000001, 5.85], [4.15, 5.85]]
doors:
  - id: living_room_door
    between: [hallway, living_room]
    wall_y_m: 0.0
    x_from_m: 1.1
    x_to_m: 1.9
  - id: study_door
    between: [hallway, study]
    wall_y_m: 0.0
    x_from_m: 5.1
    x_to_m: 6.0
  - id: dining_room_door
    between: [hallway, dining_room]
    wall_y_m: 1.95
    x_from_m: 1.25
    x_to_m: 2.25
  - id: kitchen_door
    between: [hallway, kitchen]
    wall_y_m: 1.95
    x_from_m: 5.35
    x_to_m: 6.35
furniture:
  - id: hallway_console_table
    room: hallway
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [8.43, 0.89]
    size_m: [0.3, 1.05]
    front_yaw_rad: 3.1416
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [2.09, -3.13]
    size_m: [2.15, 0.9]
    front_yaw_rad: 1.5708
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [2.09, -2.055]
    size_m: [1.15, 0.45]
    front_yaw_rad: 1.5708
  - id: living_room_end_table
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [0.69, -3.305]
    size_m: [0.55, 0.55]
    front_yaw_rad: 1.5708
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [0.22, -1.02]
    size_m: [0.4, 1.55]
    front_yaw_rad: 0.0
  - id: living_room_bookshelf
    room: living_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [3.48, -1.3]
    size_m: [0.3, 0.85]
    front_yaw_rad: 3.1416
  - id: study_desk
    room: study
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [4.6, -2.93]
    size_m: [1.3, 0.6]
    front_yaw_rad: 1.5708
  - id: study_chair
    room: study
    category: chair
    names: [chair]
    center_m: [4.6, -2.28]
    size_m: [0.45, 0.5]
    front_yaw_rad: -1.5708
  - id: study_bookshelf
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [6.355, -1.73]
    size_m: [0.35, 1.2]
    front_yaw_rad: 3.1416
  - id: dining_room_dining_table
    room: dining_room
    category: dining table
    names: [dining table, table, kitchen table]
    center_m: [2.02, 4.47]
    size_m: [1.4, 0.9]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_1
    room: dining_room
    category: chair
    names: [chair]
    center_m: [1.67, 3.72]
    size_m: [0.45, 0.5]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_2
    room: dining_room
    category: chair
    names: [chair]
    center_m: [1.67, 5.22]
    size_m: [0.45, 0.5]
    front_yaw_rad: -1.5708
  - id: dining_room_chair_3
    room: dining_room
    category: chair
    names: [chair]
    center_m: [2.37, 3.72]
    size_m: [0.45, 0.5]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_4
    room: dining_room
    category: chair
    names: [chair]
    center_m: [2.37, 5.22]
    size_m: [0.45, 0.5]
    front_yaw_rad: -1.5708
  - id: dining_room_chair_5
    room: dining_room
    category: chair
    names: [chair]
    center_m: [1.02, 4.47]
    size_m: [0.5, 0.45]
    front_yaw_rad: 0.0
  - id: dining_room_chair_6
    room: dining_room
    category: chair
    names: [chair]
    center_m: [3.02, 4.47]
    size_m: [0.5, 0.45]
    front_yaw_rad: 3.1416
  - id: dining_room_sideboard
    room: dining_room
    category: sideboard
    names: [sideboard, buffet, credenza]
    center_m: [3.88, 2.94]
    size_m: [0.5, 1.6]
    front_yaw_rad: 3.1416
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [5.22, 5.505]
    size_m: [0.75, 0.65]
    front_yaw_rad: -1.5708
  - id: kitchen_counter_1
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [6.04, 5.53]
    size_m: [0.85, 0.6]
    front_yaw_rad: -1.5708
  - id: kitchen_counter_2
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [7.06, 5.53]
    size_m: [1.15, 0.6]
    front_yaw_rad: -1.5708
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [7.955, 5.53]
    size_m: [0.6, 0.6]
    front_yaw_rad: -1.5708
  - id: kitchen_counter_3
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [4.47, 2.625]
    size_m: [0.6, 0.8]
    front_yaw_rad: 0.0
  - id: kitchen_counter_4
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [4.47, 3.67]
    size_m: [0.6, 1.25]
    front_yaw_rad: 0.0
scenarios:
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': study_desk
    offset_m: [0.55, -0.05]
    object_height_m: 0.04
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': dining_room_dining_table
    offset_m: [0.55, -0.15]
    object_height_m: 0.03
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': dining_room_sideboard
    offset_m: [0.05, -0.15]
    object_height_m: 0.03
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': living_room_coffee_table
    offset_m: [-0.35, -0.05]
    object_height_m: 0.02
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': kitchen_counter_3
    offset_m: [0.15, -0.3]
    object_height_m: 0.03
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': kitchen_counter_2
    offset_m: [0.25, -0.1]
    object_height_m: 0.05
distractors:
  - object: lamp
    'on': living_room_tv_stand
    offset_m: [-0.05, 0.15]
    object_height_m: 0.45
  - object: vase
    'on': hallway_console_table
    offset_m: [-0.05, 0.15]
    object_height_m: 0.3
  - object: bowl
    'on': kitchen_counter_1
    offset_m: [-0.3, 0.2]
    object_height_m: 0.08
