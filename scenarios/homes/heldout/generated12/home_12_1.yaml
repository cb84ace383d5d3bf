# A generated home: python -m scenarios.homes.generate --seed 12
# home 1, sub-seed '12:1:1'; layout: hallway east-west.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_12_1
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 5.3, y_m: 0.6, yaw_rad: -1.6583}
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
  - id: hallway
    names: [hallway, hall, corridor]
    polygon_m: [[0.0, 0.0], [15.75, 0.0], [15.75, 1.85], [0.0, 1.85]]
  - id: bedroom
    names: [bedroom, bed room]
    polygon_m: [[0.0, -3.45], [3.55, -3.45], [3.55, 0.0], [0.0, 0.0]]
  - id: kitchen
    names: [kitchen, cookhouse]
    polygon_m: [[3.55, -4.05], [8.05, -4.05], [8.05, 0.0], [3.55, 0.0]]
  - id: living_room
    names: [sitting room, living room, lounge]
    polygon_m: [[8.05, -3.95], [12.200000000000001, -3.95], [12.200000000000001, 0.0], [8.05, 0.0]]
  - id: guest_room
    names: [spare bedroom, guest room]
    polygon_m: [[12.2, -3.55], [15.75, -3.55], [15.75, 0.0], [12.2, 0.0]]
doors:
  - id: bedroom_door
    between: [hallway, bedroom]
    wall_y_m: 0.0
    x_from_m: 1.9
    x_to_m: 2.75
  - id: kitchen_door
    between: [hallway, kitchen]
    wall_y_m: 0.0
    x_from_m: 4.2
    x_to_m: 5.0
  - id: living_room_door
    between: [hallway, living_room]
    wall_y_m: 0.0
    x_from_m: 9.85
    x_to_m: 10.75
  - id: guest_room_door
    between: [hallway, guest_room]
    wall_y_m: 0.0
    x_from_m: 13.25
    x_to_m: 14.1
  - id: kitchen_living_room_door
    between: [kitchen, living_room]
    wall_x_m: 8.05
    y_from_m: -2.25
    y_to_m: -1.4
furniture:
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [2.53, -2.22]
    size_m: [2.0, 1.5]
    front_yaw_rad: 3.1416
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [3.33, -1.22]
    size_m: [0.4, 0.4]
    front_yaw_rad: 3.1416
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [3.33, -3.22]
    size_m: [0.4, 0.4]
    front_yaw_rad: 3.1416
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [0.245, -1.01]
    size_m: [0.45, 1.3]
    front_yaw_rad: 0.0
  - id: bedroom_bookshelf
    room: bedroom
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [0.17, -2.85]
    size_m: [0.3, 1.1]
    front_yaw_rad: 0.0
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [3.995, -3.705]
    size_m: [0.75, 0.65]
    front_yaw_rad: 1.5708
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [4.69, -3.73]
    size_m: [0.6, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_sink
    room: kitchen
    category: sink
    names: [sink, kitchen sink]
    center_m: [5.46, -3.73]
    size_m: [0.9, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_counter_1
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [6.605, -3.73]
    size_m: [1.35, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_counter_2
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [3.87, -2.66]
    size_m: [0.6, 1.15]
    front_yaw_rad: 0.0
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [10.51, -3.48]
    size_m: [2.05, 0.9]
    front_yaw_rad: 1.5708
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [10.51, -2.33]
    size_m: [0.9, 0.6]
    front_yaw_rad: 1.5708
  - id: living_room_end_table_1
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [11.86, -3.68]
    size_m: [0.55, 0.5]
    front_yaw_rad: 1.5708
  - id: living_room_end_table_2
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [9.16, -3.68]
    size_m: [0.55, 0.5]
    front_yaw_rad: 1.5708
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [11.955, -1.08]
    size_m: [0.45, 1.55]
    front_yaw_rad: 3.1416
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [13.5, -2.48]
    size_m: [1.4, 2.1]
    front_yaw_rad: 1.5708
  - id: guest_room_nightstand_1
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [14.45, -3.305]
    size_m: [0.4, 0.45]
    front_yaw_rad: 1.5708
  - id: guest_room_nightstand_2
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [12.55, -3.305]
    size_m: [0.4, 0.45]
    front_yaw_rad: 1.5708
  - id: guest_room_desk
    room: guest_room
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [15.455, -0.68]
    size_m: [0.55, 1.25]
    front_yaw_rad: 3.1416
  - id: guest_room_chair
    room: guest_room
    category: chair
    names: [chair]
    center_m: [14.855, -0.68]
    size_m: [0.45, 0.45]
    front_yaw_rad: 0.0
scenarios:
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': guest_room_nightstand_2
    offset_m: [0.05, 0.05]
    object_height_m: 0.03
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': living_room_tv_stand
    offset_m: [-0.05, 0.1]
    object_height_m: 0.05
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': kitchen_counter_2
    offset_m: [0.0, 0.35]
    object_height_m: 0.1
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': living_room_end_table_2
    offset_m: [0.05, 0.05]
    object_height_m: 0.03
distractors:
  - object: picture frame
    'on': bedroom_dresser
    offset_m: [-0.05, -0.15]
    object_height_m: 0.2
  - object: plant
    'on': guest_room_nightstand_1
    offset_m: [0.1, -0.15]
    object_height_m: 0.35
  - object: vase
    'on': bedroom_bed
    offset_m: [0.85, 0.6]
    object_height_m: 0.3
  - object: lamp
    'on': guest_room_bed
    offset_m: [-0.55, 0.8]
    object_height_m: 0.45
