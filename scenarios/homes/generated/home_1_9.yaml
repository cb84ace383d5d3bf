# A generated home: python -m scenarios.homes.generate --seed 1
# home 9, sub-seed '1:9:1'; layout: hallway north-south.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_1_9
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 1.0, y_m: 7.7, yaw_rad: -1.8417}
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
    polygon_m: [[0.0, 0.0], [1.65, 0.0], [1.65, 16.05], [0.0, 16.05]]
  - id: living_room
    names: [sitting room, living room, lounge]
    polygon_m: [[-5.35, 0.0], [0.0, 0.0], [0.0, 5.4], [-5.35, 5.4]]
  - id: bedroom
    names: [bedroom, master bedroom]
    polygon_m: [[-3.6, 5.4], [0.0, 5.4], [0.0, 8.600000000000001], [-3.6, 8.600000000000001]]
  - id: kitchen
    names: [kitchen]
    polygon_m: [[-3.25, 8.6], [0.0, 8.6], [0.0, 12.35], [-3.25, 12.35]]
  - id: study
    names: [study, office, den]
    polygon_m: [[-3.6, 12.35], [0.0, 12.35], [0.0, 16.05], [-3.6, 16.05]]
doors:
  - id: living_room_door
    between: [hallway, living_room]
    wall_x_m: 0.0
    y_from_m: 1.8
    y_to_m: 2.65
  - id: bedroom_door
    between: [hallway, bedroom]
    wall_x_m: 0.0
    y_from_m: 6.65
    y_to_m: 7.5
  - id: kitchen_door
    between: [hallway, kitchen]
    wall_x_m: 0.0
    y_from_m: 8.8
    y_to_m: 9.7
  - id: study_door
    between: [hallway, study]
    wall_x_m: 0.0
    y_from_m: 14.15
    y_to_m: 15.05
  - id: living_room_bedroom_door
    between: [living_room, bedroom]
    wall_y_m: 5.4
    x_from_m: -1.35
    x_to_m: -0.35
  - id: bedroom_kitchen_door
    between: [bedroom, kitchen]
    wall_y_m: 8.6
    x_from_m: -1.25
    x_to_m: -0.45
furniture:
  - id: hallway_console_table
    room: hallway
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [1.455, 10.78]
    size_m: [0.35, 1.05]
    front_yaw_rad: 3.1416
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [-4.88, 3.85]
    size_m: [0.9, 2.15]
    front_yaw_rad: 0.0
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [-3.73, 3.85]
    size_m: [0.6, 1.2]
    front_yaw_rad: 0.0
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [-2.3, 0.245]
    size_m: [1.55, 0.45]
    front_yaw_rad: 1.5708
  - id: living_room_armchair
    room: living_room
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [-4.905, 0.43]
    size_m: [0.85, 0.8]
    front_yaw_rad: 0.0
  - id: living_room_side_table
    room: living_room
    category: side table
    names: [side table, small table, little table, table]
    center_m: [-5.08, 1.13]
    size_m: [0.5, 0.5]
    front_yaw_rad: 0.0
  - id: living_room_bookshelf
    room: living_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [-2.5, 5.205]
    size_m: [0.95, 0.35]
    front_yaw_rad: -1.5708
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [-2.555, 6.92]
    size_m: [2.05, 1.5]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-3.355, 7.97]
    size_m: [0.45, 0.5]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-3.355, 5.87]
    size_m: [0.45, 0.5]
    front_yaw_rad: 0.0
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [-2.93, 8.955]
    size_m: [0.6, 0.6]
    front_yaw_rad: 0.0
  - id: kitchen_sink
    room: kitchen
    category: sink
    names: [sink, kitchen sink]
    center_m: [-2.93, 9.7]
    size_m: [0.6, 0.85]
    front_yaw_rad: 0.0
  - id: kitchen_counter
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [-2.93, 10.545]
    size_m: [0.6, 0.8]
    front_yaw_rad: 0.0
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [-2.88, 11.365]
    size_m: [0.7, 0.8]
    front_yaw_rad: 0.0
  - id: study_desk
    room: study
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [-2.49, 12.645]
    size_m: [1.3, 0.55]
    front_yaw_rad: 1.5708
  - id: study_chair
    room: study
    category: chair
    names: [chair]
    center_m: [-2.49, 13.245]
    size_m: [0.5, 0.45]
    front_yaw_rad: -1.5708
  - id: study_bookshelf_1
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [-3.405, 14.96]
    size_m: [0.35, 0.9]
    front_yaw_rad: 0.0
  - id: study_bookshelf_2
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [-1.64, 15.855]
    size_m: [1.05, 0.35]
    front_yaw_rad: -1.5708
scenarios:
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': living_room_coffee_table
    offset_m: [0.1, -0.4]
    object_height_m: 0.04
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': bedroom_bed
    offset_m: [0.8, 0.1]
    object_height_m: 0.04
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': bedroom_nightstand_1
    offset_m: [-0.1, -0.05]
    object_height_m: 0.03
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': study_desk
    offset_m: [-0.3, -0.2]
    object_height_m: 0.03
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': bedroom_nightstand_2
    offset_m: [0.0, -0.15]
    object_height_m: 0.1
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': hallway_console_table
    offset_m: [0.0, 0.3]
    object_height_m: 0.05
distractors:
  - object: vase
    'on': kitchen_counter
    offset_m: [0.2, 0.1]
    object_height_m: 0.3
  - object: lamp
    'on': living_room_tv_stand
    offset_m: [-0.5, 0.0]
    object_height_m: 0.45
  - object: tissue box
    'on': living_room_side_table
    offset_m: [0.05, -0.15]
    object_height_m: 0.12
