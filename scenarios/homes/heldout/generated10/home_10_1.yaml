# A generated home: python -m scenarios.homes.generate --seed 10
# home 1, sub-seed '10:1:1'; layout: open.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_10_1
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 9.95, y_m: 5.34, yaw_rad: -2.9431}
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
    polygon_m: [[0.0, 0.0], [4.85, 0.0], [4.85, 3.59], [0.0, 3.59]]
  - id: bedroom
    names: [bedroom, sleeping room]
    polygon_m: [[0.0, 3.59], [4.85, 3.59], [4.85, 8.1], [0.0, 8.1]]
  - id: kitchen
    names: [kitchen, cookhouse]
    polygon_m: [[4.85, 0.0], [9.05, 0.0], [9.05, 4.79], [4.85, 4.79]]
  - id: guest_room
    names: [spare bedroom, guest room]
    polygon_m: [[4.85, 4.79], [9.05, 4.79], [9.05, 8.1], [4.85, 8.1]]
  - id: study
    names: [study, office, den]
    polygon_m: [[9.05, 0.0], [13.8, 0.0], [13.8, 3.24], [9.05, 3.24]]
  - id: dining_room
    names: [dining room, diner, eating area]
    polygon_m: [[9.05, 3.24], [13.8, 3.24], [13.8, 8.1], [9.05, 8.1]]
doors:
  - id: kitchen_guest_room_door
    between: [kitchen, guest_room]
    wall_y_m: 4.79
    x_from_m: 6.75
    x_to_m: 7.65
  - id: kitchen_dining_room_door
    between: [kitchen, dining_room]
    wall_x_m: 9.05
    y_from_m: 3.64
    y_to_m: 4.64
  - id: bedroom_kitchen_door
    between: [bedroom, kitchen]
    wall_x_m: 4.85
    y_from_m: 3.74
    y_to_m: 4.64
  - id: study_dining_room_door
    between: [study, dining_room]
    wall_y_m: 3.24
    x_from_m: 11.45
    x_to_m: 12.45
  - id: living_room_bedroom_door
    between: [living_room, bedroom]
    wall_y_m: 3.59
    x_from_m: 3.1
    x_to_m: 4.05
