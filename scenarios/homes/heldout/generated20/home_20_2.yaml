# A generated home: python -m scenarios.homes.generate --seed 20
# home 2, sub-seed '20:2:0'; layout: hallway north-south.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_20_2
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 1.2, y_m: 2.0, yaw_rad: -0.9871}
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
    polygon_m: [[0.0, 0.0], [1.85, 0.0], [1.85, 3.35], [0.0, 3.35]]
  - id: bedroom
    names: [bedroom, master bedroom]
    polygon_m: [[-3.6, 0.0], [0.0, 0.0], [0.0, 3.35], [-3.6, 3.35]]
  - id: dining_room
    names: [dining room, dining area]
    polygon_m: [[1.85, 0.0], [6.25, 0.0], [6.25, 3.3], [1.85, 3.3]]
doors:
  - id: bedroom_door
    between: [hallway, bedroom]
    wall_x_m: 0.0
    y_from_m: 1.7
    y_to_m: 2.65
  - id: dining_room_door
    between: [hallway, dining_room]
    wall_x_m: 1.85
    y_from_m: 1.9
    y_to_m: 2.75
furniture:
  - id: hallway_console_table
    room: hallway
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [1.28, 0.195]
    size_m: [1.0, 0.35]
    front_yaw_rad: 1.5708
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [-2.555, 1.97]
    size_m: [2.05, 1.55]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-3.38, 3.02]
    size_m: [0.4, 0.45]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-3.38, 0.92]
    size_m: [0.4, 0.45]
    front_yaw_rad: 0.0
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [-0.57, 0.27]
    size_m: [1.1, 0.5]
    front_yaw_rad: 1.5708
  - id: dining_room_dining_table
    room: dining_room
    category: dining table
    names: [dining table, table, kitchen table]
    center_m: [4.19, 1.75]
    size_m: [1.75, 0.9]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_1
    room: dining_room
    category: chair
    names: [chair]
    center_m: [3.607, 1.025]
    size_m: [0.45, 0.45]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_2
    room: dining_room
    category: chair
    names: [chair]
    center_m: [3.607, 2.475]
    size_m: [0.45, 0.45]
    front_yaw_rad: -1.5708
  - id: dining_room_chair_3
    room: dining_room
    category: chair
    names: [chair]
    center_m: [4.19, 1.025]
    size_m: [0.45, 0.45]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_4
    room: dining_room
    category: chair
    names: [chair]
    center_m: [4.19, 2.475]
    size_m: [0.45, 0.45]
    front_yaw_rad: -1.5708
  - id: dining_room_chair_5
    room: dining_room
    category: chair
    names: [chair]
    center_m: [4.773, 1.025]
    size_m: [0.45, 0.45]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_6
    room: dining_room
    category: chair
    names: [chair]
    center_m: [4.773, 2.475]
    size_m: [0.45, 0.45]
    front_yaw_rad: -1.5708
  - id: dining_room_sideboard
    room: dining_room
    category: sideboard
    names: [sideboard, buffet, credenza]
    center_m: [6.005, 0.75]
    size_m: [0.45, 1.45]
    front_yaw_rad: 3.1416
scenarios:
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': bedroom_nightstand_1
    offset_m: [0.0, -0.1]
    object_height_m: 0.02
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': hallway_console_table
    offset_m: [-0.25, 0.05]
    object_height_m: 0.04
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': dining_room_sideboard
    offset_m: [-0.1, -0.2]
    object_height_m: 0.03
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': bedroom_bed
    offset_m: [0.1, 0.1]
    object_height_m: 0.03
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': dining_room_dining_table
    offset_m: [-0.2, -0.15]
    object_height_m: 0.1
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': bedroom_nightstand_2
    offset_m: [-0.05, 0.15]
    object_height_m: 0.05
distractors:
  - object: picture frame
    'on': bedroom_dresser
    offset_m: [-0.3, 0.15]
    object_height_m: 0.2
