# A generated home: python -m scenarios.homes.generate --seed 21
# home 3, sub-seed '21:3:0'; layout: open.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_21_3
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 5.65, y_m: 2.9, yaw_rad: 0.8793}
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
    polygon_m: [[0.0, 0.0], [4.95, 0.0], [4.95, 8.05], [0.0, 8.05]]
  - id: dining_room
    names: [dining room, diner, eating area]
    polygon_m: [[4.95, 0.0], [9.45, 0.0], [9.45, 4.72], [4.95, 4.72]]
  - id: study
    names: [office, study, home office]
    polygon_m: [[4.95, 4.72], [9.45, 4.72], [9.45, 8.05], [4.95, 8.05]]
doors:
  - id: living_room_study_door
    between: [living_room, study]
    wall_x_m: 4.95
    y_from_m: 5.57
    y_to_m: 6.47
  - id: dining_room_study_door
    between: [dining_room, study]
    wall_y_m: 4.72
    x_from_m: 7.2
    x_to_m: 8.05
furniture:
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [2.4, 7.58]
    size_m: [1.9, 0.9]
    front_yaw_rad: -1.5708
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [2.4, 6.43]
    size_m: [1.05, 0.6]
    front_yaw_rad: -1.5708
  - id: living_room_end_table
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [1.175, 7.78]
    size_m: [0.45, 0.5]
    front_yaw_rad: -1.5708
  - id: dining_room_dining_table
    room: dining_room
    category: dining table
    names: [dining table, table, kitchen table]
    center_m: [7.2, 2.36]
    size_m: [0.9, 1.45]
    front_yaw_rad: 0.0
  - id: dining_room_chair_1
    room: dining_room
    category: chair
    names: [chair]
    center_m: [6.475, 1.997]
    size_m: [0.45, 0.5]
    front_yaw_rad: 0.0
  - id: dining_room_chair_2
    room: dining_room
    category: chair
    names: [chair]
    center_m: [7.925, 1.997]
    size_m: [0.45, 0.5]
    front_yaw_rad: 3.1416
  - id: dining_room_chair_3
    room: dining_room
    category: chair
    names: [chair]
    center_m: [6.475, 2.722]
    size_m: [0.45, 0.5]
    front_yaw_rad: 0.0
  - id: dining_room_chair_4
    room: dining_room
    category: chair
    names: [chair]
    center_m: [7.925, 2.722]
    size_m: [0.45, 0.5]
    front_yaw_rad: 3.1416
  - id: study_desk
    room: study
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [6.59, 7.755]
    size_m: [1.4, 0.55]
    front_yaw_rad: -1.5708
  - id: study_chair
    room: study
    category: chair
    names: [chair]
    center_m: [6.59, 7.155]
    size_m: [0.5, 0.45]
    front_yaw_rad: 1.5708
  - id: study_bookshelf
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [9.255, 5.45]
    size_m: [0.35, 0.9]
    front_yaw_rad: 3.1416
  - id: study_armchair
    room: study
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [8.78, 7.655]
    size_m: [0.75, 0.75]
    front_yaw_rad: -1.5708
scenarios:
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': study_desk
    offset_m: [0.35, -0.15]
    object_height_m: 0.04
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': dining_room_dining_table
    offset_m: [0.3, -0.55]
    object_height_m: 0.03
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': living_room_end_table
    offset_m: [0.1, 0.1]
    object_height_m: 0.1
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': living_room_coffee_table
    offset_m: [-0.05, 0.0]
    object_height_m: 0.02
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': study_desk
    offset_m: [-0.35, 0.0]
    object_height_m: 0.05
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': dining_room_dining_table
    offset_m: [0.2, -0.45]
    object_height_m: 0.03
distractors: []
