# A generated home: python -m scenarios.homes.generate --seed 14
# home 1, sub-seed '14:1:0'; layout: hallway east-west.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_14_1
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 3.3, y_m: 0.9, yaw_rad: 0.8802}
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
    polygon_m: [[0.0, 0.0], [7.7, 0.0], [7.7, 1.9], [0.0, 1.9]]
  - id: bedroom
    names: [bedroom, bed room]
    polygon_m: [[0.0, -4.2], [3.9, -4.2], [3.9, 0.0], [0.0, 0.0]]
  - id: guest_room
    names: [second bedroom, spare room, guest room]
    polygon_m: [[0.0, 1.9], [3.65, 1.9], [3.65, 5.6], [0.0, 5.6]]
  - id: dining_room
    names: [dining room, diner, eating area]
    polygon_m: [[3.9, -4.2], [7.699999999999999, -4.2], [7.699999999999999, 0.0], [3.9, 0.0]]
doors:
  - id: bedroom_door
    between: [hallway, bedroom]
    wall_y_m: 0.0
    x_from_m: 2.0
    x_to_m: 2.9
  - id: guest_room_door
    between: [hallway, guest_room]
    wall_y_m: 1.9
    x_from_m: 2.15
    x_to_m: 3.05
  - id: dining_room_door
    between: [hallway, dining_room]
    wall_y_m: 0.0
    x_from_m: 4.9
    x_to_m: 5.9
furniture:
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [2.855, -2.62]
    size_m: [2.05, 1.4]
    front_yaw_rad: 3.1416
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [3.655, -1.645]
    size_m: [0.45, 0.45]
    front_yaw_rad: 3.1416
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [3.655, -3.595]
    size_m: [0.45, 0.45]
    front_yaw_rad: 3.1416
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [0.27, -3.11]
    size_m: [0.5, 1.0]
    front_yaw_rad: 0.0
  - id: bedroom_desk
    room: bedroom
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [0.32, -1.06]
    size_m: [0.6, 1.25]
    front_yaw_rad: 0.0
  - id: bedroom_chair
    room: bedroom
    category: chair
    names: [chair]
    center_m: [0.97, -1.06]
    size_m: [0.5, 0.5]
    front_yaw_rad: 3.1416
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [2.21, 4.53]
    size_m: [1.5, 2.1]
    front_yaw_rad: -1.5708
  - id: guest_room_nightstand_1
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [3.235, 5.355]
    size_m: [0.45, 0.45]
    front_yaw_rad: -1.5708
  - id: guest_room_nightstand_2
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [1.185, 5.355]
    size_m: [0.45, 0.45]
    front_yaw_rad: -1.5708
  - id: guest_room_dresser
    room: guest_room
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [0.245, 2.98]
    size_m: [0.45, 1.4]
    front_yaw_rad: 0.0
  - id: dining_room_dining_table
    room: dining_room
    category: dining table
    names: [dining table, table, kitchen table]
    center_m: [5.96, -2.41]
    size_m: [1.6, 0.85]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_1
    room: dining_room
    category: chair
    names: [chair]
    center_m: [5.56, -3.11]
    size_m: [0.5, 0.45]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_2
    room: dining_room
    category: chair
    names: [chair]
    center_m: [5.56, -1.71]
    size_m: [0.5, 0.45]
    front_yaw_rad: -1.5708
  - id: dining_room_chair_3
    room: dining_room
    category: chair
    names: [chair]
    center_m: [6.36, -3.11]
    size_m: [0.5, 0.45]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_4
    room: dining_room
    category: chair
    names: [chair]
    center_m: [6.36, -1.71]
    size_m: [0.5, 0.45]
    front_yaw_rad: -1.5708
  - id: dining_room_sideboard
    room: dining_room
    category: sideboard
    names: [sideboard, buffet, credenza]
    center_m: [4.145, -1.47]
    size_m: [0.45, 1.6]
    front_yaw_rad: 0.0
scenarios:
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': bedroom_nightstand_2
    offset_m: [0.05, 0.0]
    object_height_m: 0.04
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': guest_room_nightstand_2
    offset_m: [-0.05, 0.1]
    object_height_m: 0.03
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': guest_room_bed
    offset_m: [-0.15, 0.45]
    object_height_m: 0.02
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': dining_room_sideboard
    offset_m: [-0.15, 0.2]
    object_height_m: 0.05
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': bedroom_bed
    offset_m: [-0.95, -0.6]
    object_height_m: 0.03
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': guest_room_dresser
    offset_m: [0.0, -0.6]
    object_height_m: 0.1
distractors:
  - object: candle
    'on': dining_room_dining_table
    offset_m: [0.2, 0.1]
    object_height_m: 0.12
  - object: plant
    'on': bedroom_desk
    offset_m: [0.05, -0.5]
    object_height_m: 0.35
