# A generated home: python -m scenarios.homes.generate --seed 10
# home 2, sub-seed '10:2:0'; layout: hallway north-south.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_10_2
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 0.5, y_m: 11.1, yaw_rad: 1.0822}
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
    polygon_m: [[0.0, 0.0], [1.55, 0.0], [1.55, 12.6], [0.0, 12.6]]
  - id: living_room
    names: [lounge, living room, sitting room]
    polygon_m: [[-3.8, 0.0], [0.0, 0.0], [0.0, 4.55], [-3.8, 4.55]]
  - id: guest_room
    names: [second bedroom, spare room, guest room]
    polygon_m: [[1.55, 0.0], [5.15, 0.0], [5.15, 4.0], [1.55, 4.0]]
  - id: dining_room
    names: [dining room, diner, eating area]
    polygon_m: [[-4.5, 4.55], [0.0, 4.55], [0.0, 8.05], [-4.5, 8.05]]
  - id: bedroom
    names: [bedroom, bed room]
    polygon_m: [[1.55, 4.0], [5.95, 4.0], [5.95, 7.9], [1.55, 7.9]]
  - id: kitchen
    names: [kitchen, galley]
    polygon_m: [[-4.7, 8.05], [0.0, 8.05], [0.0, 12.600000000000001], [-4.7, 12.600000000000001]]
doors:
  - id: living_room_door
    between: [hallway, living_room]
    wall_x_m: 0.0
    y_from_m: 1.25
    y_to_m: 2.05
  - id: guest_room_door
    between: [hallway, guest_room]
    wall_x_m: 1.55
    y_from_m: 0.65
    y_to_m: 1.55
  - id: dining_room_door
    between: [hallway, dining_room]
    wall_x_m: 0.0
    y_from_m: 5.05
    y_to_m: 5.85
  - id: bedroom_door
    between: [hallway, bedroom]
    wall_x_m: 1.55
    y_from_m: 5.85
    y_to_m: 6.8
  - id: kitchen_door
    between: [hallway, kitchen]
    wall_x_m: 0.0
    y_from_m: 10.1
    y_to_m: 11.05
