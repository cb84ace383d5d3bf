# A generated home: python -m scenarios.homes.generate --seed 18
# home 0, sub-seed '18:0:0'; layout: hallway north-south.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_18_0
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 0.7, y_m: 5.8, yaw_rad: 2.5316}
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
    polygon_m: [[0.0, 0.0], [1.95, 0.0], [1.95, 7.95], [0.0, 7.95]]
  - id: bedroom
    names: [bedroom, master bedroom]
    polygon_m: [[-3.85, 0.0], [0.0, 0.0], [0.0, 4.4], [-3.85, 4.4]]
  - id: study
    names: [study, office, den]
    polygon_m: [[1.95, 0.0], [4.75, 0.0], [4.75, 3.15], [1.95, 3.15]]
  - id: kitchen
    names: [kitchen]
    polygon_m: [[1.95, 3.15], [6.2, 3.15], [6.2, 7.949999999999999], [1.95, 7.949999999999999]]
doors:
  - id: bedroom_door
    between: [hallway, bedroom]
    wall_x_m: 0.0
    y_from_m: 0.65
    y_to_m: 1.55
  - id: study_door
    between: [hallway, study]
    wall_x_m: 1.95
    y_from_m: 1.2
    y_to_m: 2.1
  - id: kitchen_door
    between: [hallway, kitchen]
    wall_x_m: 1.95
    y_from_m: 6.05
    y_to_m: 6.9
furniture:
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [-2.78, 2.96]
    size_m: [2.1, 1.7]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-3.605, 4.06]
    size_m: [0.45, 0.4]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-3.605, 1.86]
    size_m: [0.45, 0.4]
    front_yaw_rad: 0.0
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [-2.75, 0.27]
    size_m: [1.3, 0.5]
    front_yaw_rad: 1.5708
  - id: bedroom_bookshelf
    room: bedroom
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [-0.17, 3.28]
    size_m: [0.3, 1.2]
    front_yaw_rad: 3.1416
  - id: study_desk
    room: study
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [4.43, 1.18]
    size_m: [0.6, 1.3]
    front_yaw_rad: 3.1416
  - id: study_chair
    room: study
    category: chair
    names: [chair]
    center_m: [3.78, 1.18]
    size_m: [0.5, 0.5]
    front_yaw_rad: 0.0
  - id: study_bookshelf
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [2.68, 2.955]
    size_m: [1.0, 0.35]
    front_yaw_rad: -1.5708
  - id: kitchen_counter_1
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [5.88, 3.96]
    size_m: [0.6, 1.0]
    front_yaw_rad: 3.1416
  - id: kitchen_counter_2
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [5.88, 5.005]
    size_m: [0.6, 1.05]
    front_yaw_rad: 3.1416
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [5.88, 5.85]
    size_m: [0.6, 0.6]
    front_yaw_rad: 3.1416
  - id: kitchen_sink
    room: kitchen
    category: sink
    names: [sink, kitchen sink]
    center_m: [5.88, 6.57]
    size_m: [0.6, 0.8]
    front_yaw_rad: 3.1416
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [5.83, 7.365]
    size_m: [0.7, 0.75]
    front_yaw_rad: 3.1416
  - id: kitchen_island
    room: kitchen
    category: island
    names: [island, kitchen island, counter]
    center_m: [3.79, 4.87]
    size_m: [1.7, 0.9]
    front_yaw_rad: 1.5708
scenarios:
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': study_desk
    offset_m: [0.0, -0.55]
    object_height_m: 0.05
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': bedroom_nightstand_2
    offset_m: [0.1, 0.1]
    object_height_m: 0.03
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': bedroom_bed
    offset_m: [-0.75, 0.55]
    object_height_m: 0.03
distractors:
  - object: picture frame
    'on': kitchen_counter_1
    offset_m: [0.05, -0.1]
    object_height_m: 0.2
  - object: plant
    'on': kitchen_island
    offset_m: [0.4, -0.05]
    object_height_m: 0.35
