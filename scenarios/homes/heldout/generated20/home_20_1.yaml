# A generated home: python -m scenarios.homes.generate --seed 20
# home 1, sub-seed '20:1:0'; layout: open.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_20_1
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 1.3, y_m: 1.2, yaw_rad: -0.5358}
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
    names: [bedroom, master bedroom]
    polygon_m: [[0.0, 0.0], [3.35, 0.0], [3.35, 4.85], [0.0, 4.85]]
  - id: dining_room
    names: [dining room, diner, eating area]
    polygon_m: [[3.35, 0.0], [7.0, 0.0], [7.0, 4.85], [3.35, 4.85]]
doors:
  - id: bedroom_dining_room_door
    between: [bedroom, dining_room]
    wall_x_m: 3.35
    y_from_m: 1.4
    y_to_m: 2.25
furniture:
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [1.02, 3.52]
    size_m: [2.0, 1.55]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [0.22, 4.57]
    size_m: [0.4, 0.45]
    front_yaw_rad: 0.0
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [1.94, 0.245]
    size_m: [1.35, 0.45]
    front_yaw_rad: 1.5708
  - id: dining_room_dining_table
    room: dining_room
    category: dining table
    names: [dining table, table, kitchen table]
    center_m: [5.32, 3.03]
    size_m: [0.8, 1.4]
    front_yaw_rad: 0.0
  - id: dining_room_chair_1
    room: dining_room
    category: chair
    names: [chair]
    center_m: [4.62, 2.68]
    size_m: [0.5, 0.5]
    front_yaw_rad: 0.0
  - id: dining_room_chair_2
    room: dining_room
    category: chair
    names: [chair]
    center_m: [6.02, 2.68]
    size_m: [0.5, 0.5]
    front_yaw_rad: 3.1416
  - id: dining_room_chair_3
    room: dining_room
    category: chair
    names: [chair]
    center_m: [4.62, 3.38]
    size_m: [0.5, 0.5]
    front_yaw_rad: 0.0
  - id: dining_room_chair_4
    room: dining_room
    category: chair
    names: [chair]
    center_m: [6.02, 3.38]
    size_m: [0.5, 0.5]
    front_yaw_rad: 3.1416
scenarios:
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': bedroom_dresser
    offset_m: [0.45, -0.1]
    object_height_m: 0.04
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': bedroom_bed
    offset_m: [-0.3, -0.2]
    object_height_m: 0.03
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': dining_room_dining_table
    offset_m: [-0.15, -0.45]
    object_height_m: 0.05
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': bedroom_nightstand
    offset_m: [-0.05, 0.15]
    object_height_m: 0.02
distractors: []
