# A generated home: python -m scenarios.homes.generate --seed 14
# home 3, sub-seed '14:3:0'; layout: hallway east-west.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_14_3
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 1.3, y_m: -1.1, yaw_rad: 0.9451}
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
    names: [hallway, hall, corridor]
    polygon_m: [[0.0, 0.0], [3.4, 0.0], [3.4, 1.75], [0.0, 1.75]]
  - id: bedroom
    names: [bedroom, sleeping room]
    polygon_m: [[0.0, -4.4], [3.4, -4.4], [3.4, 0.0], [0.0, 0.0]]
doors:
  - id: bedroom_door
    between: [hallway, bedroom]
    wall_y_m: 0.0
    x_from_m: 2.2
    x_to_m: 3.15
furniture:
  - id: hallway_console_table
    room: hallway
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [1.45, 1.555]
    size_m: [1.1, 0.35]
    front_yaw_rad: -1.5708
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [2.38, -3.07]
    size_m: [2.0, 1.7]
    front_yaw_rad: 3.1416
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [3.155, -1.97]
    size_m: [0.45, 0.4]
    front_yaw_rad: 3.1416
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [3.155, -4.17]
    size_m: [0.45, 0.4]
    front_yaw_rad: 3.1416
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [0.79, -0.27]
    size_m: [1.0, 0.5]
    front_yaw_rad: -1.5708
scenarios:
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': bedroom_nightstand_2
    offset_m: [0.0, -0.1]
    object_height_m: 0.04
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': hallway_console_table
    offset_m: [0.1, 0.0]
    object_height_m: 0.02
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': bedroom_nightstand_1
    offset_m: [0.05, 0.1]
    object_height_m: 0.03
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': bedroom_bed
    offset_m: [0.65, -0.15]
    object_height_m: 0.03
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': bedroom_dresser
    offset_m: [0.1, 0.05]
    object_height_m: 0.05
distractors: []
