# A generated home: python -m scenarios.homes.generate --seed 19
# home 1, sub-seed '19:1:0'; layout: hallway east-west.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_19_1
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 5.0, y_m: 0.5, yaw_rad: 1.9807}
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
    polygon_m: [[0.0, 0.0], [7.3, 0.0], [7.3, 1.55], [0.0, 1.55]]
  - id: bedroom
    names: [bedroom, sleeping room]
    polygon_m: [[0.0, -4.5], [3.65, -4.5], [3.65, 0.0], [0.0, 0.0]]
  - id: guest_room
    names: [spare bedroom, guest room]
    polygon_m: [[3.65, -3.0], [7.3, -3.0], [7.3, 0.0], [3.65, 0.0]]
doors:
  - id: bedroom_door
    between: [hallway, bedroom]
    wall_y_m: 0.0
    x_from_m: 1.75
    x_to_m: 2.55
  - id: guest_room_door
    between: [hallway, guest_room]
    wall_y_m: 0.0
    x_from_m: 4.05
    x_to_m: 4.9
  - id: bedroom_guest_room_door
    between: [bedroom, guest_room]
    wall_x_m: 3.65
    y_from_m: -2.8
    y_to_m: -2.0
furniture:
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [1.02, -2.41]
    size_m: [2.0, 1.6]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [0.245, -1.335]
    size_m: [0.45, 0.45]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [0.245, -3.485]
    size_m: [0.45, 0.45]
    front_yaw_rad: 0.0
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [2.36, -4.23]
    size_m: [1.15, 0.5]
    front_yaw_rad: 1.5708
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [6.255, -1.94]
    size_m: [2.05, 0.95]
    front_yaw_rad: 3.1416
  - id: guest_room_nightstand_1
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [7.055, -1.215]
    size_m: [0.45, 0.4]
    front_yaw_rad: 3.1416
  - id: guest_room_nightstand_2
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [7.055, -2.665]
    size_m: [0.45, 0.4]
    front_yaw_rad: 3.1416
scenarios:
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': bedroom_nightstand_1
    offset_m: [0.05, -0.1]
    object_height_m: 0.03
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': bedroom_dresser
    offset_m: [-0.1, 0.0]
    object_height_m: 0.02
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': guest_room_nightstand_1
    offset_m: [0.15, -0.1]
    object_height_m: 0.1
distractors:
  - object: tissue box
    'on': bedroom_bed
    offset_m: [0.8, 0.65]
    object_height_m: 0.12
  - object: bowl
    'on': guest_room_nightstand_2
    offset_m: [-0.1, 0.1]
    object_height_m: 0.08
