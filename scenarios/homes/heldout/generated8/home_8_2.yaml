# A generated home: python -m scenarios.homes.generate --seed 8
# home 2, sub-seed '8:2:0'; layout: open.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_8_2
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 10.1, y_m: 5.45, yaw_rad: -2.3812}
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
  - id: bedroom
    names: [bedroom, master bedroom]
    polygon_m: [[0.0, 0.0], [3.7, 0.0], [3.7, 3.5], [0.0, 3.5]]
  - id: study
    names: [study, office, den]
    polygon_m: [[0.0, 3.5], [3.7, 3.5], [3.7, 8.25], [0.0, 8.25]]
  - id: guest_room
    names: [spare bedroom, guest room]
    polygon_m: [[3.7, 0.0], [7.8, 0.0], [7.8, 8.25], [3.7, 8.25]]
  - id: living_room
    names: [lounge, living room, sitting room]
    polygon_m: [[7.8, 0.0], [11.2, 0.0], [11.2, 4.55], [7.8, 4.55]]
  - id: kitchen
    names: [kitchen, galley]
    polygon_m: [[7.8, 4.55], [11.2, 4.55], [11.2, 8.25], [7.8, 8.25]]
doors:
  - id: living_room_kitchen_door
    between: [living_room, kitchen]
    wall_y_m: 4.55
    x_from_m: 9.35
    x_to_m: 10.25
  - id: guest_room_kitchen_door
    between: [guest_room, kitchen]
    wall_x_m: 7.8
    y_from_m: 6.6
    y_to_m: 7.45
  - id: bedroom_guest_room_door
    between: [bedroom, guest_room]
    wall_x_m: 3.7
    y_from_m: 1.1
    y_to_m: 2.05
  - id: bedroom_study_door
    between: [bedroom, study]
    wall_y_m: 3.5
    x_from_m: 2.3
    x_to_m: 3.2
  - id: study_guest_room_door
    between: [study, guest_room]
    wall_x_m: 3.7
    y_from_m: 6.0
    y_to_m: 7.0
furniture:
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [1.46, 1.07]
    size_m: [1.45, 2.1]
    front_yaw_rad: 1.5708
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [2.485, 0.245]
    size_m: [0.5, 0.45]
    front_yaw_rad: 1.5708
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [0.435, 0.245]
    size_m: [0.5, 0.45]
    front_yaw_rad: 1.5708
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [1.03, 3.23]
    size_m: [1.4, 0.5]
    front_yaw_rad: -1.5708
  - id: study_desk
    room: study
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [1.07, 3.82]
    size_m: [1.2, 0.6]
    front_yaw_rad: 1.5708
  - id: study_chair
    room: study
    category: chair
    names: [chair]
    center_m: [1.07, 4.47]
    size_m: [0.5, 0.5]
    front_yaw_rad: -1.5708
  - id: study_bookshelf_1
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [0.195, 6.43]
    size_m: [0.35, 1.1]
    front_yaw_rad: 0.0
  - id: study_bookshelf_2
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [1.87, 8.08]
    size_m: [1.2, 0.3]
    front_yaw_rad: -1.5708
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [6.34, 1.045]
    size_m: [1.5, 2.05]
    front_yaw_rad: 1.5708
  - id: guest_room_nightstand
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [7.365, 0.22]
    size_m: [0.45, 0.4]
    front_yaw_rad: 1.5708
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [9.4, 0.495]
    size_m: [1.9, 0.95]
    front_yaw_rad: 1.5708
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [9.4, 1.67]
    size_m: [0.9, 0.6]
    front_yaw_rad: 1.5708
  - id: living_room_end_table
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [8.175, 0.295]
    size_m: [0.45, 0.55]
    front_yaw_rad: 1.5708
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [8.045, 2.59]
    size_m: [0.45, 1.25]
    front_yaw_rad: 0.0
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [10.88, 6.295]
    size_m: [0.6, 0.6]
    front_yaw_rad: 3.1416
  - id: kitchen_sink
    room: kitchen
    category: sink
    names: [sink, kitchen sink]
    center_m: [10.88, 7.015]
    size_m: [0.6, 0.8]
    front_yaw_rad: 3.1416
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [10.83, 7.81]
    size_m: [0.7, 0.75]
    front_yaw_rad: 3.1416
scenarios:
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': guest_room_nightstand
    offset_m: [0.0, -0.05]
    object_height_m: 0.05
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': living_room_end_table
    offset_m: [-0.1, -0.1]
    object_height_m: 0.03
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': study_desk
    offset_m: [0.0, -0.15]
    object_height_m: 0.03
distractors:
  - object: bowl
    'on': guest_room_bed
    offset_m: [0.15, -0.45]
    object_height_m: 0.08
  - object: candle
    'on': bedroom_nightstand_1
    offset_m: [-0.1, 0.1]
    object_height_m: 0.12
