# A generated home: python -m scenarios.homes.generate --seed 1
# home 6, sub-seed '1:6:0'; layout: hallway north-south.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_1_6
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 1.0, y_m: 4.9, yaw_rad: 2.4387}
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
    polygon_m: [[0.0, 0.0], [1.7, 0.0], [1.7, 11.2], [0.0, 11.2]]
  - id: bedroom
    names: [bedroom, master bedroom]
    polygon_m: [[-4.45, 0.0], [0.0, 0.0], [0.0, 4.2], [-4.45, 4.2]]
  - id: kitchen
    names: [kitchen, galley]
    polygon_m: [[-4.15, 4.2], [0.0, 4.2], [0.0, 8.3], [-4.15, 8.3]]
  - id: study
    names: [study, office, den]
    polygon_m: [[-3.15, 8.3], [0.0, 8.3], [0.0, 11.200000000000001], [-3.15, 11.200000000000001]]
doors:
  - id: bedroom_door
    between: [hallway, bedroom]
    wall_x_m: 0.0
    y_from_m: 2.55
    y_to_m: 3.5
  - id: kitchen_door
    between: [hallway, kitchen]
    wall_x_m: 0.0
    y_from_m: 7.05
    y_to_m: 7.85
  - id: study_door
    between: [hallway, study]
    wall_x_m: 0.0
    y_from_m: 9.0
    y_to_m: 10.0
furniture:
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [-2.66, 3.13]
    size_m: [1.6, 2.1]
    front_yaw_rad: -1.5708
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-1.56, 3.98]
    size_m: [0.5, 0.4]
    front_yaw_rad: -1.5708
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-3.76, 3.98]
    size_m: [0.5, 0.4]
    front_yaw_rad: -1.5708
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [-1.13, 0.27]
    size_m: [1.15, 0.5]
    front_yaw_rad: 1.5708
  - id: bedroom_armchair
    room: bedroom
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [-3.82, 0.445]
    size_m: [0.8, 0.85]
    front_yaw_rad: 1.5708
  - id: bedroom_side_table
    room: bedroom
    category: side table
    names: [side table, small table, little table, table]
    center_m: [-3.145, 0.245]
    size_m: [0.45, 0.45]
    front_yaw_rad: 1.5708
  - id: bedroom_bookshelf
    room: bedroom
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [-4.255, 2.01]
    size_m: [0.35, 0.9]
    front_yaw_rad: 0.0
  - id: kitchen_counter_1
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [-3.515, 4.52]
    size_m: [1.1, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [-2.645, 4.52]
    size_m: [0.6, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_sink
    room: kitchen
    category: sink
    names: [sink, kitchen sink]
    center_m: [-1.825, 4.52]
    size_m: [1.0, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [-0.93, 4.57]
    size_m: [0.75, 0.7]
    front_yaw_rad: 1.5708
  - id: kitchen_counter_2
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [-2.88, 7.98]
    size_m: [1.15, 0.6]
    front_yaw_rad: -1.5708
  - id: study_desk
    room: study
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [-2.45, 8.645]
    size_m: [1.3, 0.65]
    front_yaw_rad: 1.5708
  - id: study_chair
    room: study
    category: chair
    names: [chair]
    center_m: [-2.45, 9.32]
    size_m: [0.5, 0.5]
    front_yaw_rad: -1.5708
  - id: study_bookshelf
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [-2.32, 11.03]
    size_m: [0.8, 0.3]
    front_yaw_rad: -1.5708
scenarios:
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': bedroom_dresser
    offset_m: [0.2, -0.05]
    object_height_m: 0.04
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': bedroom_bed
    offset_m: [0.4, -0.95]
    object_height_m: 0.03
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': bedroom_nightstand_2
    offset_m: [0.15, 0.05]
    object_height_m: 0.04
distractors:
  - object: vase
    'on': kitchen_counter_1
    offset_m: [-0.15, -0.05]
    object_height_m: 0.3
  - object: candle
    'on': study_desk
    offset_m: [-0.35, -0.05]
    object_height_m: 0.12
  - object: tissue box
    'on': bedroom_side_table
    offset_m: [0.0, 0.0]
    object_height_m: 0.12
  - object: plant
    'on': bedroom_nightstand_1
    offset_m: [0.1, -0.1]
    object_height_m: 0.35