furniture:
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [2.8, 0.47]
    size_m: [1.85, 0.9]
    front_yaw_rad: 1.5708
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [2.8, 1.62]
    size_m: [1.0, 0.6]
    front_yaw_rad: 1.5708
  - id: living_room_end_table
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [4.0, 0.245]
    size_m: [0.45, 0.45]
    front_yaw_rad: 1.5708
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [1.39, 3.37]
    size_m: [1.2, 0.4]
    front_yaw_rad: -1.5708
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [3.83, 6.7]
    size_m: [2.0, 1.55]
    front_yaw_rad: 3.1416
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [4.63, 7.775]
    size_m: [0.4, 0.5]
    front_yaw_rad: 3.1416
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [4.63, 5.625]
    size_m: [0.4, 0.5]
    front_yaw_rad: 3.1416
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [0.245, 5.28]
    size_m: [0.45, 1.1]
    front_yaw_rad: 0.0
  - id: bedroom_desk
    room: bedroom
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [1.37, 7.78]
    size_m: [1.4, 0.6]
    front_yaw_rad: -1.5708
  - id: bedroom_chair
    room: bedroom
    category: chair
    names: [chair]
    center_m: [1.37, 7.155]
    size_m: [0.45, 0.45]
    front_yaw_rad: 1.5708
  - id: bedroom_bookshelf
    room: bedroom
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [1.13, 3.76]
    size_m: [0.95, 0.3]
    front_yaw_rad: 1.5708
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [5.44, 0.32]
    size_m: [0.6, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_counter_1
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [6.36, 0.32]
    size_m: [1.2, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [7.33, 0.37]
    size_m: [0.7, 0.7]
    front_yaw_rad: 1.5708
  - id: kitchen_counter_2
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [5.17, 2.25]
    size_m: [0.6, 0.9]
    front_yaw_rad: 0.0
  - id: kitchen_island
    room: kitchen
    category: island
    names: [island, kitchen island, counter]
    center_m: [6.98, 2.47]
    size_m: [1.2, 0.8]
    front_yaw_rad: 1.5708
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [5.895, 6.77]
    size_m: [2.05, 0.95]
    front_yaw_rad: 0.0
  - id: guest_room_nightstand_1
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [5.095, 7.495]
    size_m: [0.45, 0.4]
    front_yaw_rad: 0.0
  - id: guest_room_nightstand_2
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [5.095, 6.045]
    size_m: [0.45, 0.4]
    front_yaw_rad: 0.0
  - id: guest_room_desk
    room: guest_room
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [8.705, 6.33]
    size_m: [0.65, 1.2]
    front_yaw_rad: 3.1416
  - id: guest_room_chair
    room: guest_room
    category: chair
    names: [chair]
    center_m: [8.03, 6.33]
    size_m: [0.5, 0.45]
    front_yaw_rad: 0.0
  - id: guest_room_bookshelf
    room: guest_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [8.28, 7.905]
    size_m: [1.1, 0.35]
    front_yaw_rad: -1.5708
  - id: study_desk
    room: study
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [9.37, 1.57]
    size_m: [0.6, 1.1]
    front_yaw_rad: 0.0
  - id: study_chair
    room: study
    category: chair
    names: [chair]
    center_m: [9.995, 1.57]
    size_m: [0.45, 0.5]
    front_yaw_rad: 3.1416
  - id: study_bookshelf_1
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [13.63, 2.46]
    size_m: [0.3, 0.95]
    front_yaw_rad: 3.1416
  - id: study_bookshelf_2
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [13.22, 0.17]
    size_m: [0.8, 0.3]
    front_yaw_rad: 1.5708
  - id: study_armchair
    room: study
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [11.1, 0.445]
    size_m: [0.75, 0.85]
    front_yaw_rad: 1.5708
  - id: study_side_table
    room: study
    category: side table
    names: [side table, small table, little table, table]
    center_m: [11.75, 0.245]
    size_m: [0.45, 0.45]
    front_yaw_rad: 1.5708
  - id: dining_room_dining_table
    room: dining_room
    category: dining table
    names: [dining table, table, kitchen table]
    center_m: [11.43, 5.67]
    size_m: [0.85, 1.55]
    front_yaw_rad: 0.0
  - id: dining_room_chair_1
    room: dining_room
    category: chair
    names: [chair]
    center_m: [10.73, 5.282]
    size_m: [0.45, 0.449]
    front_yaw_rad: 0.0
  - id: dining_room_chair_2
    room: dining_room
    category: chair
    names: [chair]
    center_m: [12.13, 5.282]
    size_m: [0.45, 0.449]
    front_yaw_rad: 3.1416
  - id: dining_room_chair_3
    room: dining_room
    category: chair
    names: [chair]
    center_m: [10.73, 6.058]
    size_m: [0.45, 0.449]
    front_yaw_rad: 0.0
  - id: dining_room_chair_4
    room: dining_room
    category: chair
    names: [chair]
    center_m: [12.13, 6.058]
    size_m: [0.45, 0.449]
    front_yaw_rad: 3.1416
scenarios:
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': bedroom_nightstand_2
    offset_m: [-0.05, -0.05]
    object_height_m: 0.05
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': guest_room_nightstand_2
    offset_m: [-0.15, 0.05]
    object_height_m: 0.03
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': dining_room_dining_table
    offset_m: [0.15, 0.0]
    object_height_m: 0.02
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': study_desk
    offset_m: [-0.2, -0.1]
    object_height_m: 0.1
distractors:
  - object: picture frame
    'on': kitchen_counter_2
    offset_m: [0.1, -0.2]
    object_height_m: 0.2
  - object: plant
    'on': bedroom_desk
    offset_m: [-0.1, 0.2]
    object_height_m: 0.35
  - object: lamp
    'on': living_room_coffee_table
    offset_m: [-0.3, 0.2]
    object_height_m: 0.45
  - object: candle
    'on': kitchen_island
    offset_m: [0.2, -0.25]
    object_height_m: 0.12
