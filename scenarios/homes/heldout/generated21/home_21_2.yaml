# A generated home: python -m scenarios.homes.generate --seed 21
# home 2, sub-seed '21:2:0'; layout: open.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_21_2
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 3.6, y_m: 5.36, yaw_rad: -2.4573}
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
  - id: bedroom
    names: [bedroom, bed room]
    polygon_m: [[0.0, 0.0], [4.55, 0.0], [4.55, 4.66], [0.0, 4.66]]
  - id: guest_room
    names: [second bedroom, spare room, guest room]
    polygon_m: [[0.0, 4.66], [4.55, 4.66], [4.55, 8.4], [0.0, 8.4]]
  - id: study
    names: [study, library, den]
    polygon_m: [[4.55, 0.0], [7.949999999999999, 0.0], [7.949999999999999, 3.76], [4.55, 3.76]]
  - id: kitchen
    names: [kitchen]
    polygon_m: [[4.55, 3.76], [7.949999999999999, 3.76], [7.949999999999999, 8.4], [4.55, 8.4]]
doors:
  - id: bedroom_study_door
    between: [bedroom, study]
    wall_x_m: 4.55
    y_from_m: 2.25
    y_to_m: 3.1
  - id: study_kitchen_door
    between: [study, kitchen]
    wall_y_m: 3.76
    x_from_m: 5.9
    x_to_m: 6.7
  - id: guest_room_kitchen_door
    between: [guest_room, kitchen]
    wall_x_m: 4.55
    y_from_m: 7.01
    y_to_m: 7.91
furniture:
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [1.98, 1.02]
    size_m: [1.6, 2.0]
    front_yaw_rad: 1.5708
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [3.08, 0.245]
    size_m: [0.5, 0.45]
    front_yaw_rad: 1.5708
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [0.88, 0.245]
    size_m: [0.5, 0.45]
    front_yaw_rad: 1.5708
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [1.36, 4.39]
    size_m: [1.2, 0.5]
    front_yaw_rad: -1.5708
  - id: bedroom_desk
    room: bedroom
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [3.79, 4.365]
    size_m: [1.2, 0.55]
    front_yaw_rad: -1.5708
  - id: bedroom_chair
    room: bedroom
    category: chair
    names: [chair]
    center_m: [3.79, 3.765]
    size_m: [0.5, 0.45]
    front_yaw_rad: 1.5708
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [1.07, 5.31]
    size_m: [2.1, 0.9]
    front_yaw_rad: 0.0
  - id: guest_room_nightstand
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [0.22, 6.035]
    size_m: [0.4, 0.45]
    front_yaw_rad: 0.0
  - id: guest_room_armchair
    room: guest_room
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [1.89, 7.98]
    size_m: [0.75, 0.8]
    front_yaw_rad: -1.5708
  - id: study_desk
    room: study
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [7.63, 1.63]
    size_m: [0.6, 1.25]
    front_yaw_rad: 3.1416
  - id: study_chair
    room: study
    category: chair
    names: [chair]
    center_m: [7.005, 1.63]
    size_m: [0.45, 0.45]
    front_yaw_rad: 0.0
  - id: study_bookshelf_1
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [4.745, 1.03]
    size_m: [0.35, 1.2]
    front_yaw_rad: 0.0
  - id: study_bookshelf_2
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [6.42, 0.17]
    size_m: [0.95, 0.3]
    front_yaw_rad: 1.5708
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [7.63, 4.11]
    size_m: [0.6, 0.6]
    front_yaw_rad: 3.1416
  - id: kitchen_counter_1
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [7.63, 4.905]
    size_m: [0.6, 0.95]
    front_yaw_rad: 3.1416
  - id: kitchen_counter_2
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [7.63, 6.125]
    size_m: [0.6, 1.45]
    front_yaw_rad: 3.1416
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [7.58, 7.22]
    size_m: [0.7, 0.7]
    front_yaw_rad: 3.1416
  - id: kitchen_counter_3
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [4.87, 4.66]
    size_m: [0.6, 1.15]
    front_yaw_rad: 0.0
scenarios:
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': bedroom_nightstand_2
    offset_m: [0.05, 0.1]
    object_height_m: 0.03
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': bedroom_dresser
    offset_m: [-0.35, 0.05]
    object_height_m: 0.03
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': bedroom_desk
    offset_m: [-0.5, 0.2]
    object_height_m: 0.02
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': bedroom_bed
    offset_m: [0.4, 0.2]
    object_height_m: 0.05
distractors:
  - object: candle
    'on': kitchen_counter_2
    offset_m: [0.05, -0.2]
    object_height_m: 0.12
  - object: plant
    'on': guest_room_bed
    offset_m: [0.25, 0.05]
    object_height_m: 0.35
  - object: tissue box
    'on': study_desk
    offset_m: [0.0, 0.5]
    object_height_m: 0.12
