# A generated home: python -m scenarios.homes.generate --seed 15
# home 2, sub-seed '15:2:1'; layout: hallway north-south.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_15_2
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 0.7, y_m: 1.1, yaw_rad: -1.5681}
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
    polygon_m: [[0.0, 0.0], [1.55, 0.0], [1.55, 4.25], [0.0, 4.25]]
  - id: bedroom
    names: [bedroom, master bedroom]
    polygon_m: [[-3.6, 0.0], [0.0, 0.0], [0.0, 4.25], [-3.6, 4.25]]
doors:
  - id: bedroom_door
    between: [hallway, bedroom]
    wall_x_m: 0.0
    y_from_m: 2.75
    y_to_m: 3.55
furniture:
  - id: hallway_console_table
    room: hallway
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [1.355, 1.21]
    size_m: [0.35, 1.0]
    front_yaw_rad: 3.1416
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [-2.555, 2.46]
    size_m: [2.05, 1.6]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-3.38, 3.51]
    size_m: [0.4, 0.4]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-3.38, 1.41]
    size_m: [0.4, 0.4]
    front_yaw_rad: 0.0
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [-2.13, 0.245]
    size_m: [1.15, 0.45]
    front_yaw_rad: 1.5708
  - id: bedroom_armchair
    room: bedroom
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [-0.42, 0.69]
    size_m: [0.8, 0.8]
    front_yaw_rad: 3.1416
  - id: bedroom_side_table
    room: bedroom
    category: side table
    names: [side table, small table, little table, table]
    center_m: [-0.245, 1.365]
    size_m: [0.45, 0.45]
    front_yaw_rad: 3.1416
scenarios:
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': bedroom_dresser
    offset_m: [0.2, 0.15]
    object_height_m: 0.03
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': bedroom_bed
    offset_m: [0.1, 0.05]
    object_height_m: 0.1
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': bedroom_nightstand_1
    offset_m: [0.05, -0.1]
    object_height_m: 0.03
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': bedroom_side_table
    offset_m: [-0.1, 0.1]
    object_height_m: 0.02
distractors:
  - object: vase
    'on': hallway_console_table
    offset_m: [0.0, 0.0]
    object_height_m: 0.3
  - object: bowl
    'on': bedroom_nightstand_2
    offset_m: [-0.05, -0.05]
    object_height_m: 0.08
