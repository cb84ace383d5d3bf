# A generated home: python -m scenarios.homes.generate --seed 11
# home 2, sub-seed '11:2:0'; layout: open.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_11_2
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 6.85, y_m: 4.8, yaw_rad: -1.9866}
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
  - id: bedroom
    names: [bedroom, bed room]
    polygon_m: [[0.0, 0.0], [3.35, 0.0], [3.35, 4.24], [0.0, 4.24]]
  - id: study
    names: [study, library, den]
    polygon_m: [[0.0, 4.24], [3.35, 4.24], [3.35, 7.85], [0.0, 7.85]]
  - id: living_room
    names: [living room, lounge, sitting room]
    polygon_m: [[3.35, 0.0], [8.35, 0.0], [8.35, 7.85], [3.35, 7.85]]
  - id: kitchen
    names: [kitchen]
    polygon_m: [[8.35, 0.0], [12.649999999999999, 0.0], [12.649999999999999, 7.85], [8.35, 7.85]]
doors:
  - id: bedroom_living_room_door
    between: [bedroom, living_room]
    wall_x_m: 3.35
    y_from_m: 1.05
    y_to_m: 1.9
  - id: bedroom_study_door
    between: [bedroom, study]
    wall_y_m: 4.24
    x_from_m: 0.8
    x_to_m: 1.75
  - id: living_room_kitchen_door
    between: [living_room, kitchen]
    wall_x_m: 8.35
    y_from_m: 5.05
    y_to_m: 6.0
furniture:
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [0.75, 1.02]
    size_m: [1.45, 2.0]
    front_yaw_rad: 1.5708
  - id: bedroom_nightstand
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [1.75, 0.22]
    size_m: [0.45, 0.4]
    front_yaw_rad: 1.5708
  - id: bedroom_desk
    room: bedroom
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [3.055, 3.37]
    size_m: [0.55, 1.4]
    front_yaw_rad: 3.1416
  - id: bedroom_chair
    room: bedroom
    category: chair
    names: [chair]
    center_m: [2.43, 3.37]
    size_m: [0.5, 0.45]
    front_yaw_rad: 0.0
  - id: study_desk
    room: study
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [2.71, 7.53]
    size_m: [1.1, 0.6]
    front_yaw_rad: -1.5708
  - id: study_chair
    room: study
    category: chair
    names: [chair]
    center_m: [2.71, 6.905]
    size_m: [0.45, 0.45]
    front_yaw_rad: 1.5708
  - id: study_bookshelf
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [0.195, 6.73]
    size_m: [0.35, 0.8]
    front_yaw_rad: 0.0
  - id: study_armchair
    room: study
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [2.905, 4.91]
    size_m: [0.85, 0.8]
    front_yaw_rad: 3.1416
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [5.36, 0.47]
    size_m: [1.8, 0.9]
    front_yaw_rad: 1.5708
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [5.36, 1.595]
    size_m: [0.9, 0.55]
    front_yaw_rad: 1.5708
  - id: living_room_end_table_1
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [6.535, 0.245]
    size_m: [0.45, 0.45]
    front_yaw_rad: 1.5708
  - id: living_room_end_table_2
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [4.185, 0.245]
    size_m: [0.45, 0.45]
    front_yaw_rad: 1.5708
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [6.5, 7.605]
    size_m: [1.4, 0.45]
    front_yaw_rad: -1.5708
  - id: living_room_armchair
    room: living_room
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [3.745, 5.93]
    size_m: [0.75, 0.8]
    front_yaw_rad: 0.0
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [12.28, 2.975]
    size_m: [0.7, 0.7]
    front_yaw_rad: 3.1416
  - id: kitchen_sink
    room: kitchen
    category: sink
    names: [sink, kitchen sink]
    center_m: [12.33, 3.77]
    size_m: [0.6, 0.85]
    front_yaw_rad: 3.1416
  - id: kitchen_counter_1
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [12.33, 4.94]
    size_m: [0.6, 1.45]
    front_yaw_rad: 3.1416
  - id: kitchen_counter_2
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [12.33, 6.41]
    size_m: [0.6, 1.45]
    front_yaw_rad: 3.1416
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [12.33, 7.455]
    size_m: [0.6, 0.6]
    front_yaw_rad: 3.1416
  - id: kitchen_island
    room: kitchen
    category: island
    names: [island, kitchen island, counter]
    center_m: [10.5, 3.92]
    size_m: [0.85, 1.25]
    front_yaw_rad: 0.0
scenarios:
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': bedroom_desk
    offset_m: [0.0, -0.45]
    object_height_m: 0.03
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': study_desk
    offset_m: [-0.1, 0.0]
    object_height_m: 0.1
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': living_room_end_table_1
    offset_m: [-0.15, -0.1]
    object_height_m: 0.03
distractors:
  - object: lamp
    'on': bedroom_bed
    offset_m: [0.05, 0.35]
    object_height_m: 0.45
  - object: vase
    'on': kitchen_counter_1
    offset_m: [-0.1, 0.6]
    object_height_m: 0.3
  - object: tissue box
    'on': living_room_end_table_2
    offset_m: [0.1, -0.15]
    object_height_m: 0.12
