# A generated home: python -m scenarios.homes.generate --seed 1
# home 15, sub-seed '1:15:0'; layout: open.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_1_15
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 8.45, y_m: 1.9, yaw_rad: -1.5703}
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
    polygon_m: [[0.0, 0.0], [3.75, 0.0], [3.75, 3.2], [0.0, 3.2]]
  - id: dining_room
    names: [dining room, dining area]
    polygon_m: [[0.0, 3.2], [3.75, 3.2], [3.75, 7.0], [0.0, 7.0]]
  - id: kitchen
    names: [kitchen, cookhouse]
    polygon_m: [[3.75, 0.0], [7.85, 0.0], [7.85, 7.0], [3.75, 7.0]]
  - id: guest_room
    names: [second bedroom, spare room, guest room]
    polygon_m: [[7.85, 0.0], [11.55, 0.0], [11.55, 2.8], [7.85, 2.8]]
  - id: living_room
    names: [living room, lounge, sitting room]
    polygon_m: [[7.85, 2.8], [11.55, 2.8], [11.55, 7.0], [7.85, 7.0]]
doors:
  - id: dining_room_kitchen_door
    between: [dining_room, kitchen]
    wall_x_m: 3.75
    y_from_m: 4.85
    y_to_m: 5.8
  - id: kitchen_guest_room_door
    between: [kitchen, guest_room]
    wall_x_m: 7.85
    y_from_m: 1.45
    y_to_m: 2.4
  - id: kitchen_living_room_door
    between: [kitchen, living_room]
    wall_x_m: 7.85
    y_from_m: 5.9
    y_to_m: 6.7
  - id: bedroom_dining_room_door
    between: [bedroom, dining_room]
    wall_y_m: 3.2
    x_from_m: 2.7
    x_to_m: 3.55
furniture:
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [1.02, 1.09]
    size_m: [2.0, 1.4]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [0.245, 2.065]
    size_m: [0.45, 0.45]
    front_yaw_rad: 0.0
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [3.48, 1.49]
    size_m: [0.5, 1.1]
    front_yaw_rad: 3.1416
  - id: dining_room_dining_table
    room: dining_room
    category: dining table
    names: [dining table, table, kitchen table]
    center_m: [1.82, 5.09]
    size_m: [0.8, 1.4]
    front_yaw_rad: 0.0
  - id: dining_room_chair_1
    room: dining_room
    category: chair
    names: [chair]
    center_m: [1.145, 4.74]
    size_m: [0.45, 0.5]
    front_yaw_rad: 0.0
  - id: dining_room_chair_2
    room: dining_room
    category: chair
    names: [chair]
    center_m: [2.495, 4.74]
    size_m: [0.45, 0.5]
    front_yaw_rad: 3.1416
  - id: dining_room_chair_3
    room: dining_room
    category: chair
    names: [chair]
    center_m: [1.145, 5.44]
    size_m: [0.45, 0.5]
    front_yaw_rad: 0.0
  - id: dining_room_chair_4
    room: dining_room
    category: chair
    names: [chair]
    center_m: [2.495, 5.44]
    size_m: [0.45, 0.5]
    front_yaw_rad: 3.1416
  - id: dining_room_sideboard
    room: dining_room
    category: sideboard
    names: [sideboard, buffet, credenza]
    center_m: [1.94, 6.73]
    size_m: [1.45, 0.5]
    front_yaw_rad: -1.5708
  - id: dining_room_bookshelf
    room: dining_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [1.39, 3.395]
    size_m: [0.95, 0.35]
    front_yaw_rad: 1.5708
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [5.045, 0.37]
    size_m: [0.8, 0.7]
    front_yaw_rad: 1.5708
  - id: kitchen_counter
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [5.94, 0.32]
    size_m: [0.95, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [6.735, 0.32]
    size_m: [0.6, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_island
    room: kitchen
    category: island
    names: [island, kitchen island, counter]
    center_m: [5.8, 3.5]
    size_m: [0.8, 1.35]
    front_yaw_rad: 0.0
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [10.53, 1.39]
    size_m: [2.0, 1.45]
    front_yaw_rad: 3.1416
  - id: guest_room_nightstand_1
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [11.305, 2.415]
    size_m: [0.45, 0.5]
    front_yaw_rad: 3.1416
  - id: guest_room_nightstand_2
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [11.305, 0.365]
    size_m: [0.45, 0.5]
    front_yaw_rad: 3.1416
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [11.055, 4.72]
    size_m: [0.95, 1.8]
    front_yaw_rad: 3.1416
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [9.93, 4.72]
    size_m: [0.5, 1.05]
    front_yaw_rad: 3.1416
  - id: living_room_end_table_1
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [11.255, 5.895]
    size_m: [0.55, 0.45]
    front_yaw_rad: 3.1416
  - id: living_room_end_table_2
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [11.305, 3.52]
    size_m: [0.45, 0.5]
    front_yaw_rad: 3.1416
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [8.07, 3.8]
    size_m: [0.4, 1.6]
    front_yaw_rad: 0.0
  - id: living_room_armchair
    room: living_room
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [9.3, 6.605]
    size_m: [0.85, 0.75]
    front_yaw_rad: -1.5708
  - id: living_room_side_table
    room: living_room
    category: side table
    names: [side table, small table, little table, table]
    center_m: [10.025, 6.755]
    size_m: [0.5, 0.45]
    front_yaw_rad: -1.5708
  - id: living_room_bookshelf
    room: living_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [9.69, 2.995]
    size_m: [1.1, 0.35]
    front_yaw_rad: 1.5708
scenarios:
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': bedroom_nightstand
    offset_m: [-0.1, -0.05]
    object_height_m: 0.1
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': dining_room_sideboard
    offset_m: [-0.05, 0.0]
    object_height_m: 0.02
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': bedroom_dresser
    offset_m: [-0.1, -0.15]
    object_height_m: 0.04
distractors:
  - object: lamp
    'on': living_room_tv_stand
    offset_m: [-0.05, 0.2]
    object_height_m: 0.45
  - object: bowl
    'on': kitchen_counter
    offset_m: [-0.2, -0.15]
    object_height_m: 0.08
