# A generated home: python -m scenarios.homes.generate --seed 12
# home 0, sub-seed '12:0:1'; layout: hallway north-south.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_12_0
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 0.7, y_m: 5.8, yaw_rad: 1.5311}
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
    polygon_m: [[0.0, 0.0], [1.55, 0.0], [1.55, 11.05], [0.0, 11.05]]
  - id: bedroom
    names: [bedroom, sleeping room]
    polygon_m: [[-3.7, 0.0], [0.0, 0.0], [0.0, 3.25], [-3.7, 3.25]]
  - id: study
    names: [study, office, den]
    polygon_m: [[1.55, 0.0], [4.4, 0.0], [4.4, 3.3], [1.55, 3.3]]
  - id: guest_room
    names: [guest room, spare bedroom, second bedroom]
    polygon_m: [[1.55, 3.3], [4.75, 3.3], [4.75, 7.3], [1.55, 7.3]]
  - id: kitchen
    names: [kitchen, galley]
    polygon_m: [[1.55, 7.3], [5.6499999999999995, 7.3], [5.6499999999999995, 11.05], [1.55, 11.05]]
doors:
  - id: bedroom_door
    between: [hallway, bedroom]
    wall_x_m: 0.0
    y_from_m: 0.8
    y_to_m: 1.75
  - id: study_door
    between: [hallway, study]
    wall_x_m: 1.55
    y_from_m: 2.1
    y_to_m: 3.0
  - id: guest_room_door
    between: [hallway, guest_room]
    wall_x_m: 1.55
    y_from_m: 4.1
    y_to_m: 5.0
  - id: kitchen_door
    between: [hallway, kitchen]
    wall_x_m: 1.55
    y_from_m: 9.15
    y_to_m: 9.95
  - id: study_guest_room_door
    between: [study, guest_room]
    wall_y_m: 3.3
    x_from_m: 1.7
    x_to_m: 2.5
furniture:
  - id: hallway_console_table
    room: hallway
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [1.0, 0.195]
    size_m: [0.95, 0.35]
    front_yaw_rad: 1.5708
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [-2.36, 2.23]
    size_m: [1.7, 2.0]
    front_yaw_rad: -1.5708
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-1.26, 3.005]
    size_m: [0.4, 0.45]
    front_yaw_rad: -1.5708
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-3.46, 3.005]
    size_m: [0.4, 0.45]
    front_yaw_rad: -1.5708
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [-1.58, 0.27]
    size_m: [1.35, 0.5]
    front_yaw_rad: 1.5708
  - id: study_desk
    room: study
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [4.105, 1.92]
    size_m: [0.55, 1.35]
    front_yaw_rad: 3.1416
  - id: study_chair
    room: study
    category: chair
    names: [chair]
    center_m: [3.48, 1.92]
    size_m: [0.5, 0.45]
    front_yaw_rad: 0.0
  - id: study_bookshelf
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [2.74, 0.17]
    size_m: [1.2, 0.3]
    front_yaw_rad: 1.5708
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [3.68, 5.81]
    size_m: [2.1, 1.0]
    front_yaw_rad: 3.1416
  - id: guest_room_nightstand
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [4.505, 6.56]
    size_m: [0.45, 0.4]
    front_yaw_rad: 3.1416
  - id: guest_room_dresser
    room: guest_room
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [4.01, 3.57]
    size_m: [1.15, 0.5]
    front_yaw_rad: 1.5708
  - id: kitchen_counter_1
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [2.255, 7.62]
    size_m: [1.35, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [3.25, 7.62]
    size_m: [0.6, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_counter_2
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [4.17, 7.62]
    size_m: [1.2, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [5.165, 7.645]
    size_m: [0.75, 0.65]
    front_yaw_rad: 1.5708
  - id: kitchen_island
    room: kitchen
    category: island
    names: [island, kitchen island, counter]
    center_m: [3.75, 9.55]
    size_m: [1.55, 0.8]
    front_yaw_rad: 1.5708
scenarios:
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': bedroom_nightstand_2
    offset_m: [-0.1, 0.1]
    object_height_m: 0.05
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': kitchen_island
    offset_m: [-0.65, 0.15]
    object_height_m: 0.04
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': bedroom_dresser
    offset_m: [-0.1, 0.05]
    object_height_m: 0.03
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': hallway_console_table
    offset_m: [-0.3, -0.1]
    object_height_m: 0.1
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': guest_room_bed
    offset_m: [0.85, -0.15]
    object_height_m: 0.04
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': guest_room_nightstand
    offset_m: [0.1, -0.05]
    object_height_m: 0.03
distractors:
  - object: plant
    'on': bedroom_nightstand_1
    offset_m: [-0.1, -0.1]
    object_height_m: 0.35
  - object: tissue box
    'on': kitchen_counter_2
    offset_m: [-0.1, 0.0]
    object_height_m: 0.12
  - object: vase
    'on': kitchen_counter_1
    offset_m: [0.15, 0.15]
    object_height_m: 0.3
  - object: bowl
    'on': study_desk
    offset_m: [-0.05, -0.55]
    object_height_m: 0.08
