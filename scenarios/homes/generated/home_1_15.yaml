# A generated home: python -m scenarios.homes.generate --seed 1
# home 15, sub-seed '1:15:5'; layout: open.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_1_15
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 9.2, y_m: 6.61, yaw_rad: -2.2531}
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
    names: [family room, living room, den]
    polygon_m: [[0.0, 0.0], [5.0, 0.0], [5.0, 3.86], [0.0, 3.86]]
  - id: kitchen
    names: [kitchen]
    polygon_m: [[0.0, 3.86], [5.0, 3.86], [5.0, 8.4], [0.0, 8.4]]
  - id: bedroom
    names: [bedroom, bed room]
    polygon_m: [[5.0, 0.0], [8.2, 0.0], [8.2, 8.4], [5.0, 8.4]]
  - id: dining_room
    names: [dining room, diner, eating area]
    polygon_m: [[8.2, 0.0], [12.35, 0.0], [12.35, 4.81], [8.2, 4.81]]
  - id: guest_room
    names: [guest room, spare bedroom, second bedroom]
    polygon_m: [[8.2, 4.81], [12.35, 4.81], [12.35, 8.4], [8.2, 8.4]]
doors:
  - id: living_room_kitchen_door
    between: [living_room, kitchen]
    wall_y_m: 3.86
    x_from_m: 1.65
    x_to_m: 2.6
  - id: bedroom_guest_room_door
    between: [bedroom, guest_room]
    wall_x_m: 8.2
    y_from_m: 6.41
    y_to_m: 7.31
  - id: living_room_bedroom_door
    between: [living_room, bedroom]
    wall_x_m: 5.0
    y_from_m: 2.4
    y_to_m: 3.4
  - id: bedroom_dining_room_door
    between: [bedroom, dining_room]
    wall_x_m: 8.2
    y_from_m: 1.25
    y_to_m: 2.15
furniture:
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [2.24, 0.445]
    size_m: [2.2, 0.85]
    front_yaw_rad: 1.5708
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [2.24, 1.495]
    size_m: [1.2, 0.45]
    front_yaw_rad: 1.5708
  - id: living_room_end_table_1
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [3.64, 0.245]
    size_m: [0.5, 0.45]
    front_yaw_rad: 1.5708
  - id: living_room_end_table_2
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [0.815, 0.245]
    size_m: [0.55, 0.45]
    front_yaw_rad: 1.5708
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [0.22, 2.59]
    size_m: [0.4, 1.45]
    front_yaw_rad: 0.0
  - id: living_room_bookshelf
    room: living_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [4.83, 1.21]
    size_m: [0.3, 1.0]
    front_yaw_rad: 3.1416
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [0.37, 4.24]
    size_m: [0.7, 0.7]
    front_yaw_rad: 0.0
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [0.32, 4.91]
    size_m: [0.6, 0.6]
    front_yaw_rad: 0.0
  - id: kitchen_counter_1
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [0.32, 5.73]
    size_m: [0.6, 1.0]
    front_yaw_rad: 0.0
  - id: kitchen_counter_2
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [0.32, 6.85]
    size_m: [0.6, 1.2]
    front_yaw_rad: 0.0
  - id: kitchen_counter_3
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [0.6, 8.08]
    size_m: [0.95, 0.6]
    front_yaw_rad: -1.5708
  - id: kitchen_counter_4
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [1.645, 8.08]
    size_m: [1.1, 0.6]
    front_yaw_rad: -1.5708
  - id: kitchen_island
    room: kitchen
    category: island
    names: [island, kitchen island, counter]
    center_m: [3.45, 6.43]
    size_m: [0.8, 1.75]
    front_yaw_rad: 0.0
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [7.18, 4.29]
    size_m: [2.0, 1.5]
    front_yaw_rad: 3.1416
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [7.98, 5.315]
    size_m: [0.4, 0.45]
    front_yaw_rad: 3.1416
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [7.98, 3.265]
    size_m: [0.4, 0.45]
    front_yaw_rad: 3.1416
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [5.7, 8.13]
    size_m: [1.05, 0.5]
    front_yaw_rad: -1.5708
  - id: dining_room_dining_table
    room: dining_room
    category: dining table
    names: [dining table, table, kitchen table]
    center_m: [10.62, 2.79]
    size_m: [0.85, 1.55]
    front_yaw_rad: 0.0
  - id: dining_room_chair_1
    room: dining_room
    category: chair
    names: [chair]
    center_m: [9.895, 2.402]
    size_m: [0.5, 0.45]
    front_yaw_rad: 0.0
  - id: dining_room_chair_2
    room: dining_room
    category: chair
    names: [chair]
    center_m: [11.345, 2.402]
    size_m: [0.5, 0.45]
    front_yaw_rad: 3.1416
  - id: dining_room_chair_3
    room: dining_room
    category: chair
    names: [chair]
    center_m: [9.895, 3.178]
    size_m: [0.5, 0.45]
    front_yaw_rad: 0.0
  - id: dining_room_chair_4
    room: dining_room
    category: chair
    names: [chair]
    center_m: [11.345, 3.178]
    size_m: [0.5, 0.45]
    front_yaw_rad: 3.1416
  - id: dining_room_sideboard
    room: dining_room
    category: sideboard
    names: [sideboard, buffet, credenza]
    center_m: [9.61, 4.54]
    size_m: [1.4, 0.5]
    front_yaw_rad: -1.5708
  - id: dining_room_bookshelf
    room: dining_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [11.38, 4.615]
    size_m: [0.8, 0.35]
    front_yaw_rad: -1.5708
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [11.28, 5.84]
    size_m: [2.1, 1.6]
    front_yaw_rad: 3.1416
  - id: guest_room_nightstand
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [12.13, 6.94]
    size_m: [0.4, 0.5]
    front_yaw_rad: 3.1416
scenarios:
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': kitchen_counter_1
    offset_m: [0.0, 0.05]
    object_height_m: 0.04
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': dining_room_dining_table
    offset_m: [0.35, -0.25]
    object_height_m: 0.03
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': bedroom_dresser
    offset_m: [-0.25, -0.15]
    object_height_m: 0.05
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': guest_room_nightstand
    offset_m: [0.0, -0.15]
    object_height_m: 0.03
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': living_room_end_table_2
    offset_m: [-0.05, 0.0]
    object_height_m: 0.03
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': living_room_tv_stand
    offset_m: [-0.05, 0.0]
    object_height_m: 0.02
distractors:
  - object: bowl
    'on': kitchen_counter_2
    offset_m: [0.0, -0.4]
    object_height_m: 0.08
  - object: lamp
    'on': dining_room_sideboard
    offset_m: [0.5, 0.0]
    object_height_m: 0.45
  - object: tissue box
    'on': living_room_coffee_table
    offset_m: [-0.25, -0.05]
    object_height_m: 0.12
