# A generated home: python -m scenarios.homes.generate --seed 17
# home 3, sub-seed '17:3:0'; layout: hallway north-south.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_17_3
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 0.7, y_m: 2.8, yaw_rad: 2.7044}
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
    polygon_m: [[0.0, 0.0], [1.7, 0.0], [1.7, 8.9], [0.0, 8.9]]
  - id: bedroom
    names: [bedroom, bed room]
    polygon_m: [[-3.85, 0.0], [0.0, 0.0], [0.0, 4.3], [-3.85, 4.3]]
  - id: living_room
    names: [living room, lounge, sitting room]
    polygon_m: [[-4.8, 4.3], [0.0, 4.3], [0.0, 8.899999999999999], [-4.8, 8.899999999999999]]
  - id: guest_room
    names: [guest room, spare bedroom, second bedroom]
    polygon_m: [[1.7, 0.0], [5.35, 0.0], [5.35, 3.25], [1.7, 3.25]]
doors:
  - id: bedroom_door
    between: [hallway, bedroom]
    wall_x_m: 0.0
    y_from_m: 2.95
    y_to_m: 3.85
  - id: living_room_door
    between: [hallway, living_room]
    wall_x_m: 0.0
    y_from_m: 4.85
    y_to_m: 5.7
  - id: guest_room_door
    between: [hallway, guest_room]
    wall_x_m: 1.7
    y_from_m: 0.3
    y_to_m: 1.25
furniture:
  - id: hallway_console_table
    room: hallway
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [0.51, 8.73]
    size_m: [0.9, 0.3]
    front_yaw_rad: -1.5708
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [-2.805, 1.46]
    size_m: [2.05, 1.65]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-3.605, 2.535]
    size_m: [0.45, 0.4]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-3.605, 0.385]
    size_m: [0.45, 0.4]
    front_yaw_rad: 0.0
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [-0.245, 1.66]
    size_m: [0.45, 1.2]
    front_yaw_rad: 3.1416
  - id: bedroom_bookshelf
    room: bedroom
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [-3.17, 4.105]
    size_m: [1.15, 0.35]
    front_yaw_rad: -1.5708
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [-2.41, 4.77]
    size_m: [1.9, 0.9]
    front_yaw_rad: 1.5708
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [-2.41, 5.87]
    size_m: [1.1, 0.5]
    front_yaw_rad: 1.5708
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [-0.9, 8.68]
    size_m: [1.25, 0.4]
    front_yaw_rad: -1.5708
  - id: living_room_armchair
    room: living_room
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [-4.38, 6.71]
    size_m: [0.8, 0.75]
    front_yaw_rad: 0.0
  - id: living_room_side_table
    room: living_room
    category: side table
    names: [side table, small table, little table, table]
    center_m: [-4.555, 7.36]
    size_m: [0.45, 0.45]
    front_yaw_rad: 0.0
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [4.305, 1.3]
    size_m: [2.05, 1.0]
    front_yaw_rad: 3.1416
  - id: guest_room_nightstand_1
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [5.105, 2.075]
    size_m: [0.45, 0.45]
    front_yaw_rad: 3.1416
  - id: guest_room_nightstand_2
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [5.105, 0.525]
    size_m: [0.45, 0.45]
    front_yaw_rad: 3.1416
  - id: guest_room_dresser
    room: guest_room
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [2.4, 2.98]
    size_m: [1.2, 0.5]
    front_yaw_rad: -1.5708
scenarios:
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': living_room_side_table
    offset_m: [0.05, -0.05]
    object_height_m: 0.04
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': bedroom_dresser
    offset_m: [-0.1, 0.4]
    object_height_m: 0.02
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': bedroom_nightstand_1
    offset_m: [0.0, 0.0]
    object_height_m: 0.03
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': hallway_console_table
    offset_m: [0.05, 0.0]
    object_height_m: 0.03
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': living_room_tv_stand
    offset_m: [0.4, 0.05]
    object_height_m: 0.03
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': guest_room_nightstand_1
    offset_m: [-0.05, 0.1]
    object_height_m: 0.04
distractors:
  - object: bowl
    'on': bedroom_bed
    offset_m: [-0.8, 0.05]
    object_height_m: 0.08
  - object: tissue box
    'on': guest_room_bed
    offset_m: [0.8, -0.15]
    object_height_m: 0.12
  - object: lamp
    'on': living_room_coffee_table
    offset_m: [-0.15, 0.05]
    object_height_m: 0.45
  - object: plant
    'on': guest_room_nightstand_2
    offset_m: [0.15, -0.15]
    object_height_m: 0.35
