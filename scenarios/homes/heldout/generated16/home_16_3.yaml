# A generated home: python -m scenarios.homes.generate --seed 16
# home 3, sub-seed '16:3:0'; layout: hallway east-west.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_16_3
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 2.2, y_m: 1.0, yaw_rad: 2.8727}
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
    names: [hall, hallway, passage]
    polygon_m: [[0.0, 0.0], [9.95, 0.0], [9.95, 1.5], [0.0, 1.5]]
  - id: living_room
    names: [family room, living room, den]
    polygon_m: [[0.0, -3.9], [4.7, -3.9], [4.7, 0.0], [0.0, 0.0]]
  - id: study
    names: [study, library, den]
    polygon_m: [[0.0, 1.5], [3.65, 1.5], [3.65, 5.0], [0.0, 5.0]]
  - id: kitchen
    names: [kitchen]
    polygon_m: [[3.65, 1.5], [6.5, 1.5], [6.5, 5.95], [3.65, 5.95]]
  - id: bedroom
    names: [bedroom, master bedroom]
    polygon_m: [[6.5, 1.5], [9.95, 1.5], [9.95, 5.45], [6.5, 5.45]]
doors:
  - id: living_room_door
    between: [hallway, living_room]
    wall_y_m: 0.0
    x_from_m: 3.35
    x_to_m: 4.25
  - id: study_door
    between: [hallway, study]
    wall_y_m: 1.5
    x_from_m: 1.15
    x_to_m: 1.95
  - id: kitchen_door
    between: [hallway, kitchen]
    wall_y_m: 1.5
    x_from_m: 4.3
    x_to_m: 5.15
  - id: bedroom_door
    between: [hallway, bedroom]
    wall_y_m: 1.5
    x_from_m: 6.9
    x_to_m: 7.9
  - id: study_kitchen_door
    between: [study, kitchen]
    wall_x_m: 3.65
    y_from_m: 3.65
    y_to_m: 4.55
furniture:
  - id: hallway_bookshelf
    room: hallway
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [9.755, 0.8]
    size_m: [0.35, 1.2]
    front_yaw_rad: 3.1416
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [0.47, -1.75]
    size_m: [0.9, 2.0]
    front_yaw_rad: 0.0
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [1.595, -1.75]
    size_m: [0.55, 1.15]
    front_yaw_rad: 0.0
  - id: living_room_end_table_1
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [0.245, -0.475]
    size_m: [0.45, 0.45]
    front_yaw_rad: 0.0
  - id: living_room_end_table_2
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [0.27, -3.075]
    size_m: [0.5, 0.55]
    front_yaw_rad: 0.0
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [4.455, -2.49]
    size_m: [0.45, 1.6]
    front_yaw_rad: 3.1416
  - id: living_room_armchair
    room: living_room
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [2.59, -3.505]
    size_m: [0.8, 0.75]
    front_yaw_rad: 1.5708
  - id: living_room_side_table
    room: living_room
    category: side table
    names: [side table, small table, little table, table]
    center_m: [3.265, -3.655]
    size_m: [0.45, 0.45]
    front_yaw_rad: 1.5708
  - id: study_desk
    room: study
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [0.78, 4.655]
    size_m: [1.15, 0.65]
    front_yaw_rad: -1.5708
  - id: study_chair
    room: study
    category: chair
    names: [chair]
    center_m: [0.78, 3.98]
    size_m: [0.45, 0.5]
    front_yaw_rad: 1.5708
  - id: study_bookshelf
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [3.455, 2.44]
    size_m: [0.35, 1.0]
    front_yaw_rad: 3.1416
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [6.13, 2.545]
    size_m: [0.7, 0.75]
    front_yaw_rad: 3.1416
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [6.18, 3.24]
    size_m: [0.6, 0.6]
    front_yaw_rad: 3.1416
  - id: kitchen_sink
    room: kitchen
    category: sink
    names: [sink, kitchen sink]
    center_m: [6.18, 4.035]
    size_m: [0.6, 0.95]
    front_yaw_rad: 3.1416
  - id: kitchen_table
    room: kitchen
    category: table
    names: [table, kitchen table, small table]
    center_m: [5.28, 5.58]
    size_m: [1.0, 0.7]
    front_yaw_rad: -1.5708
  - id: kitchen_chair_1
    room: kitchen
    category: chair
    names: [chair]
    center_m: [6.08, 5.58]
    size_m: [0.5, 0.5]
    front_yaw_rad: 3.1416
  - id: kitchen_chair_2
    room: kitchen
    category: chair
    names: [chair]
    center_m: [4.505, 5.58]
    size_m: [0.45, 0.45]
    front_yaw_rad: 0.0
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [8.01, 4.43]
    size_m: [1.55, 2.0]
    front_yaw_rad: -1.5708
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [9.085, 5.23]
    size_m: [0.5, 0.4]
    front_yaw_rad: -1.5708
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [6.935, 5.23]
    size_m: [0.5, 0.4]
    front_yaw_rad: -1.5708
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [9.705, 2.97]
    size_m: [0.45, 1.2]
    front_yaw_rad: 3.1416
scenarios:
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': living_room_side_table
    offset_m: [0.1, -0.05]
    object_height_m: 0.02
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': study_desk
    offset_m: [0.2, 0.0]
    object_height_m: 0.05
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': bedroom_nightstand_1
    offset_m: [-0.05, 0.05]
    object_height_m: 0.04
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': bedroom_dresser
    offset_m: [0.1, 0.2]
    object_height_m: 0.03
distractors:
  - object: lamp
    'on': bedroom_bed
    offset_m: [0.45, -0.4]
    object_height_m: 0.45
  - object: candle
    'on': kitchen_table
    offset_m: [-0.15, 0.05]
    object_height_m: 0.12
