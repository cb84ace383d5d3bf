# A generated home: python -m scenarios.homes.generate --seed 1
# home 12, sub-seed '1:12:0'; layout: hallway north-south.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_1_12
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 0.7, y_m: 1.7, yaw_rad: 0.8434}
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
    polygon_m: [[0.0, 0.0], [1.5, 0.0], [1.5, 4.15], [0.0, 4.15]]
  - id: bedroom
    names: [bedroom, master bedroom]
    polygon_m: [[-3.65, 0.0], [0.0, 0.0], [0.0, 4.1], [-3.65, 4.1]]
  - id: kitchen
    names: [kitchen]
    polygon_m: [[1.5, 0.0], [4.75, 0.0], [4.75, 4.15], [1.5, 4.15]]
doors:
  - id: bedroom_door
    between: [hallway, bedroom]
    wall_x_m: 0.0
    y_from_m: 1.8
    y_to_m: 2.65
  - id: kitchen_door
    between: [hallway, kitchen]
    wall_x_m: 1.5
    y_from_m: 1.25
    y_to_m: 2.25
furniture:
  - id: hallway_console_table
    room: hallway
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [0.74, 0.195]
    size_m: [1.0, 0.35]
    front_yaw_rad: 1.5708
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [-2.58, 2.31]
    size_m: [2.1, 1.65]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-3.43, 3.385]
    size_m: [0.4, 0.4]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-3.43, 1.235]
    size_m: [0.4, 0.4]
    front_yaw_rad: 0.0
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [-0.84, 0.245]
    size_m: [1.3, 0.45]
    front_yaw_rad: 1.5708
  - id: bedroom_bookshelf
    room: bedroom
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [-0.94, 3.905]
    size_m: [0.95, 0.35]
    front_yaw_rad: -1.5708
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [4.43, 0.36]
    size_m: [0.6, 0.6]
    front_yaw_rad: 3.1416
  - id: kitchen_sink
    room: kitchen
    category: sink
    names: [sink, kitchen sink]
    center_m: [4.43, 1.155]
    size_m: [0.6, 0.95]
    front_yaw_rad: 3.1416
  - id: kitchen_counter
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [4.43, 2.375]
    size_m: [0.6, 1.45]
    front_yaw_rad: 3.1416
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [4.405, 3.47]
    size_m: [0.65, 0.7]
    front_yaw_rad: 3.1416
  - id: kitchen_table
    room: kitchen
    category: table
    names: [table, kitchen table, small table]
    center_m: [2.48, 0.37]
    size_m: [0.8, 0.7]
    front_yaw_rad: 1.5708
  - id: kitchen_chair_1
    room: kitchen
    category: chair
    names: [chair]
    center_m: [3.18, 0.37]
    size_m: [0.5, 0.5]
    front_yaw_rad: 3.1416
  - id: kitchen_chair_2
    room: kitchen
    category: chair
    names: [chair]
    center_m: [1.78, 0.37]
    size_m: [0.5, 0.45]
    front_yaw_rad: 0.0
scenarios:
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': kitchen_table
    offset_m: [0.2, 0.1]
    object_height_m: 0.04
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': hallway_console_table
    offset_m: [0.35, -0.05]
    object_height_m: 0.03
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': bedroom_dresser
    offset_m: [0.3, -0.15]
    object_height_m: 0.02
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': bedroom_nightstand_1
    offset_m: [-0.05, 0.05]
    object_height_m: 0.05
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': kitchen_counter
    offset_m: [-0.1, -0.55]
    object_height_m: 0.04
distractors:
  - object: vase
    'on': bedroom_bed
    offset_m: [0.1, -0.45]
    object_height_m: 0.3
  - object: lamp
    'on': bedroom_nightstand_2
    offset_m: [0.05, 0.0]
    object_height_m: 0.45
