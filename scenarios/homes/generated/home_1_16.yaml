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
  start: {x_m: 4.55, y_m: 1.3, yaw_rad: -2.315}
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
    center_m: [4.96, 0.37]
    size_m: [0.75, 0.7]
    front_yaw_rad: 1.5708
  - id: kitchen_counter
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [6.055, 0.32]
    size_m: [1.4, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [7.075, 0.32]
    size_m: [0.6, 0.6]
    front_yaw_rad: 1.5708
  - id: dining_room_dining_table
    room: dining_room
    category: dining table
    names: [dining table, table, kitchen table]
    center_m: [6.2, 5.58]
    size_m: [0.85, 1.8]
    front_yaw_rad: 0.0
  - id: dining_room_chair_1
    room: dining_room
    category: chair
    names: [chair]
    center_m: [5.475, 4.98]
    size_m: [0.5, 0.45]
    front_yaw_rad: 0.0
  - id: dining_room_chair_2
    room: dining_room
    category: chair
    names: [chair]
    center_m: [6.925, 4.98]
    size_m: [0.5, 0.45]
    front_yaw_rad: 3.1416
  - id: dining_room_chair_3
    room: dining_room
    category: chair
    names: [chair]
    center_m: [5.475, 5.58]
    size_m: [0.5, 0.45]
    front_yaw_rad: 0.0
  - id: dining_room_chair_4
    room: dining_room
    category: chair
    names: [chair]
    center_m: [6.925, 5.58]
    size_m: [0.5, 0.45]
    front_yaw_rad: 3.1416
  - id: dining_room_chair_5
    room: dining_room
    category: chair
    names: [chair]
    center_m: [5.475, 6.18]
    size_m: [0.5, 0.45]
    front_yaw_rad: 0.0
  - id: dining_room_chair_6
    room: dining_room
    category: chair
    names: [chair]
    center_m: [6.925, 6.18]
    size_m: [0.5, 0.45]
    front_yaw_rad: 3.1416
  - id: dining_room_chair_7
    room: dining_room
    category: chair
    names: [chair]
    center_m: [6.2, 4.38]
    size_m: [0.45, 0.5]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_8
    room: dining_room
    category: chair
    names: [chair]
    center_m: [6.2, 6.78]
    size_m: [0.45, 0.5]
    front_yaw_rad: -1.5708
  - id: dining_room_sideboard
    room: dining_room
    category: sideboard
    names: [sideboard, buffet, credenza]
    center_m: [7.82, 7.605]
    size_m: [1.4, 0.45]
    front_yaw_rad: -1.5708
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [11.08, 4.05]
    size_m: [2.0, 1.55]
    front_yaw_rad: 3.1416
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [11.855, 5.1]
    size_m: [0.45, 0.45]
    front_yaw_rad: 3.1416
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [11.855, 3.0]
    size_m: [0.45, 0.45]
    front_yaw_rad: 3.1416
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [10.36, 0.27]
    size_m: [1.25, 0.5]
    front_yaw_rad: 1.5708
scenarios:
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': dining_room_dining_table
    offset_m: [0.05, 0.75]
    object_height_m: 0.04
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': kitchen_counter
    offset_m: [-0.6, 0.15]
    object_height_m: 0.04
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': bedroom_nightstand_1
    offset_m: [0.05, -0.1]
    object_height_m: 0.03
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': living_room_coffee_table
    offset_m: [0.0, 0.0]
    object_height_m: 0.05
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': dining_room_sideboard
    offset_m: [-0.6, -0.1]
    object_height_m: 0.02
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': living_room_tv_stand
    offset_m: [0.05, 0.15]
    object_height_m: 0.03
distractors:
  - object: candle
    'on': bedroom_dresser
    offset_m: [0.25, 0.05]
    object_height_m: 0.12
  - object: vase
    'on': bedroom_nightstand_2
    offset_m: [-0.05, -0.1]
    object_height_m: 0.3
  - object: picture frame
    'on': bedroom_bed
    offset_m: [0.2, 0.5]
    object_height_m: 0.2
