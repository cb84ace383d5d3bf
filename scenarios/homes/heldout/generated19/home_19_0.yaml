# A generated home: python -m scenarios.homes.generate --seed 19
# home 0, sub-seed '19:0:1'; layout: hallway north-south.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_19_0
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: -1.45, y_m: 1.2, yaw_rad: 0.891}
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
    polygon_m: [[0.0, 0.0], [2.0, 0.0], [2.0, 9.05], [0.0, 9.05]]
  - id: living_room
    names: [lounge, living room, sitting room]
    polygon_m: [[-5.05, 0.0], [0.0, 0.0], [0.0, 5.25], [-5.05, 5.25]]
  - id: study
    names: [study, library, den]
    polygon_m: [[2.0, 0.0], [5.45, 0.0], [5.45, 2.9], [2.0, 2.9]]
  - id: kitchen
    names: [kitchen, cookhouse]
    polygon_m: [[2.0, 2.9], [6.15, 2.9], [6.15, 5.9], [2.0, 5.9]]
  - id: guest_room
    names: [guest room, spare bedroom, second bedroom]
    polygon_m: [[-3.6, 5.25], [0.0, 5.25], [0.0, 9.05], [-3.6, 9.05]]
doors:
  - id: living_room_door
    between: [hallway, living_room]
    wall_x_m: 0.0
    y_from_m: 2.1
    y_to_m: 3.1
  - id: study_door
    between: [hallway, study]
    wall_x_m: 2.0
    y_from_m: 1.0
    y_to_m: 2.0
  - id: kitchen_door
    between: [hallway, kitchen]
    wall_x_m: 2.0
    y_from_m: 4.0
    y_to_m: 4.85
  - id: guest_room_door
    between: [hallway, guest_room]
    wall_x_m: 0.0
    y_from_m: 5.75
    y_to_m: 6.7
  - id: living_room_guest_room_door
    between: [living_room, guest_room]
    wall_y_m: 5.25
    x_from_m: -2.4
    x_to_m: -1.45
furniture:
  - id: hallway_console_table
    room: hallway
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [1.0, 0.195]
    size_m: [0.9, 0.35]
    front_yaw_rad: 1.5708
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [-4.58, 1.23]
    size_m: [0.9, 2.1]
    front_yaw_rad: 0.0
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [-3.505, 1.23]
    size_m: [0.45, 1.2]
    front_yaw_rad: 0.0
  - id: living_room_end_table
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [-4.78, 2.58]
    size_m: [0.5, 0.5]
    front_yaw_rad: 0.0
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [-0.245, 4.54]
    size_m: [0.45, 1.35]
    front_yaw_rad: 3.1416
  - id: living_room_bookshelf
    room: living_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [-4.2, 5.055]
    size_m: [0.9, 0.35]
    front_yaw_rad: -1.5708
  - id: study_desk
    room: study
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [4.4, 2.58]
    size_m: [1.35, 0.6]
    front_yaw_rad: -1.5708
  - id: study_chair
    room: study
    category: chair
    names: [chair]
    center_m: [4.4, 1.93]
    size_m: [0.45, 0.5]
    front_yaw_rad: 1.5708
  - id: study_bookshelf
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [4.54, 0.195]
    size_m: [0.8, 0.35]
    front_yaw_rad: 1.5708
  - id: kitchen_counter_1
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [5.83, 3.57]
    size_m: [0.6, 1.05]
    front_yaw_rad: 3.1416
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [5.83, 4.415]
    size_m: [0.6, 0.6]
    front_yaw_rad: 3.1416
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [5.805, 5.135]
    size_m: [0.65, 0.8]
    front_yaw_rad: 3.1416
  - id: kitchen_counter_2
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [4.01, 3.22]
    size_m: [1.25, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_table
    room: kitchen
    category: table
    names: [table, kitchen table, small table]
    center_m: [3.73, 5.53]
    size_m: [0.85, 0.7]
    front_yaw_rad: -1.5708
  - id: kitchen_chair_1
    room: kitchen
    category: chair
    names: [chair]
    center_m: [4.455, 5.53]
    size_m: [0.5, 0.45]
    front_yaw_rad: 3.1416
  - id: kitchen_chair_2
    room: kitchen
    category: chair
    names: [chair]
    center_m: [3.005, 5.53]
    size_m: [0.5, 0.5]
    front_yaw_rad: 0.0
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [-1.85, 8.005]
    size_m: [1.0, 2.05]
    front_yaw_rad: -1.5708
  - id: guest_room_nightstand_1
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-1.1, 8.83]
    size_m: [0.4, 0.4]
    front_yaw_rad: -1.5708
  - id: guest_room_nightstand_2
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-2.6, 8.83]
    size_m: [0.4, 0.4]
    front_yaw_rad: -1.5708
scenarios:
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': guest_room_nightstand_1
    offset_m: [-0.05, 0.0]
    object_height_m: 0.05
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': living_room_end_table
    offset_m: [0.1, 0.1]
    object_height_m: 0.04
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': kitchen_table
    offset_m: [-0.25, -0.2]
    object_height_m: 0.03
distractors:
  - object: tissue box
    'on': kitchen_counter_2
    offset_m: [0.45, 0.05]
    object_height_m: 0.12
  - object: plant
    'on': hallway_console_table
    offset_m: [0.0, -0.05]
    object_height_m: 0.35
  - object: candle
    'on': living_room_tv_stand
    offset_m: [-0.1, 0.25]
    object_height_m: 0.12
  - object: vase
    'on': study_desk
    offset_m: [-0.3, -0.05]
    object_height_m: 0.3
