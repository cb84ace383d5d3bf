# A generated home: python -m scenarios.homes.generate --seed 1
# home 7, sub-seed '1:7:1'; layout: hallway east-west.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_1_7
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 7.3, y_m: 0.5, yaw_rad: 2.2235}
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
    polygon_m: [[0.0, 0.0], [10.4, 0.0], [10.4, 1.65], [0.0, 1.65]]
  - id: bedroom
    names: [bedroom, bed room]
    polygon_m: [[0.0, -4.45], [4.1, -4.45], [4.1, 0.0], [0.0, 0.0]]
  - id: dining_room
    names: [dining room, diner, eating area]
    polygon_m: [[0.0, 1.65], [4.45, 1.65], [4.45, 5.75], [0.0, 5.75]]
  - id: study
    names: [study, library, den]
    polygon_m: [[4.1, -3.65], [7.199999999999999, -3.65], [7.199999999999999, 0.0], [4.1, 0.0]]
  - id: kitchen
    names: [kitchen, galley]
    polygon_m: [[7.2, -4.35], [10.4, -4.35], [10.4, 0.0], [7.2, 0.0]]
doors:
  - id: bedroom_door
    between: [hallway, bedroom]
    wall_y_m: 0.0
    x_from_m: 2.6
    x_to_m: 3.6
  - id: dining_room_door
    between: [hallway, dining_room]
    wall_y_m: 1.65
    x_from_m: 0.5
    x_to_m: 1.5
  - id: study_door
    between: [hallway, study]
    wall_y_m: 0.0
    x_from_m: 5.7
    x_to_m: 6.6
  - id: kitchen_door
    between: [hallway, kitchen]
    wall_y_m: 0.0
    x_from_m: 8.7
    x_to_m: 9.65
  - id: bedroom_study_door
    between: [bedroom, study]
    wall_x_m: 4.1
    y_from_m: -1.55
    y_to_m: -0.55
furniture:
  - id: hallway_console_table
    room: hallway
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [10.205, 1.01]
    size_m: [0.35, 0.9]
    front_yaw_rad: 3.1416
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [1.02, -1.85]
    size_m: [2.0, 1.65]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [0.245, -0.775]
    size_m: [0.45, 0.4]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [0.245, -2.925]
    size_m: [0.45, 0.4]
    front_yaw_rad: 0.0
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [3.855, -3.29]
    size_m: [0.45, 1.05]
    front_yaw_rad: 3.1416
  - id: dining_room_dining_table
    room: dining_room
    category: dining table
    names: [dining table, table, kitchen table]
    center_m: [2.23, 3.7]
    size_m: [0.8, 1.65]
    front_yaw_rad: 0.0
  - id: dining_room_chair_1
    room: dining_room
    category: chair
    names: [chair]
    center_m: [1.53, 3.287]
    size_m: [0.5, 0.451]
    front_yaw_rad: 0.0
  - id: dining_room_chair_2
    room: dining_room
    category: chair
    names: [chair]
    center_m: [2.93, 3.287]
    size_m: [0.5, 0.451]
    front_yaw_rad: 3.1416
  - id: dining_room_chair_3
    room: dining_room
    category: chair
    names: [chair]
    center_m: [1.53, 4.112]
    size_m: [0.5, 0.45]
    front_yaw_rad: 0.0
  - id: dining_room_chair_4
    room: dining_room
    category: chair
    names: [chair]
    center_m: [2.93, 4.112]
    size_m: [0.5, 0.45]
    front_yaw_rad: 3.1416
  - id: dining_room_sideboard
    room: dining_room
    category: sideboard
    names: [sideboard, buffet, credenza]
    center_m: [3.09, 5.48]
    size_m: [1.6, 0.5]
    front_yaw_rad: -1.5708
  - id: study_desk
    room: study
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [6.88, -2.32]
    size_m: [0.6, 1.2]
    front_yaw_rad: 3.1416
  - id: study_chair
    room: study
    category: chair
    names: [chair]
    center_m: [6.23, -2.32]
    size_m: [0.5, 0.5]
    front_yaw_rad: 0.0
  - id: study_bookshelf
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [5.07, -3.48]
    size_m: [1.15, 0.3]
    front_yaw_rad: 1.5708
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [7.545, -3.37]
    size_m: [0.65, 0.7]
    front_yaw_rad: 0.0
  - id: kitchen_sink
    room: kitchen
    category: sink
    names: [sink, kitchen sink]
    center_m: [7.52, -2.55]
    size_m: [0.6, 0.9]
    front_yaw_rad: 0.0
  - id: kitchen_counter_1
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [7.52, -1.48]
    size_m: [0.6, 1.2]
    front_yaw_rad: 0.0
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [7.52, -0.56]
    size_m: [0.6, 0.6]
    front_yaw_rad: 0.0
  - id: kitchen_counter_2
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [8.745, -4.03]
    size_m: [1.5, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_counter_3
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [9.94, -4.03]
    size_m: [0.85, 0.6]
    front_yaw_rad: 1.5708
scenarios:
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': kitchen_counter_2
    offset_m: [-0.15, -0.05]
    object_height_m: 0.03
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': hallway_console_table
    offset_m: [0.05, -0.05]
    object_height_m: 0.02
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': bedroom_nightstand_2
    offset_m: [0.05, -0.05]
    object_height_m: 0.05
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': dining_room_sideboard
    offset_m: [0.05, 0.15]
    object_height_m: 0.1
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': dining_room_dining_table
    offset_m: [0.3, -0.7]
    object_height_m: 0.03
distractors:
  - object: picture frame
    'on': bedroom_bed
    offset_m: [0.55, 0.4]
    object_height_m: 0.2
  - object: candle
    'on': bedroom_dresser
    offset_m: [0.15, -0.15]
    object_height_m: 0.12
  - object: vase
    'on': kitchen_counter_1
    offset_m: [0.1, -0.1]
    object_height_m: 0.3
