# A generated home: python -m scenarios.homes.generate --seed 13
# home 2, sub-seed '13:2:2'; layout: hallway east-west.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_13_2
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 2.8, y_m: 0.9, yaw_rad: 0.9304}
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
    polygon_m: [[0.0, 0.0], [15.05, 0.0], [15.05, 1.5], [0.0, 1.5]]
  - id: living_room
    names: [lounge, living room, sitting room]
    polygon_m: [[0.0, -3.65], [4.8, -3.65], [4.8, 0.0], [0.0, 0.0]]
  - id: guest_room
    names: [spare bedroom, guest room]
    polygon_m: [[4.8, -3.25], [8.05, -3.25], [8.05, 0.0], [4.8, 0.0]]
  - id: kitchen
    names: [kitchen, cookhouse]
    polygon_m: [[8.05, -3.85], [11.450000000000001, -3.85], [11.450000000000001, 0.0], [8.05, 0.0]]
  - id: bedroom
    names: [bedroom, sleeping room]
    polygon_m: [[0.0, 1.5], [3.3, 1.5], [3.3, 5.7], [0.0, 5.7]]
  - id: study
    names: [office, study, home office]
    polygon_m: [[11.45, -3.55], [15.049999999999999, -3.55], [15.049999999999999, 0.0], [11.45, 0.0]]
doors:
  - id: living_room_door
    between: [hallway, living_room]
    wall_y_m: 0.0
    x_from_m: 2.8
    x_to_m: 3.8
  - id: guest_room_door
    between: [hallway, guest_room]
    wall_y_m: 0.0
    x_from_m: 6.4
    x_to_m: 7.2
  - id: kitchen_door
    between: [hallway, kitchen]
    wall_y_m: 0.0
    x_from_m: 8.35
    x_to_m: 9.3
  - id: bedroom_door
    between: [hallway, bedroom]
    wall_y_m: 1.5
    x_from_m: 0.9
    x_to_m: 1.8
  - id: study_door
    between: [hallway, study]
    wall_y_m: 0.0
    x_from_m: 12.6
    x_to_m: 13.55
  - id: guest_room_kitchen_door
    between: [guest_room, kitchen]
    wall_x_m: 8.05
    y_from_m: -2.0
    y_to_m: -1.1
furniture:
  - id: hallway_console_table
    room: hallway
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [14.855, 0.66]
    size_m: [0.35, 1.15]
    front_yaw_rad: 3.1416
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [1.63, -3.205]
    size_m: [1.85, 0.85]
    front_yaw_rad: 1.5708
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [1.63, -2.105]
    size_m: [1.0, 0.55]
    front_yaw_rad: 1.5708
  - id: living_room_end_table
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [0.43, -3.38]
    size_m: [0.45, 0.5]
    front_yaw_rad: 1.5708
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [1.02, -0.245]
    size_m: [1.2, 0.45]
    front_yaw_rad: -1.5708
  - id: living_room_armchair
    room: living_room
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [3.6, -3.255]
    size_m: [0.85, 0.75]
    front_yaw_rad: 1.5708
  - id: living_room_bookshelf
    room: living_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [0.17, -1.55]
    size_m: [0.3, 0.85]
    front_yaw_rad: 0.0
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [5.79, -2.18]
    size_m: [1.0, 2.1]
    front_yaw_rad: 1.5708
  - id: guest_room_nightstand_1
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [6.54, -3.005]
    size_m: [0.4, 0.45]
    front_yaw_rad: 1.5708
  - id: guest_room_nightstand_2
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [5.04, -3.005]
    size_m: [0.4, 0.45]
    front_yaw_rad: 1.5708
  - id: kitchen_counter_1
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [11.13, -3.07]
    size_m: [0.6, 1.2]
    front_yaw_rad: 3.1416
  - id: kitchen_sink
    room: kitchen
    category: sink
    names: [sink, kitchen sink]
    center_m: [11.13, -2.025]
    size_m: [0.6, 0.85]
    front_yaw_rad: 3.1416
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [11.13, -1.28]
    size_m: [0.6, 0.6]
    front_yaw_rad: 3.1416
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [11.105, -0.585]
    size_m: [0.65, 0.75]
    front_yaw_rad: 3.1416
  - id: kitchen_counter_2
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [9.87, -3.53]
    size_m: [1.35, 0.6]
    front_yaw_rad: 1.5708
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [2.255, 3.86]
    size_m: [2.05, 1.75]
    front_yaw_rad: 3.1416
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [3.08, 5.01]
    size_m: [0.4, 0.45]
    front_yaw_rad: 3.1416
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [3.08, 2.71]
    size_m: [0.4, 0.45]
    front_yaw_rad: 3.1416
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [0.27, 2.68]
    size_m: [0.5, 1.1]
    front_yaw_rad: 0.0
  - id: study_desk
    room: study
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [14.755, -1.27]
    size_m: [0.55, 1.3]
    front_yaw_rad: 3.1416
  - id: study_chair
    room: study
    category: chair
    names: [chair]
    center_m: [14.13, -1.27]
    size_m: [0.5, 0.5]
    front_yaw_rad: 0.0
  - id: study_bookshelf
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [14.42, -3.38]
    size_m: [1.1, 0.3]
    front_yaw_rad: 1.5708
scenarios:
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': kitchen_counter_2
    offset_m: [0.3, -0.1]
    object_height_m: 0.04
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': guest_room_nightstand_1
    offset_m: [-0.05, -0.05]
    object_height_m: 0.02
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': hallway_console_table
    offset_m: [0.0, -0.1]
    object_height_m: 0.05
distractors:
  - object: vase
    'on': bedroom_dresser
    offset_m: [0.0, -0.4]
    object_height_m: 0.3
  - object: lamp
    'on': living_room_end_table
    offset_m: [0.0, -0.1]
    object_height_m: 0.45
  - object: picture frame
    'on': bedroom_bed
    offset_m: [-0.95, -0.5]
    object_height_m: 0.2
  - object: candle
    'on': living_room_tv_stand
    offset_m: [0.15, -0.15]
    object_height_m: 0.12
