# A generated home: python -m scenarios.homes.generate --seed 3
# home 0, sub-seed '3:0:0'; layout: hallway east-west.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_3_0
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 9.5, y_m: 1.4, yaw_rad: -2.2945}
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
    names: [corridor, hallway, hall]
    polygon_m: [[0.0, 0.0], [11.1, 0.0], [11.1, 2.0], [0.0, 2.0]]
  - id: bedroom
    names: [bedroom, bed room]
    polygon_m: [[0.0, -3.65], [3.6, -3.65], [3.6, 0.0], [0.0, 0.0]]
  - id: guest_room
    names: [spare bedroom, guest room]
    polygon_m: [[0.0, 2.0], [3.55, 2.0], [3.55, 5.6], [0.0, 5.6]]
  - id: kitchen
    names: [kitchen, cookhouse]
    polygon_m: [[3.55, 2.0], [7.35, 2.0], [7.35, 5.25], [3.55, 5.25]]
  - id: study
    names: [study, library, den]
    polygon_m: [[3.6, -3.2], [7.35, -3.2], [7.35, 0.0], [3.6, 0.0]]
  - id: living_room
    names: [lounge, living room, sitting room]
    polygon_m: [[7.35, -4.8], [11.1, -4.8], [11.1, 0.0], [7.35, 0.0]]
doors:
  - id: bedroom_door
    between: [hallway, bedroom]
    wall_y_m: 0.0
    x_from_m: 2.3
    x_to_m: 3.1
  - id: guest_room_door
    between: [hallway, guest_room]
    wall_y_m: 2.0
    x_from_m: 0.85
    x_to_m: 1.7
  - id: kitchen_door
    between: [hallway, kitchen]
    wall_y_m: 2.0
    x_from_m: 6.15
    x_to_m: 6.95
  - id: study_door
    between: [hallway, study]
    wall_y_m: 0.0
    x_from_m: 5.35
    x_to_m: 6.35
  - id: living_room_door
    between: [hallway, living_room]
    wall_y_m: 0.0
    x_from_m: 8.75
    x_to_m: 9.6
  - id: study_living_room_door
    between: [study, living_room]
    wall_x_m: 7.35
    y_from_m: -1.65
    y_to_m: -0.65
furniture:
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [1.02, -2.16]
    size_m: [2.0, 1.8]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [0.22, -0.985]
    size_m: [0.4, 0.45]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [0.22, -3.335]
    size_m: [0.4, 0.45]
    front_yaw_rad: 0.0
  - id: bedroom_bookshelf
    room: bedroom
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [3.405, -2.33]
    size_m: [0.35, 0.9]
    front_yaw_rad: 3.1416
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [2.14, 4.555]
    size_m: [1.4, 2.05]
    front_yaw_rad: -1.5708
  - id: guest_room_nightstand_1
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [3.14, 5.38]
    size_m: [0.5, 0.4]
    front_yaw_rad: -1.5708
  - id: guest_room_nightstand_2
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [1.14, 5.38]
    size_m: [0.5, 0.4]
    front_yaw_rad: -1.5708
  - id: guest_room_dresser
    room: guest_room
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [0.245, 3.42]
    size_m: [0.45, 1.3]
    front_yaw_rad: 0.0
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [3.87, 2.39]
    size_m: [0.6, 0.6]
    front_yaw_rad: 0.0
  - id: kitchen_sink
    room: kitchen
    category: sink
    names: [sink, kitchen sink]
    center_m: [3.87, 3.16]
    size_m: [0.6, 0.9]
    front_yaw_rad: 0.0
  - id: kitchen_counter
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [3.87, 4.03]
    size_m: [0.6, 0.8]
    front_yaw_rad: 0.0
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [3.895, 4.8]
    size_m: [0.65, 0.7]
    front_yaw_rad: 0.0
  - id: kitchen_table
    room: kitchen
    category: table
    names: [table, kitchen table, small table]
    center_m: [6.04, 4.83]
    size_m: [0.95, 0.8]
    front_yaw_rad: -1.5708
  - id: kitchen_chair_1
    room: kitchen
    category: chair
    names: [chair]
    center_m: [6.815, 4.83]
    size_m: [0.5, 0.45]
    front_yaw_rad: 3.1416
  - id: kitchen_chair_2
    room: kitchen
    category: chair
    names: [chair]
    center_m: [5.265, 4.83]
    size_m: [0.5, 0.45]
    front_yaw_rad: 0.0
  - id: study_desk
    room: study
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [5.93, -2.855]
    size_m: [1.4, 0.65]
    front_yaw_rad: 1.5708
  - id: study_chair
    room: study
    category: chair
    names: [chair]
    center_m: [5.93, -2.205]
    size_m: [0.45, 0.45]
    front_yaw_rad: -1.5708
  - id: study_bookshelf
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [4.1, -3.005]
    size_m: [0.95, 0.35]
    front_yaw_rad: 1.5708
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [10.605, -3.07]
    size_m: [0.95, 1.95]
    front_yaw_rad: 3.1416
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [9.505, -3.07]
    size_m: [0.45, 0.95]
    front_yaw_rad: 3.1416
  - id: living_room_end_table_1
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [10.83, -1.795]
    size_m: [0.5, 0.5]
    front_yaw_rad: 3.1416
  - id: living_room_end_table_2
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [10.855, -4.345]
    size_m: [0.45, 0.5]
    front_yaw_rad: 3.1416
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [7.595, -3.18]
    size_m: [0.45, 1.6]
    front_yaw_rad: 0.0
  - id: living_room_console_table
    room: living_room
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [9.17, -4.63]
    size_m: [0.95, 0.3]
    front_yaw_rad: 1.5708
scenarios:
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': kitchen_table
    offset_m: [0.35, -0.25]
    object_height_m: 0.1
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': living_room_end_table_2
    offset_m: [0.05, 0.1]
    object_height_m: 0.02
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': living_room_end_table_1
    offset_m: [-0.1, -0.1]
    object_height_m: 0.03
distractors:
  - object: lamp
    'on': living_room_tv_stand
    offset_m: [0.05, 0.0]
    object_height_m: 0.45
  - object: tissue box
    'on': guest_room_bed
    offset_m: [0.6, -0.35]
    object_height_m: 0.12
  - object: plant
    'on': bedroom_nightstand_2
    offset_m: [0.05, 0.0]
    object_height_m: 0.35
