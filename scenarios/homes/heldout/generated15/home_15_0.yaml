# A generated home: python -m scenarios.homes.generate --seed 15
# home 0, sub-seed '15:0:1'; layout: hallway east-west.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_15_0
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 9.9, y_m: 0.6, yaw_rad: -0.7026}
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
    polygon_m: [[0.0, 0.0], [15.15, 0.0], [15.15, 1.9], [0.0, 1.9]]
  - id: bedroom
    names: [bedroom, master bedroom]
    polygon_m: [[0.0, -3.7], [3.65, -3.7], [3.65, 0.0], [0.0, 0.0]]
  - id: kitchen
    names: [kitchen, galley]
    polygon_m: [[3.65, -3.95], [8.05, -3.95], [8.05, 0.0], [3.65, 0.0]]
  - id: study
    names: [study, office, den]
    polygon_m: [[8.05, -3.35], [11.600000000000001, -3.35], [11.600000000000001, 0.0], [8.05, 0.0]]
  - id: dining_room
    names: [dining room, dining area]
    polygon_m: [[11.6, -3.7], [15.149999999999999, -3.7], [15.149999999999999, 0.0], [11.6, 0.0]]
  - id: living_room
    names: [family room, living room, den]
    polygon_m: [[0.0, 1.9], [4.35, 1.9], [4.35, 6.65], [0.0, 6.65]]
doors:
  - id: bedroom_door
    between: [hallway, bedroom]
    wall_y_m: 0.0
    x_from_m: 0.65
    x_to_m: 1.5
  - id: kitchen_door
    between: [hallway, kitchen]
    wall_y_m: 0.0
    x_from_m: 6.75
    x_to_m: 7.7
  - id: study_door
    between: [hallway, study]
    wall_y_m: 0.0
    x_from_m: 9.2
    x_to_m: 10.05
  - id: dining_room_door
    between: [hallway, dining_room]
    wall_y_m: 0.0
    x_from_m: 12.85
    x_to_m: 13.8
  - id: living_room_door
    between: [hallway, living_room]
    wall_y_m: 1.9
    x_from_m: 1.4
    x_to_m: 2.2
  - id: kitchen_study_door
    between: [kitchen, study]
    wall_x_m: 8.05
    y_from_m: -2.6
    y_to_m: -1.65
furniture:
  - id: hallway_console_table
    room: hallway
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [14.955, 1.21]
    size_m: [0.35, 1.05]
    front_yaw_rad: 3.1416
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [2.63, -2.04]
    size_m: [2.0, 1.45]
    front_yaw_rad: 3.1416
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [3.43, -1.015]
    size_m: [0.4, 0.5]
    front_yaw_rad: 3.1416
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [3.43, -3.065]
    size_m: [0.4, 0.5]
    front_yaw_rad: 3.1416
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [0.245, -2.05]
    size_m: [0.45, 1.3]
    front_yaw_rad: 0.0
  - id: kitchen_sink
    room: kitchen
    category: sink
    names: [sink, kitchen sink]
    center_m: [3.97, -2.775]
    size_m: [0.6, 0.85]
    front_yaw_rad: 0.0
  - id: kitchen_counter_1
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [3.97, -1.93]
    size_m: [0.6, 0.8]
    front_yaw_rad: 0.0
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [3.97, -1.21]
    size_m: [0.6, 0.6]
    front_yaw_rad: 0.0
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [3.995, -0.515]
    size_m: [0.65, 0.75]
    front_yaw_rad: 0.0
  - id: kitchen_counter_2
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [6.04, -3.63]
    size_m: [1.05, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_counter_3
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [7.185, -3.63]
    size_m: [1.2, 0.6]
    front_yaw_rad: 1.5708
  - id: study_desk
    room: study
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [9.7, -3.055]
    size_m: [1.4, 0.55]
    front_yaw_rad: 1.5708
  - id: study_chair
    room: study
    category: chair
    names: [chair]
    center_m: [9.7, -2.455]
    size_m: [0.45, 0.45]
    front_yaw_rad: -1.5708
  - id: study_bookshelf_1
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [11.405, -0.8]
    size_m: [0.35, 0.8]
    front_yaw_rad: 3.1416
  - id: study_bookshelf_2
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [11.43, -2.74]
    size_m: [0.3, 0.8]
    front_yaw_rad: 3.1416
  - id: dining_room_dining_table
    room: dining_room
    category: dining table
    names: [dining table, table, kitchen table]
    center_m: [13.37, -2.18]
    size_m: [0.85, 1.4]
    front_yaw_rad: 0.0
  - id: dining_room_chair_1
    room: dining_room
    category: chair
    names: [chair]
    center_m: [12.645, -2.53]
    size_m: [0.5, 0.45]
    front_yaw_rad: 0.0
  - id: dining_room_chair_2
    room: dining_room
    category: chair
    names: [chair]
    center_m: [14.095, -2.53]
    size_m: [0.5, 0.45]
    front_yaw_rad: 3.1416
  - id: dining_room_chair_3
    room: dining_room
    category: chair
    names: [chair]
    center_m: [12.645, -1.83]
    size_m: [0.5, 0.45]
    front_yaw_rad: 0.0
  - id: dining_room_chair_4
    room: dining_room
    category: chair
    names: [chair]
    center_m: [14.095, -1.83]
    size_m: [0.5, 0.45]
    front_yaw_rad: 3.1416
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [3.08, 6.155]
    size_m: [2.1, 0.95]
    front_yaw_rad: -1.5708
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [3.08, 5.005]
    size_m: [1.1, 0.55]
    front_yaw_rad: -1.5708
  - id: living_room_end_table
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [1.705, 6.355]
    size_m: [0.55, 0.55]
    front_yaw_rad: -1.5708
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [0.245, 3.4]
    size_m: [0.45, 1.55]
    front_yaw_rad: 0.0
  - id: living_room_armchair
    room: living_room
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [3.58, 2.295]
    size_m: [0.8, 0.75]
    front_yaw_rad: 1.5708
  - id: living_room_bookshelf
    room: living_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [0.195, 6.1]
    size_m: [0.35, 0.9]
    front_yaw_rad: 0.0
scenarios:
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': living_room_coffee_table
    offset_m: [0.45, 0.0]
    object_height_m: 0.03
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': study_desk
    offset_m: [0.25, -0.1]
    object_height_m: 0.03
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': bedroom_dresser
    offset_m: [-0.05, -0.25]
    object_height_m: 0.05
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': hallway_console_table
    offset_m: [0.05, 0.2]
    object_height_m: 0.04
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': bedroom_nightstand_1
    offset_m: [-0.05, 0.0]
    object_height_m: 0.04
distractors:
  - object: bowl
    'on': living_room_end_table
    offset_m: [0.0, 0.15]
    object_height_m: 0.08
  - object: vase
    'on': dining_room_dining_table
    offset_m: [0.1, 0.4]
    object_height_m: 0.3
  - object: picture frame
    'on': kitchen_counter_1
    offset_m: [0.15, -0.05]
    object_height_m: 0.2
