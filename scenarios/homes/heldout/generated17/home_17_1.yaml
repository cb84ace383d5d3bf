# A generated home: python -m scenarios.homes.generate --seed 17
# home 1, sub-seed '17:1:0'; layout: hallway north-south.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_17_1
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: -1.85, y_m: 9.75, yaw_rad: -0.4626}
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
    polygon_m: [[0.0, 0.0], [1.55, 0.0], [1.55, 11.45], [0.0, 11.45]]
  - id: bedroom
    names: [bedroom, bed room]
    polygon_m: [[-4.4, 0.0], [0.0, 0.0], [0.0, 4.45], [-4.4, 4.45]]
  - id: dining_room
    names: [dining room, dining area]
    polygon_m: [[-4.4, 4.45], [0.0, 4.45], [0.0, 7.85], [-4.4, 7.85]]
  - id: living_room
    names: [lounge, living room, sitting room]
    polygon_m: [[1.55, 0.0], [5.5, 0.0], [5.5, 4.45], [1.55, 4.45]]
  - id: study
    names: [study, office, den]
    polygon_m: [[-3.75, 7.85], [0.0, 7.85], [0.0, 11.45], [-3.75, 11.45]]
doors:
  - id: bedroom_door
    between: [hallway, bedroom]
    wall_x_m: 0.0
    y_from_m: 0.25
    y_to_m: 1.1
  - id: dining_room_door
    between: [hallway, dining_room]
    wall_x_m: 0.0
    y_from_m: 6.85
    y_to_m: 7.7
  - id: living_room_door
    between: [hallway, living_room]
    wall_x_m: 1.55
    y_from_m: 1.45
    y_to_m: 2.25
  - id: study_door
    between: [hallway, study]
    wall_x_m: 0.0
    y_from_m: 8.5
    y_to_m: 9.5
  - id: bedroom_dining_room_door
    between: [bedroom, dining_room]
    wall_y_m: 4.45
    x_from_m: -1.35
    x_to_m: -0.55
furniture:
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [-3.355, 3.05]
    size_m: [2.05, 1.55]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-4.155, 4.1]
    size_m: [0.45, 0.45]
    front_yaw_rad: 0.0
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [-3.7, 0.27]
    size_m: [1.25, 0.5]
    front_yaw_rad: 1.5708
  - id: bedroom_bookshelf
    room: bedroom
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [-0.17, 2.28]
    size_m: [0.3, 1.15]
    front_yaw_rad: 3.1416
  - id: dining_room_dining_table
    room: dining_room
    category: dining table
    names: [dining table, table, kitchen table]
    center_m: [-2.51, 6.24]
    size_m: [0.9, 1.7]
    front_yaw_rad: 0.0
  - id: dining_room_chair_1
    room: dining_room
    category: chair
    names: [chair]
    center_m: [-3.235, 5.673]
    size_m: [0.45, 0.45]
    front_yaw_rad: 0.0
  - id: dining_room_chair_2
    room: dining_room
    category: chair
    names: [chair]
    center_m: [-1.785, 5.673]
    size_m: [0.45, 0.45]
    front_yaw_rad: 3.1416
  - id: dining_room_chair_3
    room: dining_room
    category: chair
    names: [chair]
    center_m: [-3.235, 6.24]
    size_m: [0.45, 0.45]
    front_yaw_rad: 0.0
  - id: dining_room_chair_4
    room: dining_room
    category: chair
    names: [chair]
    center_m: [-1.785, 6.24]
    size_m: [0.45, 0.45]
    front_yaw_rad: 3.1416
  - id: dining_room_chair_5
    room: dining_room
    category: chair
    names: [chair]
    center_m: [-3.235, 6.807]
    size_m: [0.45, 0.45]
    front_yaw_rad: 0.0
  - id: dining_room_chair_6
    room: dining_room
    category: chair
    names: [chair]
    center_m: [-1.785, 6.807]
    size_m: [0.45, 0.45]
    front_yaw_rad: 3.1416
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [3.97, 4.005]
    size_m: [1.9, 0.85]
    front_yaw_rad: -1.5708
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [3.97, 2.955]
    size_m: [1.2, 0.45]
    front_yaw_rad: -1.5708
  - id: living_room_end_table
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [2.695, 4.155]
    size_m: [0.55, 0.55]
    front_yaw_rad: -1.5708
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [3.51, 0.22]
    size_m: [1.6, 0.4]
    front_yaw_rad: 1.5708
  - id: study_desk
    room: study
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [-2.07, 8.145]
    size_m: [1.15, 0.55]
    front_yaw_rad: 1.5708
  - id: study_chair
    room: study
    category: chair
    names: [chair]
    center_m: [-2.07, 8.77]
    size_m: [0.45, 0.5]
    front_yaw_rad: -1.5708
  - id: study_bookshelf
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [-1.75, 11.28]
    size_m: [1.05, 0.3]
    front_yaw_rad: -1.5708
  - id: study_armchair
    room: study
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [-3.305, 9.9]
    size_m: [0.85, 0.85]
    front_yaw_rad: 0.0
  - id: study_side_table
    room: study
    category: side table
    names: [side table, small table, little table, table]
    center_m: [-3.505, 10.625]
    size_m: [0.45, 0.5]
    front_yaw_rad: 0.0
scenarios:
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': bedroom_nightstand
    offset_m: [0.05, -0.1]
    object_height_m: 0.05
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': study_desk
    offset_m: [-0.35, 0.05]
    object_height_m: 0.03
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': bedroom_bed
    offset_m: [0.55, -0.4]
    object_height_m: 0.03
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': living_room_end_table
    offset_m: [0.15, 0.1]
    object_height_m: 0.02
distractors:
  - object: tissue box
    'on': bedroom_dresser
    offset_m: [0.25, 0.05]
    object_height_m: 0.12
  - object: candle
    'on': living_room_coffee_table
    offset_m: [0.5, 0.0]
    object_height_m: 0.12
