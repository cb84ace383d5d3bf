# A generated home: python -m scenarios.homes.generate --seed 16
# home 2, sub-seed '16:2:1'; layout: open.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_16_2
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 5.6, y_m: 3.6, yaw_rad: 1.5688}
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
    polygon_m: [[0.0, 0.0], [4.2, 0.0], [4.2, 7.95], [0.0, 7.95]]
  - id: kitchen
    names: [kitchen, cookhouse]
    polygon_m: [[4.2, 0.0], [7.7, 0.0], [7.7, 4.33], [4.2, 4.33]]
  - id: bedroom
    names: [bedroom, master bedroom]
    polygon_m: [[4.2, 4.33], [7.7, 4.33], [7.7, 7.95], [4.2, 7.95]]
doors:
  - id: living_room_bedroom_door
    between: [living_room, bedroom]
    wall_x_m: 4.2
    y_from_m: 5.03
    y_to_m: 5.88
  - id: living_room_kitchen_door
    between: [living_room, kitchen]
    wall_x_m: 4.2
    y_from_m: 1.65
    y_to_m: 2.6
furniture:
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [0.445, 1.6]
    size_m: [0.85, 2.05]
    front_yaw_rad: 0.0
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [1.545, 1.6]
    size_m: [0.55, 0.95]
    front_yaw_rad: 0.0
  - id: living_room_end_table
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [0.27, 0.275]
    size_m: [0.5, 0.5]
    front_yaw_rad: 0.0
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [2.64, 0.22]
    size_m: [1.3, 0.4]
    front_yaw_rad: 1.5708
  - id: living_room_armchair
    room: living_room
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [0.42, 4.42]
    size_m: [0.8, 0.75]
    front_yaw_rad: 0.0
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [7.38, 0.615]
    size_m: [0.6, 0.6]
    front_yaw_rad: 3.1416
  - id: kitchen_counter_1
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [7.38, 1.585]
    size_m: [0.6, 1.3]
    front_yaw_rad: 3.1416
  - id: kitchen_counter_2
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [7.38, 2.83]
    size_m: [0.6, 1.15]
    front_yaw_rad: 3.1416
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [7.33, 3.775]
    size_m: [0.7, 0.7]
    front_yaw_rad: 3.1416
  - id: kitchen_table
    room: kitchen
    category: table
    names: [table, kitchen table, small table]
    center_m: [5.2, 0.395]
    size_m: [0.95, 0.75]
    front_yaw_rad: 1.5708
  - id: kitchen_chair_1
    room: kitchen
    category: chair
    names: [chair]
    center_m: [5.95, 0.395]
    size_m: [0.45, 0.45]
    front_yaw_rad: 3.1416
  - id: kitchen_chair_2
    room: kitchen
    category: chair
    names: [chair]
    center_m: [4.45, 0.395]
    size_m: [0.45, 0.5]
    front_yaw_rad: 0.0
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [6.655, 6.07]
    size_m: [2.05, 1.4]
    front_yaw_rad: 3.1416
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [7.455, 7.07]
    size_m: [0.45, 0.5]
    front_yaw_rad: 3.1416
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [7.455, 5.07]
    size_m: [0.45, 0.5]
    front_yaw_rad: 3.1416
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [5.07, 7.705]
    size_m: [1.15, 0.45]
    front_yaw_rad: -1.5708
  - id: bedroom_bookshelf
    room: bedroom
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [5.83, 4.5]
    size_m: [0.9, 0.3]
    front_yaw_rad: 1.5708
scenarios:
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': bedroom_nightstand_1
    offset_m: [-0.1, -0.1]
    object_height_m: 0.03
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': bedroom_dresser
    offset_m: [-0.4, 0.0]
    object_height_m: 0.04
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': living_room_end_table
    offset_m: [-0.1, 0.0]
    object_height_m: 0.05
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': kitchen_table
    offset_m: [0.15, 0.0]
    object_height_m: 0.04
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': living_room_tv_stand
    offset_m: [-0.1, 0.05]
    object_height_m: 0.1
distractors:
  - object: lamp
    'on': living_room_coffee_table
    offset_m: [-0.05, 0.1]
    object_height_m: 0.45
  - object: candle
    'on': kitchen_counter_1
    offset_m: [0.15, 0.35]
    object_height_m: 0.12
  - object: picture frame
    'on': bedroom_nightstand_2
    offset_m: [0.1, -0.05]
    object_height_m: 0.2
  - object: vase
    'on': bedroom_bed
    offset_m: [-0.8, -0.3]
    object_height_m: 0.3
