# A generated home: python -m scenarios.homes.generate --seed 1
# home 8, sub-seed '1:8:0'; layout: hallway north-south.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_1_8
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 1.4, y_m: 5.7, yaw_rad: 2.2168}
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
    polygon_m: [[0.0, 0.0], [2.0, 0.0], [2.0, 13.25], [0.0, 13.25]]
  - id: living_room
    names: [sitting room, living room, lounge]
    polygon_m: [[-4.55, 0.0], [0.0, 0.0], [0.0, 5.4], [-4.55, 5.4]]
  - id: bedroom
    names: [bedroom, bed room]
    polygon_m: [[2.0, 0.0], [6.4, 0.0], [6.4, 4.5], [2.0, 4.5]]
  - id: study
    names: [study, library, den]
    polygon_m: [[2.0, 4.5], [4.9, 4.5], [4.9, 7.45], [2.0, 7.45]]
  - id: dining_room
    names: [dining room, diner, eating area]
    polygon_m: [[-3.65, 5.4], [0.0, 5.4], [0.0, 9.75], [-3.65, 9.75]]
  - id: kitchen
    names: [kitchen]
    polygon_m: [[-3.3, 9.75], [0.0, 9.75], [0.0, 13.25], [-3.3, 13.25]]
doors:
  - id: living_room_door
    between: [hallway, living_room]
    wall_x_m: 0.0
    y_from_m: 0.85
    y_to_m: 1.75
  - id: bedroom_door
    between: [hallway, bedroom]
    wall_x_m: 2.0
    y_from_m: 1.05
    y_to_m: 1.95
  - id: study_door
    between: [hallway, study]
    wall_x_m: 2.0
    y_from_m: 6.2
    y_to_m: 7.05
  - id: dining_room_door
    between: [hallway, dining_room]
    wall_x_m: 0.0
    y_from_m: 7.4
    y_to_m: 8.3
  - id: kitchen_door
    between: [hallway, kitchen]
    wall_x_m: 0.0
    y_from_m: 12.15
    y_to_m: 12.95
furniture:
  - id: hallway_console_table
    room: hallway
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [1.46, 0.195]
    size_m: [0.95, 0.35]
    front_yaw_rad: 1.5708
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [-2.2, 0.495]
    size_m: [1.9, 0.95]
    front_yaw_rad: 1.5708
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [-2.2, 1.645]
    size_m: [1.05, 0.55]
    front_yaw_rad: 1.5708
  - id: living_room_end_table_1
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [-0.925, 0.245]
    size_m: [0.55, 0.45]
    front_yaw_rad: 1.5708
  - id: living_room_end_table_2
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [-3.475, 0.27]
    size_m: [0.55, 0.5]
    front_yaw_rad: 1.5708
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [-2.19, 5.18]
    size_m: [1.4, 0.4]
    front_yaw_rad: -1.5708
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [5.355, 1.79]
    size_m: [2.05, 1.6]
    front_yaw_rad: 3.1416
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [6.18, 2.89]
    size_m: [0.4, 0.5]
    front_yaw_rad: 3.1416
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [6.18, 0.69]
    size_m: [0.4, 0.5]
    front_yaw_rad: 3.1416
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [3.75, 4.255]
    size_m: [1.3, 0.45]
    front_yaw_rad: -1.5708
  - id: study_desk
    room: study
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [3.52, 4.845]
    size_m: [1.2, 0.65]
    front_yaw_rad: 1.5708
  - id: study_chair
    room: study
    category: chair
    names: [chair]
    center_m: [3.52, 5.495]
    size_m: [0.45, 0.45]
    front_yaw_rad: -1.5708
  - id: study_bookshelf
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [4.73, 6.69]
    size_m: [0.3, 1.0]
    front_yaw_rad: 3.1416
  - id: dining_room_dining_table
    room: dining_room
    category: dining table
    names: [dining table, table, kitchen table]
    center_m: [-2.02, 7.35]
    size_m: [0.9, 1.6]
    front_yaw_rad: 0.0
  - id: dining_room_chair_1
    room: dining_room
    category: chair
    names: [chair]
    center_m: [-2.77, 6.95]
    size_m: [0.5, 0.5]
    front_yaw_rad: 0.0
  - id: dining_room_chair_2
    room: dining_room
    category: chair
    names: [chair]
    center_m: [-1.27, 6.95]
    size_m: [0.5, 0.5]
    front_yaw_rad: 3.1416
  - id: dining_room_chair_3
    room: dining_room
    category: chair
    names: [chair]
    center_m: [-2.77, 7.75]
    size_m: [0.5, 0.5]
    front_yaw_rad: 0.0
  - id: dining_room_chair_4
    room: dining_room
    category: chair
    names: [chair]
    center_m: [-1.27, 7.75]
    size_m: [0.5, 0.5]
    front_yaw_rad: 3.1416
  - id: dining_room_chair_5
    room: dining_room
    category: chair
    names: [chair]
    center_m: [-2.02, 6.25]
    size_m: [0.5, 0.5]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_6
    room: dining_room
    category: chair
    names: [chair]
    center_m: [-2.02, 8.45]
    size_m: [0.5, 0.5]
    front_yaw_rad: -1.5708
  - id: dining_room_sideboard
    room: dining_room
    category: sideboard
    names: [sideboard, buffet, credenza]
    center_m: [-0.73, 9.48]
    size_m: [1.4, 0.5]
    front_yaw_rad: -1.5708
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [-2.665, 10.07]
    size_m: [0.6, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_sink
    room: kitchen
    category: sink
    names: [sink, kitchen sink]
    center_m: [-1.92, 10.07]
    size_m: [0.85, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [-1.075, 10.12]
    size_m: [0.8, 0.7]
    front_yaw_rad: 1.5708
scenarios:
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': living_room_coffee_table
    offset_m: [-0.25, -0.05]
    object_height_m: 0.05
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': living_room_end_table_2
    offset_m: [-0.1, -0.05]
    object_height_m: 0.04
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': dining_room_dining_table
    offset_m: [0.3, 0.35]
    object_height_m: 0.03
distractors:
  - object: plant
    'on': study_desk
    offset_m: [0.5, 0.2]
    object_height_m: 0.35
  - object: candle
    'on': living_room_end_table_1
    offset_m: [0.1, -0.1]
    object_height_m: 0.12
  - object: picture frame
    'on': bedroom_nightstand_2
    offset_m: [0.1, 0.0]
    object_height_m: 0.2
  - object: tissue box
    'on': living_room_tv_stand
    offset_m: [-0.05, 0.05]
    object_height_m: 0.12
