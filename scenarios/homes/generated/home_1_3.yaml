# A generated home: python -m scenarios.homes.generate --seed 1
# home 3, sub-seed '1:3:0'; layout: hallway north-south.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_1_3
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 1.1, y_m: 3.6, yaw_rad: -2.2773}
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
    polygon_m: [[0.0, 0.0], [1.7, 0.0], [1.7, 4.2], [0.0, 4.2]]
  - id: bedroom
    names: [bedroom, bed room]
    polygon_m: [[-3.6, 0.0], [0.0, 0.0], [0.0, 4.2], [-3.6, 4.2]]
  - id: study
    names: [study, office, den]
    polygon_m: [[1.7, 0.0], [5.25, 0.0], [5.25, 3.15], [1.7, 3.15]]
doors:
  - id: bedroom_door
    between: [hallway, bedroom]
    wall_x_m: 0.0
    y_from_m: 1.2
    y_to_m: 2.2
  - id: study_door
    between: [hallway, study]
    wall_x_m: 1.7
    y_from_m: 1.65
    y_to_m: 2.6
furniture:
  - id: hallway_console_table
    room: hallway
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [1.04, 0.17]
    size_m: [1.05, 0.3]
    front_yaw_rad: 1.5708
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [-2.555, 1.47]
    size_m: [2.05, 1.8]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-3.38, 2.645]
    size_m: [0.4, 0.45]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-3.38, 0.295]
    size_m: [0.4, 0.45]
    front_yaw_rad: 0.0
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [-3.02, 3.93]
    size_m: [1.05, 0.5]
    front_yaw_rad: -1.5708
  - id: study_desk
    room: study
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [4.4, 2.83]
    size_m: [1.3, 0.6]
    front_yaw_rad: -1.5708
  - id: study_chair
    room: study
    category: chair
    names: [chair]
    center_m: [4.4, 2.205]
    size_m: [0.45, 0.45]
    front_yaw_rad: 1.5708
  - id: study_bookshelf
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [5.055, 0.97]
    size_m: [0.35, 0.8]
    front_yaw_rad: 3.1416
  - id: study_armchair
    room: study
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [2.87, 0.445]
    size_m: [0.8, 0.85]
    front_yaw_rad: 1.5708
  - id: study_side_table
    room: study
    category: side table
    names: [side table, small table, little table, table]
    center_m: [3.545, 0.245]
    size_m: [0.45, 0.45]
    front_yaw_rad: 1.5708
scenarios:
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': study_side_table
    offset_m: [0.15, 0.0]
    object_height_m: 0.03
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': bedroom_nightstand_2
    offset_m: [-0.05, -0.1]
    object_height_m: 0.03
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': study_desk
    offset_m: [-0.35, 0.2]
    object_height_m: 0.04
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': bedroom_bed
    offset_m: [0.25, 0.5]
    object_height_m: 0.05
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': bedroom_nightstand_1
    offset_m: [-0.05, 0.1]
    object_height_m: 0.03
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': hallway_console_table
    offset_m: [-0.3, 0.05]
    object_height_m: 0.02
distractors:
  - object: vase
    'on': bedroom_dresser
    offset_m: [-0.4, 0.05]
    object_height_m: 0.3
