# A generated home: python -m scenarios.homes.generate --seed 10
# home 0, sub-seed '10:0:0'; layout: hallway east-west.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_10_0
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 10.1, y_m: 1.3, yaw_rad: 0.0531}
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
    polygon_m: [[0.0, 0.0], [19.0, 0.0], [19.0, 2.0], [0.0, 2.0]]
  - id: bedroom
    names: [bedroom, bed room]
    polygon_m: [[0.0, -3.25], [3.3, -3.25], [3.3, 0.0], [0.0, 0.0]]
  - id: guest_room
    names: [guest room, spare bedroom, second bedroom]
    polygon_m: [[3.3, -4.0], [6.55, -4.0], [6.55, 0.0], [3.3, 0.0]]
  - id: living_room
    names: [lounge, living room, sitting room]
    polygon_m: [[6.55, -4.75], [10.55, -4.75], [10.55, 0.0], [6.55, 0.0]]
  - id: kitchen
    names: [kitchen, cookhouse]
    polygon_m: [[10.55, -4.15], [14.9, -4.15], [14.9, 0.0], [10.55, 0.0]]
  - id: dining_room
    names: [dining room, diner, eating area]
    polygon_m: [[14.9, -4.5], [19.0, -4.5], [19.0, 0.0], [14.9, 0.0]]
doors:
  - id: bedroom_door
    between: [hallway, bedroom]
    wall_y_m: 0.0
    x_from_m: 2.2
    x_to_m: 3.15
  - id: guest_room_door
    between: [hallway, guest_room]
    wall_y_m: 0.0
    x_from_m: 5.35
    x_to_m: 6.15
  - id: living_room_door
    between: [hallway, living_room]
    wall_y_m: 0.0
    x_from_m: 8.5
    x_to_m: 9.4
  - id: kitchen_door
    between: [hallway, kitchen]
    wall_y_m: 0.0
    x_from_m: 13.15
    x_to_m: 14.15
  - id: dining_room_door
    between: [hallway, dining_room]
    wall_y_m: 0.0
    x_from_m: 17.4
    x_to_m: 18.2
  - id: guest_room_living_room_door
    between: [guest_room, living_room]
    wall_x_m: 6.55
    y_from_m: -2.05
    y_to_m: -1.25
furniture:
  - id: hallway_console_table
    room: hallway
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [0.195, 1.19]
    size_m: [0.35, 1.2]
    front_yaw_rad: 0.0
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [1.02, -1.78]
    size_m: [2.0, 1.55]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [0.22, -0.73]
    size_m: [0.4, 0.45]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [0.22, -2.83]
    size_m: [0.4, 0.45]
    front_yaw_rad: 0.0
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [3.03, -2.18]
    size_m: [0.5, 1.05]
    front_yaw_rad: 3.1416
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [4.32, -2.61]
    size_m: [2.0, 0.9]
    front_yaw_rad: 0.0
  - id: guest_room_nightstand
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [3.545, -1.885]
    size_m: [0.45, 0.45]
    front_yaw_rad: 0.0
  - id: guest_room_armchair
    room: guest_room
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [4.14, -0.395]
    size_m: [0.85, 0.75]
    front_yaw_rad: -1.5708
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [8.92, -4.28]
    size_m: [1.95, 0.9]
    front_yaw_rad: 1.5708
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [8.92, -3.13]
    size_m: [1.0, 0.6]
    front_yaw_rad: 1.5708
  - id: living_room_end_table_1
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [10.17, -4.48]
    size_m: [0.45, 0.5]
    front_yaw_rad: 1.5708
  - id: living_room_end_table_2
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [7.67, -4.48]
    size_m: [0.45, 0.5]
    front_yaw_rad: 1.5708
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [10.33, -0.8]
    size_m: [0.4, 1.4]
    front_yaw_rad: 3.1416
  - id: living_room_bookshelf
    room: living_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [10.355, -2.75]
    size_m: [0.35, 1.05]
    front_yaw_rad: 3.1416
  - id: kitchen_counter_1
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [11.45, -3.83]
    size_m: [0.85, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_counter_2
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [12.595, -3.83]
    size_m: [1.4, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [13.615, -3.83]
    size_m: [0.6, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [14.335, -3.805]
    size_m: [0.8, 0.65]
    front_yaw_rad: 1.5708
  - id: kitchen_counter_3
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [10.87, -1.315]
    size_m: [0.6, 0.85]
    front_yaw_rad: 0.0
  - id: kitchen_counter_4
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [10.87, -0.445]
    size_m: [0.6, 0.85]
    front_yaw_rad: 0.0
  - id: kitchen_island
    room: kitchen
    category: island
    names: [island, kitchen island, counter]
    center_m: [12.52, -1.7]
    size_m: [0.8, 1.6]
    front_yaw_rad: 0.0
  - id: dining_room_dining_table
    room: dining_room
    category: dining table
    names: [dining table, table, kitchen table]
    center_m: [17.09, -2.34]
    size_m: [1.5, 0.85]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_1
    room: dining_room
    category: chair
    names: [chair]
    center_m: [16.715, -3.04]
    size_m: [0.5, 0.45]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_2
    room: dining_room
    category: chair
    names: [chair]
    center_m: [16.715, -1.64]
    size_m: [0.5, 0.45]
    front_yaw_rad: -1.5708
  - id: dining_room_chair_3
    room: dining_room
    category: chair
    names: [chair]
    center_m: [17.465, -3.04]
    size_m: [0.5, 0.45]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_4
    room: dining_room
    category: chair
    names: [chair]
    center_m: [17.465, -1.64]
    size_m: [0.5, 0.45]
    front_yaw_rad: -1.5708
  - id: dining_room_sideboard
    room: dining_room
    category: sideboard
    names: [sideboard, buffet, credenza]
    center_m: [18.73, -1.64]
    size_m: [0.5, 1.3]
    front_yaw_rad: 3.1416
scenarios:
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': living_room_tv_stand
    offset_m: [0.0, 0.0]
    object_height_m: 0.05
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': living_room_end_table_1
    offset_m: [0.05, 0.15]
    object_height_m: 0.04
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': bedroom_dresser
    offset_m: [0.0, 0.4]
    object_height_m: 0.04
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': kitchen_counter_2
    offset_m: [0.3, -0.05]
    object_height_m: 0.02
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': dining_room_dining_table
    offset_m: [0.1, 0.0]
    object_height_m: 0.03
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': hallway_console_table
    offset_m: [0.05, -0.15]
    object_height_m: 0.03
distractors:
  - object: lamp
    'on': living_room_coffee_table
    offset_m: [0.35, 0.0]
    object_height_m: 0.45
  - object: plant
    'on': guest_room_bed
    offset_m: [-0.85, 0.35]
    object_height_m: 0.35