furniture:
  - id: hallway_console_table
    room: hallway
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [0.195, 7.68]
    size_m: [0.35, 1.2]
    front_yaw_rad: 0.0
  - id: hallway_bookshelf
    room: hallway
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [0.64, 12.405]
    size_m: [0.85, 0.35]
    front_yaw_rad: -1.5708
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [-3.305, 2.67]
    size_m: [0.95, 1.8]
    front_yaw_rad: 0.0
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [-2.205, 2.67]
    size_m: [0.45, 1.2]
    front_yaw_rad: 0.0
  - id: living_room_end_table
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [-3.53, 3.895]
    size_m: [0.5, 0.55]
    front_yaw_rad: 0.0
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [-0.22, 3.41]
    size_m: [0.4, 1.35]
    front_yaw_rad: 3.1416
  - id: living_room_armchair
    room: living_room
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [-3.34, 0.42]
    size_m: [0.75, 0.8]
    front_yaw_rad: 1.5708
  - id: living_room_side_table
    room: living_room
    category: side table
    names: [side table, small table, little table, table]
    center_m: [-2.69, 0.245]
    size_m: [0.45, 0.45]
    front_yaw_rad: 1.5708
  - id: living_room_bookshelf
    room: living_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [-1.96, 4.355]
    size_m: [1.15, 0.35]
    front_yaw_rad: -1.5708
  - id: living_room_console_table
    room: living_room
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [-0.66, 0.195]
    size_m: [1.15, 0.35]
    front_yaw_rad: 1.5708
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [4.13, 1.14]
    size_m: [2.0, 0.95]
    front_yaw_rad: 3.1416
  - id: guest_room_nightstand_1
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [4.93, 1.915]
    size_m: [0.4, 0.5]
    front_yaw_rad: 3.1416
  - id: guest_room_nightstand_2
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [4.93, 0.365]
    size_m: [0.4, 0.5]
    front_yaw_rad: 3.1416
  - id: guest_room_dresser
    room: guest_room
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [2.83, 3.73]
    size_m: [1.25, 0.5]
    front_yaw_rad: -1.5708
  - id: guest_room_bookshelf
    room: guest_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [4.63, 3.83]
    size_m: [0.8, 0.3]
    front_yaw_rad: -1.5708
  - id: dining_room_dining_table
    room: dining_room
    category: dining table
    names: [dining table, table, kitchen table]
    center_m: [-2.25, 6.3]
    size_m: [1.5, 0.9]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_1
    room: dining_room
    category: chair
    names: [chair]
    center_m: [-2.625, 5.575]
    size_m: [0.45, 0.45]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_2
    room: dining_room
    category: chair
    names: [chair]
    center_m: [-2.625, 7.025]
    size_m: [0.45, 0.45]
    front_yaw_rad: -1.5708
  - id: dining_room_chair_3
    room: dining_room
    category: chair
    names: [chair]
    center_m: [-1.875, 5.575]
    size_m: [0.45, 0.45]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_4
    room: dining_room
    category: chair
    names: [chair]
    center_m: [-1.875, 7.025]
    size_m: [0.45, 0.45]
    front_yaw_rad: -1.5708
  - id: dining_room_chair_5
    room: dining_room
    category: chair
    names: [chair]
    center_m: [-3.275, 6.3]
    size_m: [0.45, 0.45]
    front_yaw_rad: 0.0
  - id: dining_room_chair_6
    room: dining_room
    category: chair
    names: [chair]
    center_m: [-1.225, 6.3]
    size_m: [0.45, 0.45]
    front_yaw_rad: 3.1416
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [4.905, 5.63]
    size_m: [2.05, 1.55]
    front_yaw_rad: 3.1416
  - id: bedroom_nightstand
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [5.73, 4.555]
    size_m: [0.4, 0.5]
    front_yaw_rad: 3.1416
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [2.79, 4.27]
    size_m: [1.0, 0.5]
    front_yaw_rad: 1.5708
  - id: bedroom_armchair
    room: bedroom
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [3.49, 7.505]
    size_m: [0.75, 0.75]
    front_yaw_rad: -1.5708
  - id: bedroom_side_table
    room: bedroom
    category: side table
    names: [side table, small table, little table, table]
    center_m: [4.14, 7.655]
    size_m: [0.45, 0.45]
    front_yaw_rad: -1.5708
  - id: kitchen_counter_1
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [-4.205, 12.28]
    size_m: [0.9, 0.6]
    front_yaw_rad: -1.5708
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [-3.435, 12.28]
    size_m: [0.6, 0.6]
    front_yaw_rad: -1.5708
  - id: kitchen_counter_2
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [-2.49, 12.28]
    size_m: [1.25, 0.6]
    front_yaw_rad: -1.5708
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [-1.495, 12.255]
    size_m: [0.7, 0.65]
    front_yaw_rad: -1.5708
  - id: kitchen_island
    room: kitchen
    category: island
    names: [island, kitchen island, counter]
    center_m: [-2.28, 10.29]
    size_m: [0.8, 1.45]
    front_yaw_rad: 0.0
scenarios:
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': guest_room_nightstand_2
    offset_m: [0.05, 0.15]
    object_height_m: 0.03
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': bedroom_side_table
    offset_m: [0.1, -0.05]
    object_height_m: 0.02
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': bedroom_nightstand
    offset_m: [0.1, 0.1]
    object_height_m: 0.04
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': living_room_end_table
    offset_m: [0.15, -0.1]
    object_height_m: 0.1
distractors:
  - object: lamp
    'on': kitchen_island
    offset_m: [-0.05, 0.05]
    object_height_m: 0.45
  - object: vase
    'on': living_room_side_table
    offset_m: [-0.15, 0.1]
    object_height_m: 0.3
  - object: picture frame
    'on': kitchen_counter_1
    offset_m: [-0.1, -0.2]
    object_height_m: 0.2
  - object: tissue box
    'on': hallway_console_table
    offset_m: [-0.05, -0.2]
    object_height_m: 0.12
