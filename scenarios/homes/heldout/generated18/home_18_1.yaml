# A generated home: python -m scenarios.homes.generate --seed 18
# home 1, sub-seed '18:1:0'; layout: open.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_18_1
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 11.65, y_m: 1.8, yaw_rad: -0.873}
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
    polygon_m: [[0.0, 0.0], [3.75, 0.0], [3.75, 3.8], [0.0, 3.8]]
  - id: bedroom
    names: [bedroom, master bedroom]
    polygon_m: [[0.0, 3.8], [3.75, 3.8], [3.75, 7.25], [0.0, 7.25]]
  - id: kitchen
    names: [kitchen]
    polygon_m: [[3.75, 0.0], [8.75, 0.0], [8.75, 3.3], [3.75, 3.3]]
  - id: study
    names: [study, library, den]
    polygon_m: [[3.75, 3.3], [8.75, 3.3], [8.75, 7.25], [3.75, 7.25]]
  - id: dining_room
    names: [dining room, dining area]
    polygon_m: [[8.75, 0.0], [12.2, 0.0], [12.2, 7.25], [8.75, 7.25]]
doors:
  - id: living_room_kitchen_door
    between: [living_room, kitchen]
    wall_x_m: 3.75
    y_from_m: 0.85
    y_to_m: 1.75
  - id: kitchen_study_door
    between: [kitchen, study]
    wall_y_m: 3.3
    x_from_m: 4.85
    x_to_m: 5.85
  - id: bedroom_study_door
    between: [bedroom, study]
    wall_x_m: 3.75
    y_from_m: 4.65
    y_to_m: 5.6
  - id: study_dining_room_door
    between: [study, dining_room]
    wall_x_m: 8.75
    y_from_m: 4.65
    y_to_m: 5.6
furniture:
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [2.27, 3.305]
    size_m: [1.85, 0.95]
    front_yaw_rad: -1.5708
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [2.27, 2.155]
    size_m: [0.95, 0.55]
    front_yaw_rad: -1.5708
  - id: living_room_end_table
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [1.07, 3.555]
    size_m: [0.45, 0.45]
    front_yaw_rad: -1.5708
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [1.24, 0.22]
    size_m: [1.55, 0.4]
    front_yaw_rad: 1.5708
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [1.46, 6.23]
    size_m: [1.45, 2.0]
    front_yaw_rad: -1.5708
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [2.485, 7.03]
    size_m: [0.5, 0.4]
    front_yaw_rad: -1.5708
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [0.435, 7.03]
    size_m: [0.5, 0.4]
    front_yaw_rad: -1.5708
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [1.56, 4.045]
    size_m: [1.15, 0.45]
    front_yaw_rad: 1.5708
  - id: kitchen_sink
    room: kitchen
    category: sink
    names: [sink, kitchen sink]
    center_m: [5.18, 0.32]
    size_m: [0.8, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [5.9, 0.32]
    size_m: [0.6, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_counter_1
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [6.795, 0.32]
    size_m: [1.15, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [7.765, 0.37]
    size_m: [0.75, 0.7]
    front_yaw_rad: 1.5708
  - id: kitchen_counter_2
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [8.43, 2.08]
    size_m: [0.6, 1.0]
    front_yaw_rad: 3.1416
  - id: study_desk
    room: study
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [5.12, 6.955]
    size_m: [1.3, 0.55]
    front_yaw_rad: -1.5708
  - id: study_chair
    room: study
    category: chair
    names: [chair]
    center_m: [5.12, 6.355]
    size_m: [0.45, 0.45]
    front_yaw_rad: 1.5708
  - id: study_bookshelf_1
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [6.99, 7.08]
    size_m: [0.95, 0.3]
    front_yaw_rad: -1.5708
  - id: study_bookshelf_2
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [7.67, 3.47]
    size_m: [1.2, 0.3]
    front_yaw_rad: 1.5708
  - id: dining_room_dining_table
    room: dining_room
    category: dining table
    names: [dining table, table, kitchen table]
    center_m: [10.47, 3.62]
    size_m: [1.4, 0.8]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_1
    room: dining_room
    category: chair
    names: [chair]
    center_m: [10.12, 2.945]
    size_m: [0.45, 0.45]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_2
    room: dining_room
    category: chair
    names: [chair]
    center_m: [10.12, 4.295]
    size_m: [0.45, 0.45]
    front_yaw_rad: -1.5708
  - id: dining_room_chair_3
    room: dining_room
    category: chair
    names: [chair]
    center_m: [10.82, 2.945]
    size_m: [0.45, 0.45]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_4
    room: dining_room
    category: chair
    names: [chair]
    center_m: [10.82, 4.295]
    size_m: [0.45, 0.45]
    front_yaw_rad: -1.5708
  - id: dining_room_sideboard
    room: dining_room
    category: sideboard
    names: [sideboard, buffet, credenza]
    center_m: [11.44, 6.98]
    size_m: [1.3, 0.5]
    front_yaw_rad: -1.5708
scenarios:
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': dining_room_dining_table
    offset_m: [0.0, -0.2]
    object_height_m: 0.05
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': kitchen_counter_2
    offset_m: [-0.2, -0.2]
    object_height_m: 0.03
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': study_desk
    offset_m: [0.5, 0.15]
    object_height_m: 0.02
distractors:
  - object: plant
    'on': bedroom_nightstand_2
    offset_m: [-0.1, -0.05]
    object_height_m: 0.35
  - object: bowl
    'on': bedroom_dresser
    offset_m: [0.05, -0.05]
    object_height_m: 0.08
