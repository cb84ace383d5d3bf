# A generated home: python -m scenarios.homes.generate --seed 1
# home 4, sub-seed '1:4:0'; layout: hallway north-south.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_1_4
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: -2.85, y_m: 6.7, yaw_rad: -0.2304}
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
    polygon_m: [[0.0, 0.0], [1.85, 0.0], [1.85, 8.7], [0.0, 8.7]]
  - id: living_room
    names: [living room, lounge, sitting room]
    polygon_m: [[-5.05, 0.0], [0.0, 0.0], [0.0, 4.9], [-5.05, 4.9]]
  - id: kitchen
    names: [kitchen]
    polygon_m: [[-4.15, 4.9], [0.0, 4.9], [0.0, 8.7], [-4.15, 8.7]]
  - id: guest_room
    names: [guest room, spare bedroom, second bedroom]
    polygon_m: [[1.85, 0.0], [5.300000000000001, 0.0], [5.300000000000001, 3.6], [1.85, 3.6]]
doors:
  - id: living_room_door
    between: [hallway, living_room]
    wall_x_m: 0.0
    y_from_m: 0.2
    y_to_m: 1.0
  - id: kitchen_door
    between: [hallway, kitchen]
    wall_x_m: 0.0
    y_from_m: 5.2
    y_to_m: 6.0
  - id: guest_room_door
    between: [hallway, guest_room]
    wall_x_m: 1.85
    y_from_m: 2.2
    y_to_m: 3.05
  - id: living_room_kitchen_door
    between: [living_room, kitchen]
    wall_y_m: 4.9
    x_from_m: -3.05
    x_to_m: -2.25
furniture:
  - id: hallway_console_table
    room: hallway
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [0.85, 8.53]
    size_m: [1.15, 0.3]
    front_yaw_rad: -1.5708
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [-4.04, 0.495]
    size_m: [1.95, 0.95]
    front_yaw_rad: 1.5708
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [-4.04, 1.62]
    size_m: [0.95, 0.5]
    front_yaw_rad: 1.5708
  - id: living_room_end_table
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [-2.74, 0.295]
    size_m: [0.55, 0.55]
    front_yaw_rad: 1.5708
  - id: living_room_bookshelf
    room: living_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [-4.855, 3.77]
    size_m: [0.35, 0.9]
    front_yaw_rad: 0.0
  - id: living_room_console_table
    room: living_room
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [-0.195, 2.93]
    size_m: [0.35, 1.0]
    front_yaw_rad: 3.1416
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [-3.77, 8.33]
    size_m: [0.7, 0.7]
    front_yaw_rad: -1.5708
  - id: kitchen_sink
    room: kitchen
    category: sink
    names: [sink, kitchen sink]
    center_m: [-3.0, 8.38]
    size_m: [0.8, 0.6]
    front_yaw_rad: -1.5708
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [-2.28, 8.38]
    size_m: [0.6, 0.6]
    front_yaw_rad: -1.5708
  - id: kitchen_counter
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [-1.31, 8.38]
    size_m: [1.3, 0.6]
    front_yaw_rad: -1.5708
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [4.17, 2.58]
    size_m: [1.0, 2.0]
    front_yaw_rad: -1.5708
  - id: guest_room_nightstand
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [3.42, 3.38]
    size_m: [0.4, 0.4]
    front_yaw_rad: -1.5708
  - id: guest_room_dresser
    room: guest_room
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [3.72, 0.245]
    size_m: [1.35, 0.45]
    front_yaw_rad: 1.5708
scenarios:
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': kitchen_counter
    offset_m: [0.15, 0.05]
    object_height_m: 0.04
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': guest_room_nightstand
    offset_m: [-0.05, 0.05]
    object_height_m: 0.03
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': guest_room_dresser
    offset_m: [-0.55, 0.15]
    object_height_m: 0.02
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': living_room_console_table
    offset_m: [-0.1, -0.3]
    object_height_m: 0.03
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': guest_room_bed
    offset_m: [-0.2, -0.4]
    object_height_m: 0.05
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': living_room_end_table
    offset_m: [-0.1, 0.1]
    object_height_m: 0.03
distractors:
  - object: picture frame
    'on': living_room_coffee_table
    offset_m: [-0.35, 0.1]
    object_height_m: 0.2
  - object: candle
    'on': hallway_console_table
    offset_m: [0.2, 0.05]
    object_height_m: 0.12
