# A generated home: python -m scenarios.homes.generate --seed 1
# home 14, sub-seed '1:14:2'; layout: open.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_1_14
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 7.05, y_m: 5.1, yaw_rad: 2.4878}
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
    polygon_m: [[0.0, 0.0], [3.95, 0.0], [3.95, 3.17], [0.0, 3.17]]
  - id: kitchen
    names: [kitchen]
    polygon_m: [[0.0, 3.17], [3.95, 3.17], [3.95, 6.55], [0.0, 6.55]]
  - id: guest_room
    names: [guest room, spare bedroom, second bedroom]
    polygon_m: [[3.95, 0.0], [7.6, 0.0], [7.6, 6.55], [3.95, 6.55]]
  - id: dining_room
    names: [dining room, diner, eating area]
    polygon_m: [[7.6, 0.0], [12.2, 0.0], [12.2, 6.55], [7.6, 6.55]]
doors:
  - id: bedroom_guest_room_door
    between: [bedroom, guest_room]
    wall_x_m: 3.95
    y_from_m: 0.7
    y_to_m: 1.55
  - id: guest_room_dining_room_door
    between: [guest_room, dining_room]
    wall_x_m: 7.6
    y_from_m: 4.95
    y_to_m: 5.75
  - id: kitchen_guest_room_door
    between: [kitchen, guest_room]
    wall_x_m: 3.95
    y_from_m: 4.32
    y_to_m: 5.32
furniture:
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [1.6, 1.045]
    size_m: [1.5, 2.05]
    front_yaw_rad: 1.5708
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [2.65, 0.245]
    size_m: [0.5, 0.45]
    front_yaw_rad: 1.5708
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [0.55, 0.245]
    size_m: [0.5, 0.45]
    front_yaw_rad: 1.5708
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [0.95, 2.925]
    size_m: [1.3, 0.45]
    front_yaw_rad: -1.5708
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [0.345, 3.55]
    size_m: [0.65, 0.7]
    front_yaw_rad: 0.0
  - id: kitchen_sink
    room: kitchen
    category: sink
    names: [sink, kitchen sink]
    center_m: [0.32, 4.32]
    size_m: [0.6, 0.8]
    front_yaw_rad: 0.0
  - id: kitchen_counter
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [0.32, 5.14]
    size_m: [0.6, 0.8]
    front_yaw_rad: 0.0
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [0.32, 5.86]
    size_m: [0.6, 0.6]
    front_yaw_rad: 0.0
  - id: kitchen_table
    room: kitchen
    category: table
    names: [table, kitchen table, small table]
    center_m: [2.64, 6.13]
    size_m: [1.0, 0.8]
    front_yaw_rad: -1.5708
  - id: kitchen_chair_1
    room: kitchen
    category: chair
    names: [chair]
    center_m: [3.415, 6.13]
    size_m: [0.45, 0.5]
    front_yaw_rad: 3.1416
  - id: kitchen_chair_2
    room: kitchen
    category: chair
    names: [chair]
    center_m: [1.865, 6.13]
    size_m: [0.45, 0.45]
    front_yaw_rad: 0.0
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [6.36, 1.02]
    size_m: [1.7, 2.0]
    front_yaw_rad: 1.5708
  - id: guest_room_nightstand
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [5.26, 0.22]
    size_m: [0.4, 0.4]
    front_yaw_rad: 1.5708
  - id: dining_room_dining_table
    room: dining_room
    category: dining table
    names: [dining table, table, kitchen table]
    center_m: [9.9, 3.27]
    size_m: [1.6, 0.8]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_1
    room: dining_room
    category: chair
    names: [chair]
    center_m: [9.5, 2.57]
    size_m: [0.45, 0.5]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_2
    room: dining_room
    category: chair
    names: [chair]
    center_m: [9.5, 3.97]
    size_m: [0.45, 0.5]
    front_yaw_rad: -1.5708
  - id: dining_room_chair_3
    room: dining_room
    category: chair
    names: [chair]
    center_m: [10.3, 2.57]
    size_m: [0.45, 0.5]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_4
    room: dining_room
    category: chair
    names: [chair]
    center_m: [10.3, 3.97]
    size_m: [0.45, 0.5]
    front_yaw_rad: -1.5708
  - id: dining_room_chair_5
    room: dining_room
    category: chair
    names: [chair]
    center_m: [8.8, 3.27]
    size_m: [0.5, 0.45]
    front_yaw_rad: 0.0
  - id: dining_room_chair_6
    room: dining_room
    category: chair
    names: [chair]
    center_m: [11.0, 3.27]
    size_m: [0.5, 0.45]
    front_yaw_rad: 3.1416
  - id: dining_room_sideboard
    room: dining_room
    category: sideboard
    names: [sideboard, buffet, credenza]
    center_m: [11.02, 0.245]
    size_m: [1.25, 0.45]
    front_yaw_rad: 1.5708
  - id: dining_room_bookshelf
    room: dining_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [7.77, 2.29]
    size_m: [0.3, 1.0]
    front_yaw_rad: 0.0
scenarios:
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': kitchen_table
    offset_m: [-0.3, 0.2]
    object_height_m: 0.04
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': guest_room_bed
    offset_m: [0.15, -0.75]
    object_height_m: 0.1
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': bedroom_bed
    offset_m: [-0.3, 0.3]
    object_height_m: 0.02
distractors:
  - object: candle
    'on': bedroom_dresser
    offset_m: [-0.2, 0.05]
    object_height_m: 0.12
  - object: bowl
    'on': bedroom_nightstand_2
    offset_m: [-0.1, 0.15]
    object_height_m: 0.08
