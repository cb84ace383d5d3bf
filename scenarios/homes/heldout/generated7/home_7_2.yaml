# A generated home: python -m scenarios.homes.generate --seed 7
# home 2, sub-seed '7:2:2'; layout: open.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_7_2
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 2.0, y_m: 5.6, yaw_rad: 2.9932}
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
    names: [bedroom, sleeping room]
    polygon_m: [[0.0, 0.0], [4.65, 0.0], [4.65, 7.9], [0.0, 7.9]]
  - id: kitchen
    names: [kitchen, cookhouse]
    polygon_m: [[4.65, 0.0], [9.100000000000001, 0.0], [9.100000000000001, 3.96], [4.65, 3.96]]
  - id: study
    names: [office, study, home office]
    polygon_m: [[4.65, 3.96], [9.100000000000001, 3.96], [9.100000000000001, 7.9], [4.65, 7.9]]
  - id: living_room
    names: [family room, living room, den]
    polygon_m: [[9.1, 0.0], [13.3, 0.0], [13.3, 7.9], [9.1, 7.9]]
doors:
  - id: bedroom_kitchen_door
    between: [bedroom, kitchen]
    wall_x_m: 4.65
    y_from_m: 1.9
    y_to_m: 2.9
  - id: kitchen_living_room_door
    between: [kitchen, living_room]
    wall_x_m: 9.1
    y_from_m: 2.75
    y_to_m: 3.55
  - id: bedroom_study_door
    between: [bedroom, study]
    wall_x_m: 4.65
    y_from_m: 5.21
    y_to_m: 6.21
furniture:
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [1.65, 1.02]
    size_m: [1.45, 2.0]
    front_yaw_rad: 1.5708
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [2.625, 0.245]
    size_m: [0.4, 0.45]
    front_yaw_rad: 1.5708
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [0.675, 0.245]
    size_m: [0.4, 0.45]
    front_yaw_rad: 1.5708
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [0.245, 3.47]
    size_m: [0.45, 1.3]
    front_yaw_rad: 0.0
  - id: kitchen_counter_1
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [5.18, 0.32]
    size_m: [1.0, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_sink
    room: kitchen
    category: sink
    names: [sink, kitchen sink]
    center_m: [6.1, 0.32]
    size_m: [0.8, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [6.82, 0.32]
    size_m: [0.6, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_counter_2
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [7.74, 0.32]
    size_m: [1.2, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [8.71, 0.37]
    size_m: [0.7, 0.7]
    front_yaw_rad: 1.5708
  - id: kitchen_table
    room: kitchen
    category: table
    names: [table, kitchen table, small table]
    center_m: [6.43, 3.54]
    size_m: [0.9, 0.8]
    front_yaw_rad: -1.5708
  - id: kitchen_chair_1
    room: kitchen
    category: chair
    names: [chair]
    center_m: [7.18, 3.54]
    size_m: [0.5, 0.45]
    front_yaw_rad: 3.1416
  - id: kitchen_chair_2
    room: kitchen
    category: chair
    names: [chair]
    center_m: [5.68, 3.54]
    size_m: [0.5, 0.45]
    front_yaw_rad: 0.0
  - id: study_desk
    room: study
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [5.41, 7.58]
    size_m: [1.3, 0.6]
    front_yaw_rad: -1.5708
  - id: study_chair
    room: study
    category: chair
    names: [chair]
    center_m: [5.41, 6.955]
    size_m: [0.45, 0.45]
    front_yaw_rad: 1.5708
  - id: study_bookshelf_1
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [5.89, 4.13]
    size_m: [1.15, 0.3]
    front_yaw_rad: 1.5708
  - id: study_bookshelf_2
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [7.87, 4.155]
    size_m: [0.95, 0.35]
    front_yaw_rad: 1.5708
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [11.05, 7.455]
    size_m: [1.9, 0.85]
    front_yaw_rad: -1.5708
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [11.05, 6.405]
    size_m: [1.0, 0.45]
    front_yaw_rad: -1.5708
  - id: living_room_end_table
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [9.775, 7.63]
    size_m: [0.55, 0.5]
    front_yaw_rad: -1.5708
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [11.81, 0.245]
    size_m: [1.45, 0.45]
    front_yaw_rad: 1.5708
  - id: living_room_bookshelf
    room: living_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [13.105, 5.97]
    size_m: [0.35, 0.95]
    front_yaw_rad: 3.1416
scenarios:
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': study_desk
    offset_m: [-0.15, 0.2]
    object_height_m: 0.04
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': bedroom_nightstand_1
    offset_m: [-0.05, 0.05]
    object_height_m: 0.1
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': kitchen_counter_2
    offset_m: [-0.15, -0.1]
    object_height_m: 0.03
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': bedroom_bed
    offset_m: [-0.65, -0.35]
    object_height_m: 0.03
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': kitchen_table
    offset_m: [0.2, 0.05]
    object_height_m: 0.03
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': living_room_coffee_table
    offset_m: [-0.3, 0.0]
    object_height_m: 0.02
distractors:
  - object: candle
    'on': bedroom_nightstand_2
    offset_m: [-0.1, 0.05]
    object_height_m: 0.12
  - object: vase
    'on': living_room_tv_stand
    offset_m: [0.15, 0.0]
    object_height_m: 0.3
