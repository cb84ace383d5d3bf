# A generated home: python -m scenarios.homes.generate --seed 4
# home 3, sub-seed '4:3:1'; layout: open.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_4_3
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 2.3, y_m: 3.1, yaw_rad: 0.9169}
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
    polygon_m: [[0.0, 0.0], [3.7, 0.0], [3.7, 8.05], [0.0, 8.05]]
  - id: living_room
    names: [lounge, living room, sitting room]
    polygon_m: [[3.7, 0.0], [7.4, 0.0], [7.4, 8.05], [3.7, 8.05]]
  - id: kitchen
    names: [kitchen, galley]
    polygon_m: [[7.4, 0.0], [11.2, 0.0], [11.2, 4.42], [7.4, 4.42]]
  - id: study
    names: [office, study, home office]
    polygon_m: [[7.4, 4.42], [11.2, 4.42], [11.2, 8.05], [7.4, 8.05]]
doors:
  - id: living_room_kitchen_door
    between: [living_room, kitchen]
    wall_x_m: 7.4
    y_from_m: 3.3
    y_to_m: 4.25
  - id: living_room_study_door
    between: [living_room, study]
    wall_x_m: 7.4
    y_from_m: 5.12
    y_to_m: 5.97
  - id: bedroom_living_room_door
    between: [bedroom, living_room]
    wall_x_m: 3.7
    y_from_m: 4.8
    y_to_m: 5.65
furniture:
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [1.07, 5.59]
    size_m: [2.1, 1.8]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [0.245, 6.765]
    size_m: [0.45, 0.45]
    front_yaw_rad: 0.0
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [0.27, 1.32]
    size_m: [0.5, 1.3]
    front_yaw_rad: 0.0
  - id: bedroom_bookshelf
    room: bedroom
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [2.77, 0.195]
    size_m: [0.85, 0.35]
    front_yaw_rad: 1.5708
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [6.36, 0.445]
    size_m: [1.85, 0.85]
    front_yaw_rad: 1.5708
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [6.36, 1.545]
    size_m: [1.15, 0.55]
    front_yaw_rad: 1.5708
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [4.98, 7.805]
    size_m: [1.45, 0.45]
    front_yaw_rad: -1.5708
  - id: living_room_bookshelf
    room: living_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [3.87, 1.93]
    size_m: [0.3, 1.15]
    front_yaw_rad: 0.0
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [10.855, 0.755]
    size_m: [0.65, 0.75]
    front_yaw_rad: 3.1416
  - id: kitchen_sink
    room: kitchen
    category: sink
    names: [sink, kitchen sink]
    center_m: [10.88, 1.575]
    size_m: [0.6, 0.85]
    front_yaw_rad: 3.1416
  - id: kitchen_counter_1
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [10.88, 2.82]
    size_m: [0.6, 1.6]
    front_yaw_rad: 3.1416
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [10.88, 3.94]
    size_m: [0.6, 0.6]
    front_yaw_rad: 3.1416
  - id: kitchen_counter_2
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [8.165, 0.32]
    size_m: [0.9, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_counter_3
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [9.16, 0.32]
    size_m: [1.05, 0.6]
    front_yaw_rad: 1.5708
  - id: study_desk
    room: study
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [9.93, 7.705]
    size_m: [1.3, 0.65]
    front_yaw_rad: -1.5708
  - id: study_chair
    room: study
    category: chair
    names: [chair]
    center_m: [9.93, 7.055]
    size_m: [0.5, 0.45]
    front_yaw_rad: 1.5708
  - id: study_bookshelf_1
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [9.48, 4.615]
    size_m: [1.05, 0.35]
    front_yaw_rad: 1.5708
  - id: study_bookshelf_2
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [11.03, 5.85]
    size_m: [0.3, 0.95]
    front_yaw_rad: 3.1416
scenarios:
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': study_desk
    offset_m: [-0.2, -0.05]
    object_height_m: 0.03
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': bedroom_nightstand
    offset_m: [0.05, -0.15]
    object_height_m: 0.05
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': kitchen_counter_2
    offset_m: [0.2, 0.15]
    object_height_m: 0.04
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': bedroom_dresser
    offset_m: [0.0, 0.55]
    object_height_m: 0.1
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': living_room_tv_stand
    offset_m: [-0.1, 0.1]
    object_height_m: 0.02
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': kitchen_counter_1
    offset_m: [0.05, -0.05]
    object_height_m: 0.03
distractors:
  - object: candle
    'on': kitchen_counter_3
    offset_m: [0.15, -0.05]
    object_height_m: 0.12
  - object: picture frame
    'on': bedroom_bed
    offset_m: [0.6, 0.25]
    object_height_m: 0.2
