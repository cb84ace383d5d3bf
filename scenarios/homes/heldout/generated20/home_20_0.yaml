# A generated home: python -m scenarios.homes.generate --seed 20
# home 0, sub-seed '20:0:6'; layout: open.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_20_0
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 0.7, y_m: 1.3, yaw_rad: 0.969}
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
  - id: living_room
    names: [living room, lounge, sitting room]
    polygon_m: [[0.0, 0.0], [4.5, 0.0], [4.5, 3.41], [0.0, 3.41]]
  - id: guest_room
    names: [second bedroom, spare room, guest room]
    polygon_m: [[0.0, 3.41], [4.5, 3.41], [4.5, 8.4], [0.0, 8.4]]
  - id: kitchen
    names: [kitchen, cookhouse]
    polygon_m: [[4.5, 0.0], [9.2, 0.0], [9.2, 4.76], [4.5, 4.76]]
  - id: study
    names: [study, office, den]
    polygon_m: [[4.5, 4.76], [9.2, 4.76], [9.2, 8.4], [4.5, 8.4]]
  - id: dining_room
    names: [dining room, dining area]
    polygon_m: [[9.2, 0.0], [13.0, 0.0], [13.0, 4.01], [9.2, 4.01]]
  - id: bedroom
    names: [bedroom, sleeping room]
    polygon_m: [[9.2, 4.01], [13.0, 4.01], [13.0, 8.4], [9.2, 8.4]]
doors:
  - id: living_room_guest_room_door
    between: [living_room, guest_room]
    wall_y_m: 3.41
    x_from_m: 2.05
    x_to_m: 3.05
  - id: study_bedroom_door
    between: [study, bedroom]
    wall_x_m: 9.2
    y_from_m: 6.81
    y_to_m: 7.71
  - id: guest_room_study_door
    between: [guest_room, study]
    wall_x_m: 4.5
    y_from_m: 6.21
    y_to_m: 7.06
  - id: kitchen_dining_room_door
    between: [kitchen, dining_room]
    wall_x_m: 9.2
    y_from_m: 1.45
    y_to_m: 2.4
  - id: guest_room_kitchen_door
    between: [guest_room, kitchen]
    wall_x_m: 4.5
    y_from_m: 3.56
    y_to_m: 4.41
furniture:
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [2.93, 0.47]
    size_m: [2.2, 0.9]
    front_yaw_rad: 1.5708
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [2.93, 1.545]
    size_m: [0.9, 0.45]
    front_yaw_rad: 1.5708
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [0.81, 3.19]
    size_m: [1.25, 0.4]
    front_yaw_rad: -1.5708
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [2.25, 7.355]
    size_m: [1.45, 2.05]
    front_yaw_rad: -1.5708
  - id: guest_room_nightstand_1
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [3.225, 8.155]
    size_m: [0.4, 0.45]
    front_yaw_rad: -1.5708
  - id: guest_room_nightstand_2
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [1.275, 8.155]
    size_m: [0.4, 0.45]
    front_yaw_rad: -1.5708
  - id: guest_room_dresser
    room: guest_room
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [0.245, 4.68]
    size_m: [0.45, 1.0]
    front_yaw_rad: 0.0
  - id: guest_room_bookshelf
    room: guest_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [0.195, 7.16]
    size_m: [0.35, 1.0]
    front_yaw_rad: 0.0
  - id: kitchen_counter_1
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [5.08, 0.32]
    size_m: [1.0, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [5.9, 0.32]
    size_m: [0.6, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_counter_2
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [6.82, 0.32]
    size_m: [1.2, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [7.84, 0.37]
    size_m: [0.8, 0.7]
    front_yaw_rad: 1.5708
  - id: kitchen_counter_3
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [6.57, 4.44]
    size_m: [1.1, 0.6]
    front_yaw_rad: -1.5708
  - id: kitchen_counter_4
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [7.84, 4.44]
    size_m: [1.4, 0.6]
    front_yaw_rad: -1.5708
  - id: study_desk
    room: study
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [8.855, 5.5]
    size_m: [0.65, 1.4]
    front_yaw_rad: 3.1416
  - id: study_chair
    room: study
    category: chair
    names: [chair]
    center_m: [8.205, 5.5]
    size_m: [0.45, 0.5]
    front_yaw_rad: 0.0
  - id: study_bookshelf
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [6.42, 4.93]
    size_m: [1.05, 0.3]
    front_yaw_rad: 1.5708
  - id: dining_room_dining_table
    room: dining_room
    category: dining table
    names: [dining table, table, kitchen table]
    center_m: [11.39, 1.62]
    size_m: [1.4, 0.9]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_1
    room: dining_room
    category: chair
    names: [chair]
    center_m: [11.04, 0.87]
    size_m: [0.5, 0.5]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_2
    room: dining_room
    category: chair
    names: [chair]
    center_m: [11.04, 2.37]
    size_m: [0.5, 0.5]
    front_yaw_rad: -1.5708
  - id: dining_room_chair_3
    room: dining_room
    category: chair
    names: [chair]
    center_m: [11.74, 0.87]
    size_m: [0.5, 0.5]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_4
    room: dining_room
    category: chair
    names: [chair]
    center_m: [11.74, 2.37]
    size_m: [0.5, 0.5]
    front_yaw_rad: -1.5708
  - id: dining_room_bookshelf
    room: dining_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [12.83, 0.55]
    size_m: [0.3, 1.0]
    front_yaw_rad: 3.1416
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [11.72, 7.38]
    size_m: [1.4, 2.0]
    front_yaw_rad: -1.5708
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [12.72, 8.155]
    size_m: [0.5, 0.45]
    front_yaw_rad: -1.5708
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [10.72, 8.155]
    size_m: [0.5, 0.45]
    front_yaw_rad: -1.5708
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [9.85, 4.255]
    size_m: [1.0, 0.45]
    front_yaw_rad: 1.5708
scenarios:
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': living_room_tv_stand
    offset_m: [0.35, 0.05]
    object_height_m: 0.02
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': bedroom_bed
    offset_m: [0.0, -0.3]
    object_height_m: 0.05
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': kitchen_counter_1
    offset_m: [0.25, -0.15]
    object_height_m: 0.04
distractors:
  - object: lamp
    'on': kitchen_counter_4
    offset_m: [-0.6, 0.15]
    object_height_m: 0.45
  - object: candle
    'on': guest_room_bed
    offset_m: [0.2, 0.85]
    object_height_m: 0.12
  - object: bowl
    'on': kitchen_counter_2
    offset_m: [0.45, 0.2]
    object_height_m: 0.08
  - object: plant
    'on': guest_room_dresser
    offset_m: [0.1, -0.35]
    object_height_m: 0.35
