# A generated home: python -m scenarios.homes.generate --seed 6
# home 2, sub-seed '6:2:3'; layout: hallway east-west.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_6_2
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 3.2, y_m: 1.2, yaw_rad: -0.5093}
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
    polygon_m: [[0.0, 0.0], [9.85, 0.0], [9.85, 2.0], [0.0, 2.0]]
  - id: bedroom
    names: [bedroom, bed room]
    polygon_m: [[0.0, -4.25], [4.0, -4.25], [4.0, 0.0], [0.0, 0.0]]
  - id: guest_room
    names: [guest room, spare bedroom, second bedroom]
    polygon_m: [[0.0, 2.0], [3.85, 2.0], [3.85, 5.4], [0.0, 5.4]]
  - id: study
    names: [study, office, den]
    polygon_m: [[3.85, 2.0], [6.95, 2.0], [6.95, 4.95], [3.85, 4.95]]
  - id: kitchen
    names: [kitchen, galley]
    polygon_m: [[6.95, 2.0], [9.85, 2.0], [9.85, 6.0], [6.95, 6.0]]
  - id: dining_room
    names: [dining room, diner, eating area]
    polygon_m: [[4.0, -3.3], [8.0, -3.3], [8.0, 0.0], [4.0, 0.0]]
doors:
  - id: bedroom_door
    between: [hallway, bedroom]
    wall_y_m: 0.0
    x_from_m: 0.7
    x_to_m: 1.65
  - id: guest_room_door
    between: [hallway, guest_room]
    wall_y_m: 2.0
    x_from_m: 2.4
    x_to_m: 3.4
  - id: study_door
    between: [hallway, study]
    wall_y_m: 2.0
    x_from_m: 5.45
    x_to_m: 6.35
  - id: kitchen_door
    between: [hallway, kitchen]
    wall_y_m: 2.0
    x_from_m: 8.35
    x_to_m: 9.3
  - id: dining_room_door
    between: [hallway, dining_room]
    wall_y_m: 0.0
    x_from_m: 4.2
    x_to_m: 5.05
  - id: guest_room_study_door
    between: [guest_room, study]
    wall_x_m: 3.85
    y_from_m: 2.4
    y_to_m: 3.4
  - id: study_kitchen_door
    between: [study, kitchen]
    wall_x_m: 6.95
    y_from_m: 2.35
    y_to_m: 3.3
furniture:
  - id: hallway_console_table
    room: hallway
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [9.655, 0.64]
    size_m: [0.35, 1.2]
    front_yaw_rad: 3.1416
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [2.19, -3.18]
    size_m: [1.75, 2.1]
    front_yaw_rad: 1.5708
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [3.315, -4.03]
    size_m: [0.4, 0.4]
    front_yaw_rad: 1.5708
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [1.065, -4.03]
    size_m: [0.4, 0.4]
    front_yaw_rad: 1.5708
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [0.27, -1.61]
    size_m: [0.5, 1.2]
    front_yaw_rad: 0.0
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [1.02, 3.81]
    size_m: [2.0, 0.95]
    front_yaw_rad: 0.0
  - id: guest_room_nightstand_1
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [0.22, 4.56]
    size_m: [0.4, 0.45]
    front_yaw_rad: 0.0
  - id: guest_room_nightstand_2
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [0.22, 3.06]
    size_m: [0.4, 0.45]
    front_yaw_rad: 0.0
  - id: guest_room_dresser
    room: guest_room
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [3.58, 4.69]
    size_m: [0.5, 1.35]
    front_yaw_rad: 3.1416
  - id: study_desk
    room: study
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [5.63, 4.655]
    size_m: [1.3, 0.55]
    front_yaw_rad: -1.5708
  - id: study_chair
    room: study
    category: chair
    names: [chair]
    center_m: [5.63, 4.03]
    size_m: [0.5, 0.5]
    front_yaw_rad: 1.5708
  - id: study_bookshelf
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [4.045, 4.41]
    size_m: [0.35, 0.95]
    front_yaw_rad: 0.0
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [7.54, 5.655]
    size_m: [0.7, 0.65]
    front_yaw_rad: -1.5708
  - id: kitchen_sink
    room: kitchen
    category: sink
    names: [sink, kitchen sink]
    center_m: [8.36, 5.68]
    size_m: [0.9, 0.6]
    front_yaw_rad: -1.5708
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [9.13, 5.68]
    size_m: [0.6, 0.6]
    front_yaw_rad: -1.5708
  - id: dining_room_dining_table
    room: dining_room
    category: dining table
    names: [dining table, table, kitchen table]
    center_m: [6.11, -1.72]
    size_m: [0.8, 1.4]
    front_yaw_rad: 0.0
  - id: dining_room_chair_1
    room: dining_room
    category: chair
    names: [chair]
    center_m: [5.41, -2.07]
    size_m: [0.5, 0.45]
    front_yaw_rad: 0.0
  - id: dining_room_chair_2
    room: dining_room
    category: chair
    names: [chair]
    center_m: [6.81, -2.07]
    size_m: [0.5, 0.45]
    front_yaw_rad: 3.1416
  - id: dining_room_chair_3
    room: dining_room
    category: chair
    names: [chair]
    center_m: [5.41, -1.37]
    size_m: [0.5, 0.45]
    front_yaw_rad: 0.0
  - id: dining_room_chair_4
    room: dining_room
    category: chair
    names: [chair]
    center_m: [6.81, -1.37]
    size_m: [0.5, 0.45]
    front_yaw_rad: 3.1416
scenarios:
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': guest_room_bed
    offset_m: [0.9, -0.25]
    object_height_m: 0.03
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': bedroom_dresser
    offset_m: [-0.15, 0.05]
    object_height_m: 0.04
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': guest_room_nightstand_2
    offset_m: [-0.1, 0.1]
    object_height_m: 0.03
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': dining_room_dining_table
    offset_m: [0.05, 0.6]
    object_height_m: 0.1
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': guest_room_nightstand_1
    offset_m: [0.05, 0.1]
    object_height_m: 0.05
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': study_desk
    offset_m: [0.2, 0.1]
    object_height_m: 0.04
distractors:
  - object: picture frame
    'on': bedroom_nightstand_2
    offset_m: [-0.05, -0.05]
    object_height_m: 0.2
  - object: bowl
    'on': hallway_console_table
    offset_m: [0.05, -0.05]
    object_height_m: 0.08
  - object: plant
    'on': guest_room_dresser
    offset_m: [-0.15, -0.3]
    object_height_m: 0.35
