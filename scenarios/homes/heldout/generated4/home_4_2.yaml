# A generated home: python -m scenarios.homes.generate --seed 4
# home 2, sub-seed '4:2:3'; layout: open.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_4_2
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 0.6, y_m: 5.8, yaw_rad: 1.9537}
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
    names: [bedroom, master bedroom]
    polygon_m: [[0.0, 0.0], [3.75, 0.0], [3.75, 8.2], [0.0, 8.2]]
  - id: guest_room
    names: [guest room, spare bedroom, second bedroom]
    polygon_m: [[3.75, 0.0], [8.4, 0.0], [8.4, 4.08], [3.75, 4.08]]
  - id: living_room
    names: [family room, living room, den]
    polygon_m: [[3.75, 4.08], [8.4, 4.08], [8.4, 8.2], [3.75, 8.2]]
  - id: kitchen
    names: [kitchen, galley]
    polygon_m: [[8.4, 0.0], [13.4, 0.0], [13.4, 3.98], [8.4, 3.98]]
  - id: study
    names: [study, office, den]
    polygon_m: [[8.4, 3.98], [13.4, 3.98], [13.4, 8.2], [8.4, 8.2]]
doors:
  - id: living_room_study_door
    between: [living_room, study]
    wall_x_m: 8.4
    y_from_m: 7.08
    y_to_m: 7.98
  - id: bedroom_guest_room_door
    between: [bedroom, guest_room]
    wall_x_m: 3.75
    y_from_m: 2.7
    y_to_m: 3.6
  - id: guest_room_living_room_door
    between: [guest_room, living_room]
    wall_y_m: 4.08
    x_from_m: 6.25
    x_to_m: 7.05
  - id: kitchen_study_door
    between: [kitchen, study]
    wall_y_m: 3.98
    x_from_m: 9.3
    x_to_m: 10.3
furniture:
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [1.48, 1.07]
    size_m: [1.65, 2.1]
    front_yaw_rad: 1.5708
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [2.605, 0.245]
    size_m: [0.5, 0.45]
    front_yaw_rad: 1.5708
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [0.355, 0.245]
    size_m: [0.5, 0.45]
    front_yaw_rad: 1.5708
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [3.48, 4.86]
    size_m: [0.5, 1.25]
    front_yaw_rad: 3.1416
  - id: bedroom_desk
    room: bedroom
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [2.93, 7.905]
    size_m: [1.35, 0.55]
    front_yaw_rad: -1.5708
  - id: bedroom_chair
    room: bedroom
    category: chair
    names: [chair]
    center_m: [2.93, 7.28]
    size_m: [0.5, 0.5]
    front_yaw_rad: 1.5708
  - id: bedroom_armchair
    room: bedroom
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [0.445, 7.17]
    size_m: [0.85, 0.85]
    front_yaw_rad: 0.0
  - id: bedroom_side_table
    room: bedroom
    category: side table
    names: [side table, small table, little table, table]
    center_m: [0.245, 7.895]
    size_m: [0.45, 0.5]
    front_yaw_rad: 0.0
  - id: bedroom_bookshelf
    room: bedroom
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [0.17, 3.38]
    size_m: [0.3, 1.05]
    front_yaw_rad: 0.0
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [7.38, 1.66]
    size_m: [2.0, 1.8]
    front_yaw_rad: 3.1416
  - id: guest_room_nightstand
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [8.155, 0.46]
    size_m: [0.45, 0.5]
    front_yaw_rad: 3.1416
  - id: guest_room_dresser
    room: guest_room
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [4.79, 0.245]
    size_m: [1.2, 0.45]
    front_yaw_rad: 1.5708
  - id: guest_room_bookshelf
    room: guest_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [8.205, 3.59]
    size_m: [0.35, 0.8]
    front_yaw_rad: 3.1416
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [4.245, 6.13]
    size_m: [0.95, 2.0]
    front_yaw_rad: 0.0
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [5.42, 6.13]
    size_m: [0.6, 1.0]
    front_yaw_rad: 0.0
  - id: living_room_end_table_1
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [3.995, 7.455]
    size_m: [0.45, 0.55]
    front_yaw_rad: 0.0
  - id: living_room_end_table_2
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [3.995, 4.805]
    size_m: [0.45, 0.55]
    front_yaw_rad: 0.0
  - id: living_room_console_table
    room: living_room
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [8.23, 5.65]
    size_m: [0.3, 1.15]
    front_yaw_rad: 3.1416
  - id: kitchen_sink
    room: kitchen
    category: sink
    names: [sink, kitchen sink]
    center_m: [13.08, 0.91]
    size_m: [0.6, 0.9]
    front_yaw_rad: 3.1416
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [13.08, 1.68]
    size_m: [0.6, 0.6]
    front_yaw_rad: 3.1416
  - id: kitchen_counter_1
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [13.08, 2.4]
    size_m: [0.6, 0.8]
    front_yaw_rad: 3.1416
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [13.055, 3.22]
    size_m: [0.65, 0.8]
    front_yaw_rad: 3.1416
  - id: kitchen_counter_2
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [9.29, 0.32]
    size_m: [1.6, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_counter_3
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [10.91, 0.32]
    size_m: [1.6, 0.6]
    front_yaw_rad: 1.5708
  - id: study_desk
    room: study
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [12.18, 4.3]
    size_m: [1.1, 0.6]
    front_yaw_rad: 1.5708
  - id: study_chair
    room: study
    category: chair
    names: [chair]
    center_m: [12.18, 4.925]
    size_m: [0.45, 0.45]
    front_yaw_rad: -1.5708
  - id: study_bookshelf_1
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [8.57, 5.38]
    size_m: [0.3, 0.95]
    front_yaw_rad: 0.0
  - id: study_bookshelf_2
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [10.5, 8.03]
    size_m: [1.1, 0.3]
    front_yaw_rad: -1.5708
  - id: study_armchair
    room: study
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [12.98, 6.69]
    size_m: [0.8, 0.75]
    front_yaw_rad: 3.1416
  - id: study_side_table
    room: study
    category: side table
    names: [side table, small table, little table, table]
    center_m: [13.13, 7.365]
    size_m: [0.5, 0.5]
    front_yaw_rad: 3.1416
scenarios:
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': study_desk
    offset_m: [-0.4, 0.05]
    object_height_m: 0.03
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': study_side_table
    offset_m: [-0.1, -0.05]
    object_height_m: 0.1
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': kitchen_counter_2
    offset_m: [-0.65, 0.05]
    object_height_m: 0.04
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': guest_room_dresser
    offset_m: [-0.1, 0.0]
    object_height_m: 0.03
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': kitchen_counter_3
    offset_m: [-0.25, 0.0]
    object_height_m: 0.03
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': bedroom_bed
    offset_m: [-0.45, 0.1]
    object_height_m: 0.02
distractors:
  - object: tissue box
    'on': living_room_coffee_table
    offset_m: [0.2, -0.05]
    object_height_m: 0.12
  - object: bowl
    'on': living_room_end_table_1
    offset_m: [-0.15, -0.05]
    object_height_m: 0.08
