# A generated home: python -m scenarios.homes.generate --seed 13
# home 0, sub-seed '13:0:0'; layout: hallway north-south.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_13_0
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 1.3, y_m: 1.9, yaw_rad: -0.4067}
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
    polygon_m: [[0.0, 0.0], [1.95, 0.0], [1.95, 4.2], [0.0, 4.2]]
  - id: bedroom
    names: [bedroom, bed room]
    polygon_m: [[-4.45, 0.0], [0.0, 0.0], [0.0, 4.2], [-4.45, 4.2]]
doors:
  - id: bedroom_door
    between: [hallway, bedroom]
    wall_x_m: 0.0
    y_from_m: 1.0
    y_to_m: 1.95
furniture:
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [-3.405, 1.89]
    size_m: [2.05, 1.8]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-4.205, 3.09]
    size_m: [0.45, 0.5]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-4.205, 0.69]
    size_m: [0.45, 0.5]
    front_yaw_rad: 0.0
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [-1.59, 3.93]
    size_m: [1.3, 0.5]
    front_yaw_rad: -1.5708
scenarios:
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': bedroom_dresser
    offset_m: [-0.25, -0.15]
    object_height_m: 0.04
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': bedroom_nightstand_1
    offset_m: [0.05, -0.05]
    object_height_m: 0.04
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': bedroom_bed
    offset_m: [-0.35, -0.75]
    object_height_m: 0.05
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': bedroom_nightstand_2
    offset_m: [0.0, 0.05]
    object_height_m: 0.02
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': bedroom_dresser
    offset_m: [0.5, 0.1]
    object_height_m: 0.03
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': bedroom_nightstand_1
    offset_m: [0.05, 0.15]
    object_height_m: 0.03
distractors: []
