# A generated home: python -m scenarios.homes.generate --seed 1
# home 0, sub-seed '1:0:0'; layout: hallway north-south.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_1_0
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 1.3, y_m: 4.7, yaw_rad: -0.1837}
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
    polygon_m: [[0.0, 0.0], [1.85, 0.0], [1.85, 11.5], [0.0, 11.5]]
  - id: living_room
    names: [sitting room, living room, lounge]
    polygon_m: [[-4.45, 0.0], [0.0, 0.0], [0.0, 5.15], [-4.45, 5.15]]
  - id: study
    names: [study, library, den]
    polygon_m: [[-3.3, 5.15], [0.0, 5.15], [0.0, 8.3], [-3.3, 8.3]]
  - id: guest_room
    names: [guest room, spare bedroom, second bedroom]
    polygon_m: [[1.85, 0.0], [5.050000000000001, 0.0], [5.050000000000001, 3.45], [1.85, 3.45]]
  - id: kitchen
    names: [kitchen]
    polygon_m: [[-3.3, 8.3], [0.0, 8.3], [0.0, 11.5], [-3.3, 11.5]]
doors:
  - id: living_room_door
    between: [hallway, living_room]
    wall_x_m: 0.0
    y_from_m: 2.35
    y_to_m: 3.3
  - id: study_door
    between: [hallway, study]
    wall_x_m: 0.0
    y_from_m: 6.8
    y_to_m: 7.7
  - id: guest_room_door
    between: [hallway, guest_room]
    wall_x_m: 1.85
    y_from_m: 1.15
    y_to_m: 2.1
  - id: kitchen_door
    between: [hallway, kitchen]
    wall_x_m: 0.0
    y_from_m: 9.15
    y_to_m: 9.95
furniture:
  - id: hallway_console_table
    room: hallway
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [1.04, 0.17]
    size_m: [1.1, 0.3]
    front_yaw_rad: 1.5708
  - id: hallway_bookshelf
    room: hallway
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [1.01, 11.33]
    size_m: [1.05, 0.3]
    front_yaw_rad: -1.5708
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [-2.39, 0.47]
    size_m: [2.0, 0.9]
    front_yaw_rad: 1.5708
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [-2.39, 1.57]
    size_m: [0.95, 0.5]
    front_yaw_rad: 1.5708
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [-1.75, 4.905]
    size_m: [1.35, 0.45]
    front_yaw_rad: -1.5708
  - id: living_room_bookshelf
    room: living_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [-4.255, 1.68]
    size_m: [0.35, 0.85]
    front_yaw_rad: 0.0
  - id: living_room_console_table
    room: living_room
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [-4.255, 3.91]
    size_m: [0.35, 1.1]
    front_yaw_rad: 0.0
  - id: study_desk
    room: study
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [-2.3, 7.955]
    size_m: [1.35, 0.65]
    front_yaw_rad: -1.5708
  - id: study_chair
    room: study
    category: chair
    names: [chair]
    center_m: [-2.3, 7.28]
    size_m: [0.5, 0.5]
    front_yaw_rad: 1.5708
  - id: study_bookshelf_1
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [-1.26, 5.32]
    size_m: [1.05, 0.3]
    front_yaw_rad: 1.5708
  - id: study_bookshelf_2
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [-3.105, 5.76]
    size_m: [0.35, 0.95]
    front_yaw_rad: 0.0
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [4.38, 1.045]
    size_m: [0.9, 2.05]
    front_yaw_rad: 1.5708
  - id: guest_room_nightstand
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [3.68, 0.22]
    size_m: [0.4, 0.4]
    front_yaw_rad: 1.5708
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [-2.71, 11.13]
    size_m: [0.8, 0.7]
    front_yaw_rad: -1.5708
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [-1.99, 11.18]
    size_m: [0.6, 0.6]
    front_yaw_rad: -1.5708
  - id: kitchen_counter
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [-1.02, 11.18]
    size_m: [1.3, 0.6]
    front_yaw_rad: -1.5708
scenarios:
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': study_desk
    offset_m: [-0.4, -0.2]
    object_height_m: 0.02
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': hallway_console_table
    offset_m: [-0.35, -0.05]
    object_height_m: 0.03
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': guest_room_nightstand
    offset_m: [-0.1, -0.05]
    object_height_m: 0.03
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': guest_room_bed
    offset_m: [0.3, 0.75]
    object_height_m: 0.04
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': kitchen_counter
    offset_m: [0.55, 0.0]
    object_height_m: 0.04
distractors:
  - object: tissue box
    'on': living_room_tv_stand
    offset_m: [0.2, -0.1]
    object_height_m: 0.12
  - object: plant
    'on': living_room_console_table
    offset_m: [-0.05, -0.1]
    object_height_m: 0.35
  - object: lamp
    'on': living_room_coffee_table
    offset_m: [-0.35, 0.15]
    object_height_m: 0.45
