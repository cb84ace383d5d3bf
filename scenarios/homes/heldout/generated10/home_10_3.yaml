# A generated home: python -m scenarios.homes.generate --seed 10
# home 3, sub-seed '10:3:0'; layout: open.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_10_3
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 6.25, y_m: 1.1, yaw_rad: 3.0207}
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
    names: [living room, lounge, sitting room]
    polygon_m: [[0.0, 0.0], [4.45, 0.0], [4.45, 3.62], [0.0, 3.62]]
  - id: study
    names: [office, study, home office]
    polygon_m: [[0.0, 3.62], [4.45, 3.62], [4.45, 8.3], [0.0, 8.3]]
  - id: kitchen
    names: [kitchen, galley]
    polygon_m: [[4.45, 0.0], [7.95, 0.0], [7.95, 8.3], [4.45, 8.3]]
doors:
  - id: living_room_kitchen_door
    between: [living_room, kitchen]
    wall_x_m: 4.45
    y_from_m: 2.65
    y_to_m: 3.45
  - id: study_kitchen_door
    between: [study, kitchen]
    wall_x_m: 4.45
    y_from_m: 4.52
    y_to_m: 5.32
furniture:
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [0.47, 2.5]
    size_m: [0.9, 2.15]
    front_yaw_rad: 0.0
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [1.62, 2.5]
    size_m: [0.6, 1.1]
    front_yaw_rad: 0.0
  - id: living_room_end_table
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [0.295, 1.1]
    size_m: [0.55, 0.55]
    front_yaw_rad: 0.0
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [4.205, 1.05]
    size_m: [0.45, 1.6]
    front_yaw_rad: 3.1416
  - id: living_room_bookshelf
    room: living_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [2.79, 0.17]
    size_m: [0.85, 0.3]
    front_yaw_rad: 1.5708
  - id: study_desk
    room: study
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [4.13, 7.58]
    size_m: [0.6, 1.15]
    front_yaw_rad: 3.1416
  - id: study_chair
    room: study
    category: chair
    names: [chair]
    center_m: [3.505, 7.58]
    size_m: [0.45, 0.45]
    front_yaw_rad: 0.0
  - id: study_bookshelf
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [0.67, 8.13]
    size_m: [1.2, 0.3]
    front_yaw_rad: -1.5708
  - id: study_armchair
    room: study
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [2.47, 4.065]
    size_m: [0.8, 0.85]
    front_yaw_rad: 1.5708
  - id: study_side_table
    room: study
    category: side table
    names: [side table, small table, little table, table]
    center_m: [3.145, 3.89]
    size_m: [0.45, 0.5]
    front_yaw_rad: 1.5708
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [7.63, 2.915]
    size_m: [0.6, 0.6]
    front_yaw_rad: 3.1416
  - id: kitchen_counter_1
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [7.63, 3.66]
    size_m: [0.6, 0.85]
    front_yaw_rad: 3.1416
  - id: kitchen_counter_2
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [7.63, 4.555]
    size_m: [0.6, 0.9]
    front_yaw_rad: 3.1416
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [7.605, 5.375]
    size_m: [0.65, 0.7]
    front_yaw_rad: 3.1416
  - id: kitchen_table
    room: kitchen
    category: table
    names: [table, kitchen table, small table]
    center_m: [5.92, 7.88]
    size_m: [0.85, 0.8]
    front_yaw_rad: -1.5708
  - id: kitchen_chair_1
    room: kitchen
    category: chair
    names: [chair]
    center_m: [6.62, 7.88]
    size_m: [0.45, 0.45]
    front_yaw_rad: 3.1416
  - id: kitchen_chair_2
    room: kitchen
    category: chair
    names: [chair]
    center_m: [5.22, 7.88]
    size_m: [0.45, 0.45]
    front_yaw_rad: 0.0
scenarios:
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': kitchen_counter_1
    offset_m: [-0.15, -0.1]
    object_height_m: 0.1
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': kitchen_table
    offset_m: [0.15, -0.15]
    object_height_m: 0.03
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': living_room_coffee_table
    offset_m: [0.0, -0.45]
    object_height_m: 0.03
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': study_side_table
    offset_m: [0.15, -0.1]
    object_height_m: 0.05
distractors:
  - object: vase
    'on': study_desk
    offset_m: [0.2, -0.1]
    object_height_m: 0.3
  - object: plant
    'on': kitchen_counter_2
    offset_m: [0.05, 0.25]
    object_height_m: 0.35
  - object: tissue box
    'on': living_room_end_table
    offset_m: [0.0, -0.15]
    object_height_m: 0.12
  - object: picture frame
    'on': living_room_tv_stand
    offset_m: [0.0, 0.2]
    object_height_m: 0.2
