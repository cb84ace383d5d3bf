# A generated home: python -m scenarios.homes.generate --seed 21
# home 0, sub-seed '21:0:1'; layout: hallway east-west.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_21_0
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 0.9, y_m: 0.6, yaw_rad: -0.2896}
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
    polygon_m: [[0.0, 0.0], [4.6, 0.0], [4.6, 1.5], [0.0, 1.5]]
  - id: bedroom
    names: [bedroom, sleeping room]
    polygon_m: [[0.0, -4.55], [4.6, -4.55], [4.6, 0.0], [0.0, 0.0]]
doors:
  - id: bedroom_door
    between: [hallway, bedroom]
    wall_y_m: 0.0
    x_from_m: 0.95
    x_to_m: 1.85
furniture:
  - id: hallway_console_table
    room: hallway
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [0.17, 0.71]
    size_m: [0.3, 1.1]
    front_yaw_rad: 0.0
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [2.84, -3.48]
    size_m: [1.5, 2.1]
    front_yaw_rad: 1.5708
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [3.89, -4.33]
    size_m: [0.5, 0.4]
    front_yaw_rad: 1.5708
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [1.79, -4.33]
    size_m: [0.5, 0.4]
    front_yaw_rad: 1.5708
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [3.45, -0.27]
    size_m: [1.0, 0.5]
    front_yaw_rad: -1.5708
  - id: bedroom_desk
    room: bedroom
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [0.295, -3.21]
    size_m: [0.55, 1.1]
    front_yaw_rad: 0.0
  - id: bedroom_chair
    room: bedroom
    category: chair
    names: [chair]
    center_m: [0.92, -3.21]
    size_m: [0.5, 0.45]
    front_yaw_rad: 3.1416
scenarios:
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': bedroom_nightstand_2
    offset_m: [-0.05, -0.1]
    object_height_m: 0.04
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': hallway_console_table
    offset_m: [0.0, 0.15]
    object_height_m: 0.03
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': bedroom_nightstand_1
    offset_m: [-0.1, -0.05]
    object_height_m: 0.02
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': bedroom_bed
    offset_m: [-0.35, -0.55]
    object_height_m: 0.1
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': bedroom_dresser
    offset_m: [-0.2, 0.0]
    object_height_m: 0.03
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': bedroom_desk
    offset_m: [0.1, -0.25]
    object_height_m: 0.05
distractors: []
