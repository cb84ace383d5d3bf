# A generated home: python -m scenarios.homes.generate --seed 11
# home 3, sub-seed '11:3:0'; layout: hallway north-south.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_11_3
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 0.7, y_m: 6.3, yaw_rad: 2.4361}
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
    polygon_m: [[0.0, 0.0], [1.55, 0.0], [1.55, 11.75], [0.0, 11.75]]
  - id: bedroom
    names: [bedroom, master bedroom]
    polygon_m: [[-3.35, 0.0], [0.0, 0.0], [0.0, 3.95], [-3.35, 3.95]]
  - id: guest_room
    names: [spare bedroom, guest room]
    polygon_m: [[-3.7, 3.95], [0.0, 3.95], [0.0, 7.35], [-3.7, 7.35]]
  - id: dining_room
    names: [dining room, dining area]
    polygon_m: [[-3.5, 7.35], [0.0, 7.35], [0.0, 11.75], [-3.5, 11.75]]
doors:
  - id: bedroom_door
    between: [hallway, bedroom]
    wall_x_m: 0.0
    y_from_m: 2.55
    y_to_m: 3.35
  - id: guest_room_door
    between: [hallway, guest_room]
    wall_x_m: 0.0
    y_from_m: 5.1
    y_to_m: 6.0
  - id: dining_room_door
    between: [hallway, dining_room]
    wall_x_m: 0.0
    y_from_m: 8.6
    y_to_m: 9.6
furniture:
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [-2.2, 1.045]
    size_m: [1.5, 2.05]
    front_yaw_rad: 1.5708
  - id: bedroom_nightstand
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-1.175, 0.245]
    size_m: [0.45, 0.45]
    front_yaw_rad: 1.5708
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [-1.64, 3.705]
    size_m: [1.35, 0.45]
    front_yaw_rad: -1.5708
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [-2.655, 5.69]
    size_m: [2.05, 1.0]
    front_yaw_rad: 0.0
  - id: guest_room_nightstand_1
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-3.455, 6.465]
    size_m: [0.45, 0.45]
    front_yaw_rad: 0.0
  - id: guest_room_nightstand_2
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-3.455, 4.915]
    size_m: [0.45, 0.45]
    front_yaw_rad: 0.0
  - id: guest_room_bookshelf
    room: guest_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [-1.0, 4.12]
    size_m: [0.8, 0.3]
    front_yaw_rad: 1.5708
  - id: dining_room_dining_table
    room: dining_room
    category: dining table
    names: [dining table, table, kitchen table]
    center_m: [-2.17, 9.24]
    size_m: [1.4, 0.85]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_1
    room: dining_room
    category: chair
    names: [chair]
    center_m: [-2.52, 8.515]
    size_m: [0.45, 0.5]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_2
    room: dining_room
    category: chair
    names: [chair]
    center_m: [-2.52, 9.965]
    size_m: [0.45, 0.5]
    front_yaw_rad: -1.5708
  - id: dining_room_chair_3
    room: dining_room
    category: chair
    names: [chair]
    center_m: [-1.82, 8.515]
    size_m: [0.45, 0.5]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_4
    room: dining_room
    category: chair
    names: [chair]
    center_m: [-1.82, 9.965]
    size_m: [0.45, 0.5]
    front_yaw_rad: -1.5708
  - id: dining_room_sideboard
    room: dining_room
    category: sideboard
    names: [sideboard, buffet, credenza]
    center_m: [-2.19, 11.505]
    size_m: [1.6, 0.45]
    front_yaw_rad: -1.5708
  - id: dining_room_bookshelf
    room: dining_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [-0.17, 10.93]
    size_m: [0.3, 0.9]
    front_yaw_rad: 3.1416
scenarios:
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': guest_room_nightstand_2
    offset_m: [-0.15, 0.1]
    object_height_m: 0.1
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': bedroom_dresser
    offset_m: [0.1, 0.05]
    object_height_m: 0.05
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': bedroom_nightstand
    offset_m: [0.05, -0.1]
    object_height_m: 0.03
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': guest_room_bed
    offset_m: [0.6, -0.05]
    object_height_m: 0.03
distractors:
  - object: candle
    'on': bedroom_bed
    offset_m: [0.1, 0.65]
    object_height_m: 0.12
  - object: lamp
    'on': dining_room_sideboard
    offset_m: [-0.45, -0.05]
    object_height_m: 0.45
  - object: plant
    'on': guest_room_nightstand_1
    offset_m: [0.1, -0.15]
    object_height_m: 0.35
  - object: vase
    'on': dining_room_dining_table
    offset_m: [-0.1, -0.25]
    object_height_m: 0.3
