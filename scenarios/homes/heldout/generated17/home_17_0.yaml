# A generated home: python -m scenarios.homes.generate --seed 17
# home 0, sub-seed '17:0:0'; layout: hallway east-west.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_17_0
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 2.3, y_m: 0.6, yaw_rad: 1.5203}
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
    polygon_m: [[0.0, 0.0], [3.35, 0.0], [3.35, 1.85], [0.0, 1.85]]
  - id: bedroom
    names: [bedroom, bed room]
    polygon_m: [[0.0, -4.5], [3.35, -4.5], [3.35, 0.0], [0.0, 0.0]]
doors:
  - id: bedroom_door
    between: [hallway, bedroom]
    wall_y_m: 0.0
    x_from_m: 2.25
    x_to_m: 3.1
furniture:
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [2.305, -3.03]
    size_m: [2.05, 1.7]
    front_yaw_rad: 3.1416
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [3.13, -1.905]
    size_m: [0.4, 0.45]
    front_yaw_rad: 3.1416
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [3.13, -4.155]
    size_m: [0.4, 0.45]
    front_yaw_rad: 3.1416
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [0.245, -1.65]
    size_m: [0.45, 1.05]
    front_yaw_rad: 0.0
  - id: bedroom_bookshelf
    room: bedroom
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [0.89, -0.17]
    size_m: [0.85, 0.3]
    front_yaw_rad: -1.5708
scenarios:
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': bedroom_bed
    offset_m: [0.3, -0.05]
    object_height_m: 0.03
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': bedroom_nightstand_2
    offset_m: [-0.05, 0.1]
    object_height_m: 0.03
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': bedroom_nightstand_1
    offset_m: [0.1, 0.0]
    object_height_m: 0.04
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': bedroom_dresser
    offset_m: [0.05, -0.1]
    object_height_m: 0.03
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': bedroom_bed
    offset_m: [0.75, 0.6]
    object_height_m: 0.1
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': bedroom_nightstand_2
    offset_m: [-0.05, 0.05]
    object_height_m: 0.02
distractors: []
