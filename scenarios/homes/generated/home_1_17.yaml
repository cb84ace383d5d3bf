# A generated home: python -m scenarios.homes.generate --seed 1
# home 17, sub-seed '1:17:0'; layout: hallway north-south.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_1_17
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 0.6, y_m: 2.1, yaw_rad: -0.6439}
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
    polygon_m: [[0.0, 0.0], [1.7, 0.0], [1.7, 4.45], [0.0, 4.45]]
  - id: bedroom
    names: [bedroom, master bedroom]
    polygon_m: [[-4.5, 0.0], [0.0, 0.0], [0.0, 4.45], [-4.5, 4.45]]
  - id: guest_room
    names: [spare bedroom, guest room]
    polygon_m: [[1.7, 0.0], [5.5, 0.0], [5.5, 3.65], [1.7, 3.65]]
doors:
  - id: bedroom_door
    between: [hallway, bedroom]
    wall_x_m: 0.0
    y_from_m: 1.65
    y_to_m: 2.45
  - id: guest_room_door
    between: [hallway, guest_room]
    wall_x_m: 1.7
    y_from_m: 1.7
    y_to_m: 2.55
furniture:
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [-3.48, 1.4]
    size_m: [2.0, 1.65]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-4.28, 2.475]
    size_m: [0.4, 0.4]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-4.28, 0.325]
    size_m: [0.4, 0.4]
    front_yaw_rad: 0.0
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [-3.74, 4.18]
    size_m: [1.2, 0.5]
    front_yaw_rad: -1.5708
  - id: bedroom_desk
    room: bedroom
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [-0.63, 4.13]
    size_m: [1.1, 0.6]
    front_yaw_rad: -1.5708
  - id: bedroom_chair
    room: bedroom
    category: chair
    names: [chair]
    center_m: [-0.63, 3.505]
    size_m: [0.45, 0.45]
    front_yaw_rad: 1.5708
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [4.01, 1.07]
    size_m: [1.7, 2.1]
    front_yaw_rad: 1.5708
  - id: guest_room_nightstand_1
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [5.16, 0.245]
    size_m: [0.5, 0.45]
    front_yaw_rad: 1.5708
  - id: guest_room_nightstand_2
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [2.86, 0.245]
    size_m: [0.5, 0.45]
    front_yaw_rad: 1.5708
  - id: guest_room_dresser
    room: guest_room
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [3.5, 3.405]
    size_m: [1.35, 0.45]
    front_yaw_rad: -1.5708
scenarios:
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': bedroom_bed
    offset_m: [0.0, 0.5]
    object_height_m: 0.05
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': guest_room_dresser
    offset_m: [0.0, 0.05]
    object_height_m: 0.03
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': bedroom_dresser
    offset_m: [0.05, -0.15]
    object_height_m: 0.04
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': bedroom_desk
    offset_m: [0.1, -0.1]
    object_height_m: 0.1
distractors:
  - object: tissue box
    'on': guest_room_bed
    offset_m: [0.1, 0.1]
    object_height_m: 0.12
  - object: lamp
    'on': guest_room_nightstand_2
    offset_m: [0.15, -0.15]
    object_height_m: 0.45
  - object: candle
    'on': guest_room_nightstand_1
    offset_m: [0.0, -0.1]
    object_height_m: 0.12
  - object: vase
    'on': bedroom_nightstand_2
    offset_m: [-0.05, 0.0]
    object_height_m: 0.3
