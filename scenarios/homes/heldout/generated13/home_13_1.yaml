# A generated home: python -m scenarios.homes.generate --seed 13
# home 1, sub-seed '13:1:1'; layout: hallway east-west.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_13_1
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 3.3, y_m: 5.1, yaw_rad: 1.2399}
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
    polygon_m: [[0.0, 0.0], [12.65, 0.0], [12.65, 1.8], [0.0, 1.8]]
  - id: living_room
    names: [living room, lounge, sitting room]
    polygon_m: [[0.0, -4.1], [5.25, -4.1], [5.25, 0.0], [0.0, 0.0]]
  - id: dining_room
    names: [dining room, dining area]
    polygon_m: [[0.0, 1.8], [3.75, 1.8], [3.75, 6.3999999999999995], [0.0, 6.3999999999999995]]
  - id: kitchen
    names: [kitchen, galley]
    polygon_m: [[5.25, -2.85], [8.85, -2.85], [8.85, 0.0], [5.25, 0.0]]
  - id: study
    names: [study, office, den]
    polygon_m: [[8.85, -3.4], [12.649999999999999, -3.4], [12.649999999999999, 0.0], [8.85, 0.0]]
doors:
  - id: living_room_door
    between: [hallway, living_room]
    wall_y_m: 0.0
    x_from_m: 1.9
    x_to_m: 2.85
  - id: dining_room_door
    between: [hallway, dining_room]
    wall_y_m: 1.8
    x_from_m: 0.45
    x_to_m: 1.35
  - id: kitchen_door
    between: [hallway, kitchen]
    wall_y_m: 0.0
    x_from_m: 6.85
    x_to_m: 7.85
  - id: study_door
    between: [hallway, study]
    wall_y_m: 0.0
    x_from_m: 9.15
    x_to_m: 10.15
  - id: living_room_kitchen_door
    between: [living_room, kitchen]
    wall_x_m: 5.25
    y_from_m: -1.1
    y_to_m: -0.3
furniture:
  - id: hallway_console_table
    room: hallway
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [2.67, 1.605]
    size_m: [1.15, 0.35]
    front_yaw_rad: -1.5708
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [4.755, -2.89]
    size_m: [0.95, 2.1]
    front_yaw_rad: 3.1416
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [3.63, -2.89]
    size_m: [0.5, 1.05]
    front_yaw_rad: 3.1416
  - id: living_room_armchair
    room: living_room
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [0.445, -2.78]
    size_m: [0.85, 0.75]
    front_yaw_rad: 0.0
  - id: living_room_side_table
    room: living_room
    category: side table
    names: [side table, small table, little table, table]
    center_m: [0.245, -2.105]
    size_m: [0.45, 0.5]
    front_yaw_rad: 0.0
  - id: living_room_bookshelf
    room: living_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [1.14, -3.93]
    size_m: [0.95, 0.3]
    front_yaw_rad: 1.5708
  - id: dining_room_dining_table
    room: dining_room
    category: dining table
    names: [dining table, table, kitchen table]
    center_m: [1.88, 4.1]
    size_m: [0.9, 1.4]
    front_yaw_rad: 0.0
  - id: dining_room_chair_1
    room: dining_room
    category: chair
    names: [chair]
    center_m: [1.13, 3.75]
    size_m: [0.5, 0.45]
    front_yaw_rad: 0.0
  - id: dining_room_chair_2
    room: dining_room
    category: chair
    names: [chair]
    center_m: [2.63, 3.75]
    size_m: [0.5, 0.45]
    front_yaw_rad: 3.1416
  - id: dining_room_chair_3
    room: dining_room
    category: chair
    names: [chair]
    center_m: [1.13, 4.45]
    size_m: [0.5, 0.45]
    front_yaw_rad: 0.0
  - id: dining_room_chair_4
    room: dining_room
    category: chair
    names: [chair]
    center_m: [2.63, 4.45]
    size_m: [0.5, 0.45]
    front_yaw_rad: 3.1416
  - id: dining_room_chair_5
    room: dining_room
    category: chair
    names: [chair]
    center_m: [1.88, 3.1]
    size_m: [0.45, 0.5]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_6
    room: dining_room
    category: chair
    names: [chair]
    center_m: [1.88, 5.1]
    size_m: [0.45, 0.5]
    front_yaw_rad: -1.5708
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [6.02, -2.505]
    size_m: [0.8, 0.65]
    front_yaw_rad: 1.5708
  - id: kitchen_counter_1
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [6.84, -2.53]
    size_m: [0.8, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_counter_2
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [7.71, -2.53]
    size_m: [0.9, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [8.48, -2.53]
    size_m: [0.6, 0.6]
    front_yaw_rad: 1.5708
  - id: study_desk
    room: study
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [9.145, -2.12]
    size_m: [0.55, 1.35]
    front_yaw_rad: 0.0
  - id: study_chair
    room: study
    category: chair
    names: [chair]
    center_m: [9.77, -2.12]
    size_m: [0.5, 0.45]
    front_yaw_rad: 3.1416
  - id: study_bookshelf_1
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [12.455, -2.22]
    size_m: [0.35, 0.9]
    front_yaw_rad: 3.1416
  - id: study_bookshelf_2
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [12.455, -0.67]
    size_m: [0.35, 0.85]
    front_yaw_rad: 3.1416
scenarios:
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': living_room_coffee_table
    offset_m: [-0.15, -0.3]
    object_height_m: 0.02
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': living_room_side_table
    offset_m: [0.0, 0.1]
    object_height_m: 0.05
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': kitchen_counter_1
    offset_m: [0.25, 0.0]
    object_height_m: 0.04
distractors:
  - object: lamp
    'on': hallway_console_table
    offset_m: [0.3, 0.0]
    object_height_m: 0.45
  - object: picture frame
    'on': kitchen_counter_2
    offset_m: [0.3, 0.05]
    object_height_m: 0.2
