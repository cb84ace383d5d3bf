# A generated home: python -m scenarios.homes.generate --seed 12
# home 2, sub-seed '12:2:0'; layout: hallway east-west.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_12_2
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 3.4, y_m: 0.5, yaw_rad: 0.3554}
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
    polygon_m: [[0.0, 0.0], [8.4, 0.0], [8.4, 1.85], [0.0, 1.85]]
  - id: living_room
    names: [family room, living room, den]
    polygon_m: [[0.0, -5.1], [5.15, -5.1], [5.15, 0.0], [0.0, 0.0]]
  - id: guest_room
    names: [spare bedroom, guest room]
    polygon_m: [[0.0, 1.85], [3.3, 1.85], [3.3, 5.0], [0.0, 5.0]]
  - id: dining_room
    names: [dining room, diner, eating area]
    polygon_m: [[5.15, -4.45], [8.4, -4.45], [8.4, 0.0], [5.15, 0.0]]
doors:
  - id: living_room_door
    between: [hallway, living_room]
    wall_y_m: 0.0
    x_from_m: 3.55
    x_to_m: 4.45
  - id: guest_room_door
    between: [hallway, guest_room]
    wall_y_m: 1.85
    x_from_m: 0.15
    x_to_m: 1.1
  - id: dining_room_door
    between: [hallway, dining_room]
    wall_y_m: 0.0
    x_from_m: 5.9
    x_to_m: 6.85
furniture:
  - id: hallway_console_table
    room: hallway
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [8.23, 0.86]
    size_m: [0.3, 1.0]
    front_yaw_rad: 3.1416
  - id: hallway_bookshelf
    room: hallway
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [5.37, 1.655]
    size_m: [1.2, 0.35]
    front_yaw_rad: -1.5708
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [0.495, -3.39]
    size_m: [0.95, 1.9]
    front_yaw_rad: 0.0
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [1.645, -3.39]
    size_m: [0.55, 1.0]
    front_yaw_rad: 0.0
  - id: living_room_end_table
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [0.27, -2.14]
    size_m: [0.5, 0.5]
    front_yaw_rad: 0.0
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [2.28, 3.6]
    size_m: [2.0, 1.8]
    front_yaw_rad: 3.1416
  - id: guest_room_nightstand_1
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [3.055, 4.75]
    size_m: [0.45, 0.4]
    front_yaw_rad: 3.1416
  - id: guest_room_nightstand_2
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [3.055, 2.45]
    size_m: [0.45, 0.4]
    front_yaw_rad: 3.1416
  - id: guest_room_bookshelf
    room: guest_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [0.17, 4.26]
    size_m: [0.3, 1.2]
    front_yaw_rad: 0.0
  - id: dining_room_dining_table
    room: dining_room
    category: dining table
    names: [dining table, table, kitchen table]
    center_m: [6.77, -2.6]
    size_m: [1.4, 0.85]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_1
    room: dining_room
    category: chair
    names: [chair]
    center_m: [6.42, -3.325]
    size_m: [0.45, 0.5]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_2
    room: dining_room
    category: chair
    names: [chair]
    center_m: [6.42, -1.875]
    size_m: [0.45, 0.5]
    front_yaw_rad: -1.5708
  - id: dining_room_chair_3
    room: dining_room
    category: chair
    names: [chair]
    center_m: [7.12, -3.325]
    size_m: [0.45, 0.5]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_4
    room: dining_room
    category: chair
    names: [chair]
    center_m: [7.12, -1.875]
    size_m: [0.45, 0.5]
    front_yaw_rad: -1.5708
  - id: dining_room_bookshelf
    room: dining_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [5.32, -1.32]
    size_m: [0.3, 1.15]
    front_yaw_rad: 0.0
scenarios:
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': guest_room_nightstand_2
    offset_m: [-0.1, -0.05]
    object_height_m: 0.03
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': hallway_console_table
    offset_m: [-0.05, -0.25]
    object_height_m: 0.02
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': living_room_coffee_table
    offset_m: [0.1, -0.2]
    object_height_m: 0.1
distractors:
  - object: vase
    'on': living_room_end_table
    offset_m: [0.1, -0.15]
    object_height_m: 0.3
  - object: tissue box
    'on': dining_room_dining_table
    offset_m: [-0.15, 0.35]
    object_height_m: 0.12
  - object: plant
    'on': guest_room_bed
    offset_m: [-0.55, 0.7]
    object_height_m: 0.35
