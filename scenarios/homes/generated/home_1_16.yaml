# A generated home: python -m scenarios.homes.generate --seed 1
# home 16, sub-seed '1:16:0'; layout: open.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_1_16
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 6.65, y_m: 4.24, yaw_rad: -2.3356}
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
    names: [lounge, living room, sitting room]
    polygon_m: [[0.0, 0.0], [3.75, 0.0], [3.75, 7.85], [0.0, 7.85]]
  - id: kitchen
    names: [kitchen, cookhouse]
    polygon_m: [[3.75, 0.0], [8.6, 0.0], [8.6, 3.24], [3.75, 3.24]]
  - id: dining_room
    names: [dining room, dining area]
    polygon_m: [[3.75, 3.24], [8.6, 3.24], [8.6, 7.85], [3.75, 7.85]]
  - id: bedroom
    names: [bedroom, bed room]
    polygon_m: [[8.6, 0.0], [12.1, 0.0], [12.1, 7.85], [8.6, 7.85]]
doors:
  - id: living_room_dining_room_door
    between: [living_room, dining_room]
    wall_x_m: 3.75
    y_from_m: 6.74
    y_to_m: 7.69
  - id: kitchen_bedroom_door
    between: [kitchen, bedroom]
    wall_x_m: 8.6
    y_from_m: 0.45
    y_to_m: 1.4
  - id: kitchen_dining_room_door
    between: [kitchen, dining_room]
    wall_y_m: 3.24
    x_from_m: 5.1
    x_to_m: 5.9
  - id: living_room_kitchen_door
    between: [living_room, kitchen]
    wall_x_m: 3.75
    y_from_m: 1.55
    y_to_m: 2.4
furniture:
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [0.445, 6.27]
    size_m: [0.85, 1.8]
    front_yaw_rad: 0.0
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [1.545, 6.27]
    size_m: [0.55, 1.1]
    front_yaw_rad: 0.0
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [3.53, 4.0]
    size_m: [0.4, 1.35]
    front_yaw_rad: 3.1416
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [4.19, 0.37]
    size_m: [0.75, 0.7]
    front_yaw_rad: 1.5708
  - id: kitchen_counter
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [5.285, 0.32]
    size_m: [1.4, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [6.305, 0.32]
    size_m: [0.6, 0.6]
    front_yaw_rad: 1.5708
  - id: dining_room_dining_table
    room: dining_room
    category: dining table
    names: [dining table, table, kitchen table]
    center_m: [6.25, 5.68]
    size_m: [1.7, 0.8]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_1
    room: dining_room
    category: chair
    names: [chair]
    center_m: [5.683, 4.98]
    size_m: [0.45, 0.5]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_2
    room: dining_room
    category: chair
    names: [chair]
    center_m: [5.683, 6.38]
    size_m: [0.45, 0.5]
    front_yaw_rad: -1.5708
  - id: dining_room_chair_3
    room: dining_room
    category: chair
    names: [chair]
    center_m: [6.25, 4.98]
    size_m: [0.45, 0.5]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_4
    room: dining_room
    category: chair
    names: [chair]
    center_m: [6.25, 6.38]
    size_m: [0.45, 0.5]
    front_yaw_rad: -1.5708
  - id: dining_room_chair_5
    room: dining_room
    category: chair
    names: [chair]
    center_m: [6.817, 4.98]
    size_m: [0.45, 0.5]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_6
    room: dining_room
    category: chair
    names: [chair]
    center_m: [6.817, 6.38]
    size_m: [0.45, 0.5]
    front_yaw_rad: -1.5708
  - id: dining_room_sideboard
    room: dining_room
    category: sideboard
    names: [sideboard, buffet, credenza]
    center_m: [7.69, 7.605]
    size_m: [1.45, 0.45]
    front_yaw_rad: -1.5708
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [10.35, 6.83]
    size_m: [1.7, 2.0]
    front_yaw_rad: -1.5708
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [11.5, 7.605]
    size_m: [0.5, 0.45]
    front_yaw_rad: -1.5708
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [9.2, 7.605]
    size_m: [0.5, 0.45]
    front_yaw_rad: -1.5708
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [8.845, 3.23]
    size_m: [0.45, 1.2]
    front_yaw_rad: 0.0
scenarios:
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': kitchen_counter
    offset_m: [0.25, 0.0]
    object_height_m: 0.05
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': bedroom_nightstand_1
    offset_m: [0.05, -0.05]
    object_height_m: 0.1
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': bedroom_nightstand_2
    offset_m: [0.0, 0.1]
    object_height_m: 0.03
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': dining_room_dining_table
    offset_m: [0.65, 0.2]
    object_height_m: 0.04
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': bedroom_dresser
    offset_m: [-0.05, 0.2]
    object_height_m: 0.03
distractors:
  - object: vase
    'on': bedroom_bed
    offset_m: [0.05, -0.55]
    object_height_m: 0.3
  - object: tissue box
    'on': living_room_tv_stand
    offset_m: [-0.1, 0.4]
    object_height_m: 0.12
  - object: candle
    'on': living_room_coffee_table
    offset_m: [-0.1, -0.05]
    object_height_m: 0.12
