# A generated home: python -m scenarios.homes.generate --seed 1
# home 10, sub-seed '1:10:0'; layout: hallway north-south.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_1_10
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 2.45, y_m: 1.7, yaw_rad: 1.7711}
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
    polygon_m: [[0.0, 0.0], [1.95, 0.0], [1.95, 8.6], [0.0, 8.6]]
  - id: living_room
    names: [lounge, living room, sitting room]
    polygon_m: [[-3.6, 0.0], [0.0, 0.0], [0.0, 3.65], [-3.6, 3.65]]
  - id: study
    names: [office, study, home office]
    polygon_m: [[-3.25, 3.65], [0.0, 3.65], [0.0, 6.55], [-3.25, 6.55]]
  - id: dining_room
    names: [dining room, dining area]
    polygon_m: [[1.95, 0.0], [6.25, 0.0], [6.25, 4.15], [1.95, 4.15]]
  - id: kitchen
    names: [kitchen, galley]
    polygon_m: [[1.95, 4.15], [5.85, 4.15], [5.85, 8.600000000000001], [1.95, 8.600000000000001]]
doors:
  - id: living_room_door
    between: [hallway, living_room]
    wall_x_m: 0.0
    y_from_m: 1.1
    y_to_m: 1.9
  - id: study_door
    between: [hallway, study]
    wall_x_m: 0.0
    y_from_m: 5.1
    y_to_m: 6.0
  - id: dining_room_door
    between: [hallway, dining_room]
    wall_x_m: 1.95
    y_from_m: 1.25
    y_to_m: 2.25
  - id: kitchen_door
    between: [hallway, kitchen]
    wall_x_m: 1.95
    y_from_m: 5.35
    y_to_m: 6.35
furniture:
  - id: hallway_console_table
    room: hallway
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [1.09, 0.17]
    size_m: [1.2, 0.3]
    front_yaw_rad: 1.5708
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [-3.13, 2.5]
    size_m: [0.9, 2.1]
    front_yaw_rad: 0.0
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [-1.98, 2.5]
    size_m: [0.6, 1.0]
    front_yaw_rad: 0.0
  - id: living_room_end_table
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [-3.305, 1.15]
    size_m: [0.55, 0.5]
    front_yaw_rad: 0.0
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [-0.99, 0.22]
    size_m: [1.5, 0.4]
    front_yaw_rad: 1.5708
  - id: living_room_armchair
    room: living_room
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [-0.68, 3.205]
    size_m: [0.75, 0.85]
    front_yaw_rad: -1.5708
  - id: study_desk
    room: study
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [-2.1, 3.995]
    size_m: [1.2, 0.65]
    front_yaw_rad: 1.5708
  - id: study_chair
    room: study
    category: chair
    names: [chair]
    center_m: [-2.1, 4.67]
    size_m: [0.5, 0.5]
    front_yaw_rad: -1.5708
  - id: study_bookshelf
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [-2.7, 6.355]
    size_m: [1.0, 0.35]
    front_yaw_rad: -1.5708
  - id: dining_room_dining_table
    room: dining_room
    category: dining table
    names: [dining table, table, kitchen table]
    center_m: [4.1, 2.08]
    size_m: [0.9, 1.8]
    front_yaw_rad: 0.0
  - id: dining_room_chair_1
    room: dining_room
    category: chair
    names: [chair]
    center_m: [3.375, 1.48]
    size_m: [0.45, 0.45]
    front_yaw_rad: 0.0
  - id: dining_room_chair_2
    room: dining_room
    category: chair
    names: [chair]
    center_m: [4.825, 1.48]
    size_m: [0.45, 0.45]
    front_yaw_rad: 3.1416
  - id: dining_room_chair_3
    room: dining_room
    category: chair
    names: [chair]
    center_m: [3.375, 2.08]
    size_m: [0.45, 0.45]
    front_yaw_rad: 0.0
  - id: dining_room_chair_4
    room: dining_room
    category: chair
    names: [chair]
    center_m: [4.825, 2.08]
    size_m: [0.45, 0.45]
    front_yaw_rad: 3.1416
  - id: dining_room_chair_5
    room: dining_room
    category: chair
    names: [chair]
    center_m: [3.375, 2.68]
    size_m: [0.45, 0.45]
    front_yaw_rad: 0.0
  - id: dining_room_chair_6
    room: dining_room
    category: chair
    names: [chair]
    center_m: [4.825, 2.68]
    size_m: [0.45, 0.45]
    front_yaw_rad: 3.1416
  - id: dining_room_sideboard
    room: dining_room
    category: sideboard
    names: [sideboard, buffet, credenza]
    center_m: [5.98, 1.46]
    size_m: [0.5, 1.45]
    front_yaw_rad: 3.1416
  - id: dining_room_bookshelf
    room: dining_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [6.08, 3.38]
    size_m: [0.3, 1.0]
    front_yaw_rad: 3.1416
  - id: kitchen_counter
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [3.08, 4.47]
    size_m: [1.6, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [4.2, 4.47]
    size_m: [0.6, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [4.87, 4.495]
    size_m: [0.7, 0.65]
    front_yaw_rad: 1.5708
  - id: kitchen_island
    room: kitchen
    category: island
    names: [island, kitchen island, counter]
    center_m: [3.9, 6.38]
    size_m: [1.7, 0.8]
    front_yaw_rad: 1.5707963267948966
scenarios:
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': kitchen_counter
    offset_m: [-0.3, 0.1]
    object_height_m: 0.05
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': study_desk
    offset_m: [0.45, 0.0]
    object_height_m: 0.1
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': dining_room_dining_table
    offset_m: [0.25, 0.35]
    object_height_m: 0.03
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': living_room_coffee_table
    offset_m: [-0.2, 0.1]
    object_height_m: 0.04
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': living_room_tv_stand
    offset_m: [0.35, 0.0]
    object_height_m: 0.02
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': dining_room_sideboard
    offset_m: [0.1, -0.15]
    object_height_m: 0.04
distractors:
  - object: vase
    'on': hallway_console_table
    offset_m: [0.2, -0.05]
    object_height_m: 0.3
  - object: tissue box
    'on': living_room_end_table
    offset_m: [-0.2, 0.15]
    object_height_m: 0.12
