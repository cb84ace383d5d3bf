# A generated home: python -m scenarios.homes.generate --seed 15
# home 3, sub-seed '15:3:0'; layout: open.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_15_3
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 7.55, y_m: 6.07, yaw_rad: -2.2054}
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
    polygon_m: [[0.0, 0.0], [4.25, 0.0], [4.25, 8.05], [0.0, 8.05]]
  - id: guest_room
    names: [guest room, spare bedroom, second bedroom]
    polygon_m: [[4.25, 0.0], [8.15, 0.0], [8.15, 4.27], [4.25, 4.27]]
  - id: bedroom
    names: [bedroom, bed room]
    polygon_m: [[4.25, 4.27], [8.15, 4.27], [8.15, 8.05], [4.25, 8.05]]
  - id: kitchen
    names: [kitchen, galley]
    polygon_m: [[8.15, 0.0], [12.65, 0.0], [12.65, 8.05], [8.15, 8.05]]
doors:
  - id: guest_room_kitchen_door
    between: [guest_room, kitchen]
    wall_x_m: 8.15
    y_from_m: 1.45
    y_to_m: 2.25
  - id: living_room_guest_room_door
    between: [living_room, guest_room]
    wall_x_m: 4.25
    y_from_m: 2.6
    y_to_m: 3.6
  - id: bedroom_kitchen_door
    between: [bedroom, kitchen]
    wall_x_m: 8.15
    y_from_m: 5.52
    y_to_m: 6.32
furniture:
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [3.1, 0.445]
    size_m: [2.0, 0.85]
    front_yaw_rad: 1.5708
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [3.1, 1.57]
    size_m: [1.1, 0.6]
    front_yaw_rad: 1.5708
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [2.46, 7.805]
    size_m: [1.25, 0.45]
    front_yaw_rad: -1.5708
  - id: living_room_bookshelf
    room: living_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [0.195, 4.54]
    size_m: [0.35, 1.1]
    front_yaw_rad: 0.0
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [5.62, 1.07]
    size_m: [1.6, 2.1]
    front_yaw_rad: 1.5708
  - id: guest_room_nightstand_1
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [6.695, 0.245]
    size_m: [0.45, 0.45]
    front_yaw_rad: 1.5708
  - id: guest_room_nightstand_2
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [4.545, 0.245]
    size_m: [0.45, 0.45]
    front_yaw_rad: 1.5708
  - id: guest_room_bookshelf
    room: guest_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [7.16, 4.1]
    size_m: [0.8, 0.3]
    front_yaw_rad: -1.5708
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [5.27, 6.1]
    size_m: [2.0, 1.7]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [4.47, 7.2]
    size_m: [0.4, 0.4]
    front_yaw_rad: 0.0
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [7.14, 7.78]
    size_m: [1.1, 0.5]
    front_yaw_rad: -1.5708
  - id: bedroom_bookshelf
    room: bedroom
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [4.76, 4.44]
    size_m: [0.9, 0.3]
    front_yaw_rad: 1.5708
  - id: kitchen_counter_1
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [12.33, 2.19]
    size_m: [0.6, 1.25]
    front_yaw_rad: 3.1416
  - id: kitchen_counter_2
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [12.33, 3.46]
    size_m: [0.6, 1.25]
    front_yaw_rad: 3.1416
  - id: kitchen_sink
    room: kitchen
    category: sink
    names: [sink, kitchen sink]
    center_m: [12.33, 4.53]
    size_m: [0.6, 0.85]
    front_yaw_rad: 3.1416
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [12.33, 5.275]
    size_m: [0.6, 0.6]
    front_yaw_rad: 3.1416
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [12.28, 5.945]
    size_m: [0.7, 0.7]
    front_yaw_rad: 3.1416
  - id: kitchen_island
    room: kitchen
    category: island
    names: [island, kitchen island, counter]
    center_m: [10.33, 3.79]
    size_m: [1.6, 0.85]
    front_yaw_rad: 1.5708
scenarios:
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': bedroom_bed
    offset_m: [-0.7, -0.05]
    object_height_m: 0.05
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': guest_room_bed
    offset_m: [-0.5, -0.1]
    object_height_m: 0.03
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': kitchen_island
    offset_m: [0.1, 0.0]
    object_height_m: 0.03
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': living_room_tv_stand
    offset_m: [0.3, -0.15]
    object_height_m: 0.03
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': guest_room_nightstand_1
    offset_m: [0.0, 0.1]
    object_height_m: 0.04
distractors:
  - object: picture frame
    'on': living_room_coffee_table
    offset_m: [-0.1, 0.15]
    object_height_m: 0.2
  - object: vase
    'on': kitchen_counter_2
    offset_m: [0.15, 0.15]
    object_height_m: 0.3
  - object: lamp
    'on': bedroom_dresser
    offset_m: [-0.45, -0.15]
    object_height_m: 0.45
  - object: plant
    'on': bedroom_nightstand
    offset_m: [0.0, 0.0]
    object_height_m: 0.35
