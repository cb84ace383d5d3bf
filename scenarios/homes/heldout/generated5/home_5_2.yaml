# A generated home: python -m scenarios.homes.generate --seed 5
# home 2, sub-seed '5:2:1'; layout: hallway east-west.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_5_2
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 14.0, y_m: -2.5, yaw_rad: 2.7501}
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
    polygon_m: [[0.0, 0.0], [15.95, 0.0], [15.95, 1.95], [0.0, 1.95]]
  - id: bedroom
    names: [bedroom, bed room]
    polygon_m: [[0.0, -3.75], [3.3, -3.75], [3.3, 0.0], [0.0, 0.0]]
  - id: kitchen
    names: [kitchen, galley]
    polygon_m: [[3.3, -4.3], [7.3, -4.3], [7.3, 0.0], [3.3, 0.0]]
  - id: dining_room
    names: [dining room, dining area]
    polygon_m: [[7.3, -4.35], [10.9, -4.35], [10.9, 0.0], [7.3, 0.0]]
  - id: living_room
    names: [living room, lounge, sitting room]
    polygon_m: [[10.9, -4.9], [15.95, -4.9], [15.95, 0.0], [10.9, 0.0]]
  - id: guest_room
    names: [second bedroom, spare room, guest room]
    polygon_m: [[0.0, 1.95], [3.25, 1.95], [3.25, 5.35], [0.0, 5.35]]
doors:
  - id: bedroom_door
    between: [hallway, bedroom]
    wall_y_m: 0.0
    x_from_m: 1.5
    x_to_m: 2.35
  - id: kitchen_door
    between: [hallway, kitchen]
    wall_y_m: 0.0
    x_from_m: 5.4
    x_to_m: 6.2
  - id: dining_room_door
    between: [hallway, dining_room]
    wall_y_m: 0.0
    x_from_m: 8.0
    x_to_m: 9.0
  - id: living_room_door
    between: [hallway, living_room]
    wall_y_m: 0.0
    x_from_m: 13.65
    x_to_m: 14.45
  - id: guest_room_door
    between: [hallway, guest_room]
    wall_y_m: 1.95
    x_from_m: 2.2
    x_to_m: 3.0
  - id: bedroom_kitchen_door
    between: [bedroom, kitchen]
    wall_x_m: 3.3
    y_from_m: -1.05
    y_to_m: -0.25
furniture:
  - id: hallway_console_table
    room: hallway
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [5.89, 1.78]
    size_m: [1.1, 0.3]
    front_yaw_rad: -1.5708
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [1.87, -2.73]
    size_m: [1.5, 2.0]
    front_yaw_rad: 1.5708
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [2.87, -3.53]
    size_m: [0.4, 0.4]
    front_yaw_rad: 1.5708
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [0.87, -3.53]
    size_m: [0.4, 0.4]
    front_yaw_rad: 1.5708
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [0.27, -1.69]
    size_m: [0.5, 1.05]
    front_yaw_rad: 0.0
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [4.07, -3.955]
    size_m: [0.8, 0.65]
    front_yaw_rad: 1.5708
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [4.79, -3.98]
    size_m: [0.6, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_counter_1
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [5.76, -3.98]
    size_m: [1.3, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_counter_2
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [3.62, -3.19]
    size_m: [0.6, 0.8]
    front_yaw_rad: 0.0
  - id: kitchen_island
    room: kitchen
    category: island
    names: [island, kitchen island, counter]
    center_m: [5.3, -2.15]
    size_m: [0.8, 1.2]
    front_yaw_rad: 0.0
  - id: dining_room_dining_table
    room: dining_room
    category: dining table
    names: [dining table, table, kitchen table]
    center_m: [9.1, -2.17]
    size_m: [0.9, 1.5]
    front_yaw_rad: 0.0
  - id: dining_room_chair_1
    room: dining_room
    category: chair
    names: [chair]
    center_m: [8.375, -2.545]
    size_m: [0.45, 0.5]
    front_yaw_rad: 0.0
  - id: dining_room_chair_2
    room: dining_room
    category: chair
    names: [chair]
    center_m: [9.825, -2.545]
    size_m: [0.45, 0.5]
    front_yaw_rad: 3.1416
  - id: dining_room_chair_3
    room: dining_room
    category: chair
    names: [chair]
    center_m: [8.375, -1.795]
    size_m: [0.45, 0.5]
    front_yaw_rad: 0.0
  - id: dining_room_chair_4
    room: dining_room
    category: chair
    names: [chair]
    center_m: [9.825, -1.795]
    size_m: [0.45, 0.5]
    front_yaw_rad: 3.1416
  - id: dining_room_sideboard
    room: dining_room
    category: sideboard
    names: [sideboard, buffet, credenza]
    center_m: [9.17, -4.08]
    size_m: [1.55, 0.5]
    front_yaw_rad: 1.5708
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [11.395, -3.25]
    size_m: [0.95, 2.0]
    front_yaw_rad: 0.0
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [12.545, -3.25]
    size_m: [0.55, 0.95]
    front_yaw_rad: 0.0
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [15.705, -2.4]
    size_m: [0.45, 1.2]
    front_yaw_rad: 3.1416
  - id: living_room_armchair
    room: living_room
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [14.04, -4.48]
    size_m: [0.85, 0.8]
    front_yaw_rad: 1.5708
  - id: living_room_side_table
    room: living_room
    category: side table
    names: [side table, small table, little table, table]
    center_m: [14.765, -4.655]
    size_m: [0.5, 0.45]
    front_yaw_rad: 1.5708
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [1.23, 4.305]
    size_m: [0.95, 2.05]
    front_yaw_rad: -1.5708
  - id: guest_room_nightstand_1
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [1.955, 5.105]
    size_m: [0.4, 0.45]
    front_yaw_rad: -1.5708
  - id: guest_room_nightstand_2
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [0.505, 5.105]
    size_m: [0.4, 0.45]
    front_yaw_rad: -1.5708
scenarios:
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': hallway_console_table
    offset_m: [0.45, 0.05]
    object_height_m: 0.1
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': dining_room_dining_table
    offset_m: [-0.1, -0.4]
    object_height_m: 0.04
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': guest_room_nightstand_1
    offset_m: [0.0, -0.1]
    object_height_m: 0.03
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': bedroom_bed
    offset_m: [0.15, -0.2]
    object_height_m: 0.03
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': bedroom_nightstand_1
    offset_m: [-0.1, -0.05]
    object_height_m: 0.02
distractors:
  - object: picture frame
    'on': bedroom_nightstand_2
    offset_m: [-0.1, 0.0]
    object_height_m: 0.2
  - object: lamp
    'on': living_room_side_table
    offset_m: [0.0, 0.0]
    object_height_m: 0.45
