# A generated home: python -m scenarios.homes.generate --seed 2
# home 2, sub-seed '2:2:0'; layout: open.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_2_2
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 2.2, y_m: 6.7, yaw_rad: -2.9461}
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
    polygon_m: [[0.0, 0.0], [4.2, 0.0], [4.2, 7.5], [0.0, 7.5]]
  - id: dining_room
    names: [dining room, dining area]
    polygon_m: [[4.2, 0.0], [8.05, 0.0], [8.05, 3.25], [4.2, 3.25]]
  - id: kitchen
    names: [kitchen, galley]
    polygon_m: [[4.2, 3.25], [8.05, 3.25], [8.05, 7.5], [4.2, 7.5]]
doors:
  - id: living_room_dining_room_door
    between: [living_room, dining_room]
    wall_x_m: 4.2
    y_from_m: 0.55
    y_to_m: 1.35
  - id: living_room_kitchen_door
    between: [living_room, kitchen]
    wall_x_m: 4.2
    y_from_m: 6.35
    y_to_m: 7.15
furniture:
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [0.495, 5.59]
    size_m: [0.95, 2.2]
    front_yaw_rad: 0.0
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [1.62, 5.59]
    size_m: [0.5, 1.1]
    front_yaw_rad: 0.0
  - id: living_room_end_table
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [0.245, 7.015]
    size_m: [0.45, 0.55]
    front_yaw_rad: 0.0
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [3.955, 3.77]
    size_m: [0.45, 1.6]
    front_yaw_rad: 3.1416
  - id: living_room_armchair
    room: living_room
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [0.42, 0.46]
    size_m: [0.8, 0.85]
    front_yaw_rad: 0.0
  - id: living_room_side_table
    room: living_room
    category: side table
    names: [side table, small table, little table, table]
    center_m: [0.27, 1.185]
    size_m: [0.5, 0.5]
    front_yaw_rad: 0.0
  - id: living_room_console_table
    room: living_room
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [0.195, 3.0]
    size_m: [0.35, 0.95]
    front_yaw_rad: 0.0
  - id: dining_room_dining_table
    room: dining_room
    category: dining table
    names: [dining table, table, kitchen table]
    center_m: [6.55, 1.69]
    size_m: [1.4, 0.8]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_1
    room: dining_room
    category: chair
    names: [chair]
    center_m: [6.2, 1.015]
    size_m: [0.5, 0.45]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_2
    room: dining_room
    category: chair
    names: [chair]
    center_m: [6.2, 2.365]
    size_m: [0.5, 0.45]
    front_yaw_rad: -1.5708
  - id: dining_room_chair_3
    room: dining_room
    category: chair
    names: [chair]
    center_m: [6.9, 1.015]
    size_m: [0.5, 0.45]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_4
    room: dining_room
    category: chair
    names: [chair]
    center_m: [6.9, 2.365]
    size_m: [0.5, 0.45]
    front_yaw_rad: -1.5708
  - id: dining_room_bookshelf
    room: dining_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [4.82, 3.08]
    size_m: [1.05, 0.3]
    front_yaw_rad: -1.5708
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [7.68, 4.51]
    size_m: [0.7, 0.75]
    front_yaw_rad: 3.1416
  - id: kitchen_counter_1
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [7.73, 5.38]
    size_m: [0.6, 0.95]
    front_yaw_rad: 3.1416
  - id: kitchen_counter_2
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [7.73, 6.3]
    size_m: [0.6, 0.85]
    front_yaw_rad: 3.1416
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [7.73, 7.045]
    size_m: [0.6, 0.6]
    front_yaw_rad: 3.1416
scenarios:
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': living_room_coffee_table
    offset_m: [-0.1, -0.2]
    object_height_m: 0.04
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': kitchen_counter_1
    offset_m: [-0.1, 0.3]
    object_height_m: 0.03
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': living_room_tv_stand
    offset_m: [-0.05, -0.2]
    object_height_m: 0.03
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': kitchen_counter_2
    offset_m: [-0.1, 0.1]
    object_height_m: 0.05
distractors:
  - object: candle
    'on': living_room_side_table
    offset_m: [0.15, -0.1]
    object_height_m: 0.12
  - object: bowl
    'on': dining_room_dining_table
    offset_m: [-0.25, -0.2]
    object_height_m: 0.08
  - object: vase
    'on': living_room_end_table
    offset_m: [0.15, -0.1]
    object_height_m: 0.3
  - object: tissue box
    'on': living_room_console_table
    offset_m: [0.0, -0.2]
    object_height_m: 0.12
