# A generated home: python -m scenarios.homes.generate --seed 1
# home 11, sub-seed '1:11:0'; layout: hallway east-west.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_1_11
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 2.3, y_m: 1.2, yaw_rad: 0.399}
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
    polygon_m: [[0.0, 0.0], [4.3, 0.0], [4.3, 1.8], [0.0, 1.8]]
  - id: bedroom
    names: [bedroom, master bedroom]
    polygon_m: [[0.0, -3.9], [4.3, -3.9], [4.3, 0.0], [0.0, 0.0]]
  - id: study
    names: [office, study, home office]
    polygon_m: [[0.0, 1.8], [2.9, 1.8], [2.9, 5.15], [0.0, 5.15]]
doors:
  - id: bedroom_door
    between: [hallway, bedroom]
    wall_y_m: 0.0
    x_from_m: 1.75
    x_to_m: 2.55
  - id: study_door
    between: [hallway, study]
    wall_y_m: 1.8
    x_from_m: 1.15
    x_to_m: 2.15
furniture:
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [1.02, -2.36]
    size_m: [2.0, 1.65]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [0.245, -1.235]
    size_m: [0.45, 0.5]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [0.245, -3.485]
    size_m: [0.45, 0.5]
    front_yaw_rad: 0.0
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [4.03, -2.19]
    size_m: [0.5, 1.2]
    front_yaw_rad: 3.1416
  - id: study_desk
    room: study
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [2.605, 3.75]
    size_m: [0.55, 1.15]
    front_yaw_rad: 3.1416
  - id: study_chair
    room: study
    category: chair
    names: [chair]
    center_m: [1.98, 3.75]
    size_m: [0.5, 0.5]
    front_yaw_rad: 0.0
  - id: study_bookshelf_1
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [0.17, 4.34]
    size_m: [0.3, 1.15]
    front_yaw_rad: 0.0
  - id: study_bookshelf_2
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [0.17, 2.49]
    size_m: [0.3, 0.85]
    front_yaw_rad: 0.0
scenarios:
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': bedroom_nightstand_2
    offset_m: [0.0, 0.15]
    object_height_m: 0.05
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': bedroom_nightstand_1
    offset_m: [-0.1, 0.0]
    object_height_m: 0.03
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': bedroom_dresser
    offset_m: [-0.1, 0.1]
    object_height_m: 0.03
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': study_desk
    offset_m: [0.0, -0.15]
    object_height_m: 0.04
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': bedroom_bed
    offset_m: [0.5, 0.75]
    object_height_m: 0.1
distractors: []
