# A generated home: python -m scenarios.homes.generate --seed 16
# home 1, sub-seed '16:1:0'; layout: open.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_16_1
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 7.1, y_m: 3.2, yaw_rad: 2.757}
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
    names: [bedroom, bed room]
    polygon_m: [[0.0, 0.0], [3.9, 0.0], [3.9, 4.2], [0.0, 4.2]]
  - id: dining_room
    names: [dining room, dining area]
    polygon_m: [[3.9, 0.0], [7.8, 0.0], [7.8, 4.2], [3.9, 4.2]]
doors:
  - id: bedroom_dining_room_door
    between: [bedroom, dining_room]
    wall_x_m: 3.9
    y_from_m: 1.45
    y_to_m: 2.45
furniture:
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [1.045, 1.34]
    size_m: [2.05, 1.5]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [0.22, 0.315]
    size_m: [0.4, 0.45]
    front_yaw_rad: 0.0
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [0.94, 3.93]
    size_m: [1.3, 0.5]
    front_yaw_rad: -1.5708
  - id: bedroom_desk
    room: bedroom
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [3.17, 3.905]
    size_m: [1.25, 0.55]
    front_yaw_rad: -1.5708
  - id: bedroom_chair
    room: bedroom
    category: chair
    names: [chair]
    center_m: [3.17, 3.28]
    size_m: [0.45, 0.5]
    front_yaw_rad: 1.5708
  - id: bedroom_bookshelf
    room: bedroom
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [3.18, 0.17]
    size_m: [1.05, 0.3]
    front_yaw_rad: 1.5708
  - id: dining_room_dining_table
    room: dining_room
    category: dining table
    names: [dining table, table, kitchen table]
    center_m: [6.14, 1.83]
    size_m: [1.65, 0.9]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_1
    room: dining_room
    category: chair
    names: [chair]
    center_m: [5.728, 1.105]
    size_m: [0.5, 0.45]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_2
    room: dining_room
    category: chair
    names: [chair]
    center_m: [5.728, 2.555]
    size_m: [0.5, 0.45]
    front_yaw_rad: -1.5708
  - id: dining_room_chair_3
    room: dining_room
    category: chair
    names: [chair]
    center_m: [6.552, 1.105]
    size_m: [0.5, 0.45]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_4
    room: dining_room
    category: chair
    names: [chair]
    center_m: [6.552, 2.555]
    size_m: [0.5, 0.45]
    front_yaw_rad: -1.5708
  - id: dining_room_sideboard
    room: dining_room
    category: sideboard
    names: [sideboard, buffet, credenza]
    center_m: [5.7, 3.955]
    size_m: [1.4, 0.45]
    front_yaw_rad: -1.5708
scenarios:
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': bedroom_nightstand
    offset_m: [0.0, -0.15]
    object_height_m: 0.04
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': bedroom_bed
    offset_m: [0.55, 0.55]
    object_height_m: 0.03
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': dining_room_sideboard
    offset_m: [0.1, 0.1]
    object_height_m: 0.03
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': dining_room_dining_table
    offset_m: [-0.05, 0.15]
    object_height_m: 0.04
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': bedroom_dresser
    offset_m: [0.2, -0.05]
    object_height_m: 0.05
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': bedroom_desk
    offset_m: [0.3, 0.0]
    object_height_m: 0.03
distractors: []
