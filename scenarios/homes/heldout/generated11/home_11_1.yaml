# A generated home: python -m scenarios.homes.generate --seed 11
# home 1, sub-seed '11:1:0'; layout: open.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_11_1
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 7.3, y_m: 4.48, yaw_rad: 1.9691}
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
    polygon_m: [[0.0, 0.0], [4.4, 0.0], [4.4, 4.03], [0.0, 4.03]]
  - id: study
    names: [office, study, home office]
    polygon_m: [[0.0, 4.03], [4.4, 4.03], [4.4, 7.2], [0.0, 7.2]]
  - id: guest_room
    names: [second bedroom, spare room, guest room]
    polygon_m: [[4.4, 0.0], [9.25, 0.0], [9.25, 3.68], [4.4, 3.68]]
  - id: living_room
    names: [lounge, living room, sitting room]
    polygon_m: [[4.4, 3.68], [9.25, 3.68], [9.25, 7.2], [4.4, 7.2]]
  - id: kitchen
    names: [kitchen]
    polygon_m: [[9.25, 0.0], [13.05, 0.0], [13.05, 7.2], [9.25, 7.2]]
doors:
  - id: living_room_kitchen_door
    between: [living_room, kitchen]
    wall_x_m: 9.25
    y_from_m: 4.53
    y_to_m: 5.53
  - id: guest_room_living_room_door
    between: [guest_room, living_room]
    wall_y_m: 3.68
    x_from_m: 7.95
    x_to_m: 8.9
  - id: study_living_room_door
    between: [study, living_room]
    wall_x_m: 4.4
    y_from_m: 4.83
    y_to_m: 5.73
  - id: bedroom_guest_room_door
    between: [bedroom, guest_room]
    wall_x_m: 4.4
    y_from_m: 2.1
    y_to_m: 3.0
furniture:
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [1.045, 1.41]
    size_m: [2.05, 1.8]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [0.22, 2.56]
    size_m: [0.4, 0.4]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [0.22, 0.26]
    size_m: [0.4, 0.4]
    front_yaw_rad: 0.0
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [2.64, 3.76]
    size_m: [1.15, 0.5]
    front_yaw_rad: -1.5708
  - id: bedroom_bookshelf
    room: bedroom
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [3.53, 0.195]
    size_m: [0.8, 0.35]
    front_yaw_rad: 1.5708
  - id: study_desk
    room: study
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [0.32, 5.52]
    size_m: [0.6, 1.1]
    front_yaw_rad: 0.0
  - id: study_chair
    room: study
    category: chair
    names: [chair]
    center_m: [0.945, 5.52]
    size_m: [0.45, 0.45]
    front_yaw_rad: 3.1416
  - id: study_bookshelf
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [3.43, 7.03]
    size_m: [1.15, 0.3]
    front_yaw_rad: -1.5708
  - id: study_armchair
    room: study
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [2.32, 4.475]
    size_m: [0.85, 0.85]
    front_yaw_rad: 1.5708
  - id: study_side_table
    room: study
    category: side table
    names: [side table, small table, little table, table]
    center_m: [3.045, 4.275]
    size_m: [0.5, 0.45]
    front_yaw_rad: 1.5708
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [7.63, 1.02]
    size_m: [1.6, 2.0]
    front_yaw_rad: 1.5708
  - id: guest_room_nightstand
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [8.73, 0.245]
    size_m: [0.5, 0.45]
    front_yaw_rad: 1.5708
  - id: guest_room_dresser
    room: guest_room
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [4.92, 0.27]
    size_m: [1.0, 0.5]
    front_yaw_rad: 1.5708
  - id: guest_room_bookshelf
    room: guest_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [6.4, 3.51]
    size_m: [0.8, 0.3]
    front_yaw_rad: -1.5708
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [6.5, 6.73]
    size_m: [2.05, 0.9]
    front_yaw_rad: -1.5708
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [6.5, 5.605]
    size_m: [1.0, 0.55]
    front_yaw_rad: -1.5708
  - id: living_room_end_table
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [7.85, 6.905]
    size_m: [0.55, 0.55]
    front_yaw_rad: -1.5708
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [6.37, 3.9]
    size_m: [1.2, 0.4]
    front_yaw_rad: 1.5708
  - id: living_room_bookshelf
    room: living_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [9.055, 6.63]
    size_m: [0.35, 1.0]
    front_yaw_rad: 3.1416
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [12.68, 2.455]
    size_m: [0.7, 0.75]
    front_yaw_rad: 3.1416
  - id: kitchen_sink
    room: kitchen
    category: sink
    names: [sink, kitchen sink]
    center_m: [12.73, 3.3]
    size_m: [0.6, 0.9]
    front_yaw_rad: 3.1416
  - id: kitchen_counter_1
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [12.73, 4.32]
    size_m: [0.6, 1.1]
    front_yaw_rad: 3.1416
  - id: kitchen_counter_2
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [12.73, 5.615]
    size_m: [0.6, 1.45]
    front_yaw_rad: 3.1416
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [12.73, 6.66]
    size_m: [0.6, 0.6]
    front_yaw_rad: 3.1416
  - id: kitchen_counter_3
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [10.14, 6.88]
    size_m: [1.45, 0.6]
    front_yaw_rad: -1.5708
  - id: kitchen_counter_4
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [11.585, 6.88]
    size_m: [1.4, 0.6]
    front_yaw_rad: -1.5708
  - id: kitchen_island
    room: kitchen
    category: island
    names: [island, kitchen island, counter]
    center_m: [11.0, 3.39]
    size_m: [0.85, 1.65]
    front_yaw_rad: 0.0
scenarios:
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': bedroom_dresser
    offset_m: [-0.1, 0.0]
    object_height_m: 0.1
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': study_desk
    offset_m: [-0.1, -0.1]
    object_height_m: 0.04
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': kitchen_island
    offset_m: [0.1, 0.5]
    object_height_m: 0.03
distractors:
  - object: tissue box
    'on': living_room_coffee_table
    offset_m: [0.1, -0.05]
    object_height_m: 0.12
  - object: plant
    'on': guest_room_nightstand
    offset_m: [-0.15, -0.1]
    object_height_m: 0.35
  - object: candle
    'on': kitchen_counter_2
    offset_m: [0.05, 0.0]
    object_height_m: 0.12
