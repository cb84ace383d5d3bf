# A generated home: python -m scenarios.homes.generate --seed 8
# home 0, sub-seed '8:0:0'; layout: open.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_8_0
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 9.25, y_m: 3.1, yaw_rad: 1.9532}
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
  - id: living_room
    names: [lounge, living room, sitting room]
    polygon_m: [[0.0, 0.0], [3.45, 0.0], [3.45, 4.45], [0.0, 4.45]]
  - id: dining_room
    names: [dining room, diner, eating area]
    polygon_m: [[3.45, 0.0], [8.15, 0.0], [8.15, 4.45], [3.45, 4.45]]
  - id: guest_room
    names: [spare bedroom, guest room]
    polygon_m: [[8.15, 0.0], [12.05, 0.0], [12.05, 4.45], [8.15, 4.45]]
doors:
  - id: dining_room_guest_room_door
    between: [dining_room, guest_room]
    wall_x_m: 8.15
    y_from_m: 1.25
    y_to_m: 2.15
  - id: living_room_dining_room_door
    between: [living_room, dining_room]
    wall_x_m: 3.45
    y_from_m: 3.3
    y_to_m: 4.2
furniture:
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [1.73, 0.495]
    size_m: [2.15, 0.95]
    front_yaw_rad: 1.5708
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [1.73, 1.645]
    size_m: [1.1, 0.55]
    front_yaw_rad: 1.5708
  - id: living_room_end_table_1
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [3.13, 0.245]
    size_m: [0.55, 0.45]
    front_yaw_rad: 1.5708
  - id: living_room_end_table_2
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [0.33, 0.27]
    size_m: [0.55, 0.5]
    front_yaw_rad: 1.5708
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [1.05, 4.205]
    size_m: [1.45, 0.45]
    front_yaw_rad: -1.5708
  - id: dining_room_dining_table
    room: dining_room
    category: dining table
    names: [dining table, table, kitchen table]
    center_m: [5.79, 2.23]
    size_m: [0.9, 1.55]
    front_yaw_rad: 0.0
  - id: dining_room_chair_1
    room: dining_room
    category: chair
    names: [chair]
    center_m: [5.065, 1.842]
    size_m: [0.45, 0.45]
    front_yaw_rad: 0.0
  - id: dining_room_chair_2
    room: dining_room
    category: chair
    names: [chair]
    center_m: [6.515, 1.842]
    size_m: [0.45, 0.45]
    front_yaw_rad: 3.1416
  - id: dining_room_chair_3
    room: dining_room
    category: chair
    names: [chair]
    center_m: [5.065, 2.618]
    size_m: [0.45, 0.45]
    front_yaw_rad: 0.0
  - id: dining_room_chair_4
    room: dining_room
    category: chair
    names: [chair]
    center_m: [6.515, 2.618]
    size_m: [0.45, 0.45]
    front_yaw_rad: 3.1416
  - id: dining_room_bookshelf
    room: dining_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [4.18, 0.195]
    size_m: [1.15, 0.35]
    front_yaw_rad: 1.5708
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [10.98, 2.84]
    size_m: [2.1, 1.55]
    front_yaw_rad: 3.1416
  - id: guest_room_nightstand_1
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [11.83, 3.915]
    size_m: [0.4, 0.5]
    front_yaw_rad: 3.1416
  - id: guest_room_nightstand_2
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [11.83, 1.765]
    size_m: [0.4, 0.5]
    front_yaw_rad: 3.1416
  - id: guest_room_dresser
    room: guest_room
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [9.22, 0.245]
    size_m: [1.3, 0.45]
    front_yaw_rad: 1.5708
  - id: guest_room_bookshelf
    room: guest_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [8.32, 3.51]
    size_m: [0.3, 1.2]
    front_yaw_rad: 0.0
scenarios:
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': guest_room_nightstand_1
    offset_m: [-0.1, 0.0]
    object_height_m: 0.03
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': living_room_end_table_2
    offset_m: [-0.1, -0.1]
    object_height_m: 0.03
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': living_room_coffee_table
    offset_m: [0.2, 0.0]
    object_height_m: 0.04
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': living_room_tv_stand
    offset_m: [-0.2, -0.05]
    object_height_m: 0.1
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': guest_room_bed
    offset_m: [-0.65, -0.25]
    object_height_m: 0.03
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': dining_room_dining_table
    offset_m: [0.1, -0.65]
    object_height_m: 0.02
distractors:
  - object: tissue box
    'on': living_room_end_table_1
    offset_m: [0.05, -0.1]
    object_height_m: 0.12
  - object: bowl
    'on': guest_room_nightstand_2
    offset_m: [-0.05, -0.15]
    object_height_m: 0.08
  - object: picture frame
    'on': guest_room_dresser
    offset_m: [0.15, -0.1]
    object_height_m: 0.2
