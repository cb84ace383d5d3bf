# A generated home: python -m scenarios.homes.generate --seed 1
# home 13, sub-seed '1:13:4'; layout: open.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_1_13
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 4.55, y_m: 2.7, yaw_rad: -1.3219}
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
    names: [sitting room, living room, lounge]
    polygon_m: [[0.0, 0.0], [3.35, 0.0], [3.35, 7.0], [0.0, 7.0]]
  - id: kitchen
    names: [kitchen, cookhouse]
    polygon_m: [[3.35, 0.0], [8.3, 0.0], [8.3, 3.35], [3.35, 3.35]]
  - id: guest_room
    names: [guest room, spare bedroom, second bedroom]
    polygon_m: [[3.35, 3.35], [8.3, 3.35], [8.3, 7.0], [3.35, 7.0]]
  - id: bedroom
    names: [bedroom, sleeping room]
    polygon_m: [[8.3, 0.0], [12.850000000000001, 0.0], [12.850000000000001, 3.35], [8.3, 3.35]]
  - id: dining_room
    names: [dining room, diner, eating area]
    polygon_m: [[8.3, 3.35], [12.850000000000001, 3.35], [12.850000000000001, 7.0], [8.3, 7.0]]
doors:
  - id: kitchen_guest_room_door
    between: [kitchen, guest_room]
    wall_y_m: 3.35
    x_from_m: 6.05
    x_to_m: 6.85
  - id: kitchen_bedroom_door
    between: [kitchen, bedroom]
    wall_x_m: 8.3
    y_from_m: 0.8
    y_to_m: 1.75
  - id: guest_room_dining_room_door
    between: [guest_room, dining_room]
    wall_x_m: 8.3
    y_from_m: 4.5
    y_to_m: 5.4
  - id: living_room_kitchen_door
    between: [living_room, kitchen]
    wall_x_m: 3.35
    y_from_m: 2.1
    y_to_m: 3.1
furniture:
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [1.59, 0.495]
    size_m: [1.9, 0.95]
    front_yaw_rad: 1.5708
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [1.59, 1.595]
    size_m: [0.95, 0.45]
    front_yaw_rad: 1.5708
  - id: living_room_end_table_1
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [2.865, 0.295]
    size_m: [0.55, 0.55]
    front_yaw_rad: 1.5708
  - id: living_room_end_table_2
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [0.315, 0.245]
    size_m: [0.55, 0.45]
    front_yaw_rad: 1.5708
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [1.04, 6.755]
    size_m: [1.6, 0.45]
    front_yaw_rad: -1.5708
  - id: living_room_armchair
    room: living_room
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [0.395, 4.61]
    size_m: [0.75, 0.8]
    front_yaw_rad: 0.0
  - id: living_room_side_table
    room: living_room
    category: side table
    names: [side table, small table, little table, table]
    center_m: [0.245, 5.31]
    size_m: [0.45, 0.5]
    front_yaw_rad: 0.0
  - id: living_room_bookshelf
    room: living_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [0.195, 2.79]
    size_m: [0.35, 0.8]
    front_yaw_rad: 0.0
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [4.075, 0.37]
    size_m: [0.7, 0.7]
    front_yaw_rad: 1.5708
  - id: kitchen_sink
    room: kitchen
    category: sink
    names: [sink, kitchen sink]
    center_m: [4.87, 0.32]
    size_m: [0.85, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [5.615, 0.32]
    size_m: [0.6, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_counter
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [6.735, 0.32]
    size_m: [1.6, 0.6]
    front_yaw_rad: 1.5708
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [4.46, 5.98]
    size_m: [0.95, 2.0]
    front_yaw_rad: -1.5708
  - id: guest_room_nightstand_1
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [5.21, 6.755]
    size_m: [0.45, 0.45]
    front_yaw_rad: -1.5708
  - id: guest_room_nightstand_2
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [3.71, 6.755]
    size_m: [0.45, 0.45]
    front_yaw_rad: -1.5708
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [11.78, 1.09]
    size_m: [2.1, 1.75]
    front_yaw_rad: 3.1416
  - id: bedroom_nightstand
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [12.605, 2.24]
    size_m: [0.45, 0.45]
    front_yaw_rad: 3.1416
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [10.45, 3.105]
    size_m: [1.3, 0.45]
    front_yaw_rad: -1.5708
  - id: dining_room_dining_table
    room: dining_room
    category: dining table
    names: [dining table, table, kitchen table]
    center_m: [10.58, 5.17]
    size_m: [1.4, 0.85]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_1
    room: dining_room
    category: chair
    names: [chair]
    center_m: [10.23, 4.47]
    size_m: [0.45, 0.45]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_2
    room: dining_room
    category: chair
    names: [chair]
    center_m: [10.23, 5.87]
    size_m: [0.45, 0.45]
    front_yaw_rad: -1.5708
  - id: dining_room_chair_3
    room: dining_room
    category: chair
    names: [chair]
    center_m: [10.93, 4.47]
    size_m: [0.45, 0.45]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_4
    room: dining_room
    category: chair
    names: [chair]
    center_m: [10.93, 5.87]
    size_m: [0.45, 0.45]
    front_yaw_rad: -1.5708
  - id: dining_room_sideboard
    room: dining_room
    category: sideboard
    names: [sideboard, buffet, credenza]
    center_m: [12.58, 5.52]
    size_m: [0.5, 1.55]
    front_yaw_rad: 3.1416
scenarios:
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': guest_room_bed
    offset_m: [0.3, -0.75]
    object_height_m: 0.03
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': dining_room_dining_table
    offset_m: [0.25, 0.3]
    object_height_m: 0.04
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': guest_room_nightstand_2
    offset_m: [0.05, 0.1]
    object_height_m: 0.1
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': living_room_coffee_table
    offset_m: [0.1, 0.1]
    object_height_m: 0.03
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': guest_room_nightstand_1
    offset_m: [0.0, 0.0]
    object_height_m: 0.03
distractors:
  - object: picture frame
    'on': living_room_end_table_2
    offset_m: [-0.05, 0.1]
    object_height_m: 0.2
  - object: candle
    'on': living_room_side_table
    offset_m: [0.05, 0.05]
    object_height_m: 0.12
  - object: bowl
    'on': living_room_end_table_1
    offset_m: [0.1, -0.1]
    object_height_m: 0.08
  - object: vase
    'on': bedroom_dresser
    offset_m: [-0.1, 0.1]
    object_height_m: 0.3
