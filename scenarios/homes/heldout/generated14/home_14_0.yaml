# A generated home: python -m scenarios.homes.generate --seed 14
# home 0, sub-seed '14:0:1'; layout: hallway north-south.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_14_0
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 0.6, y_m: 6.5, yaw_rad: 1.1229}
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
    polygon_m: [[0.0, 0.0], [1.9, 0.0], [1.9, 15.2], [0.0, 15.2]]
  - id: bedroom
    names: [bedroom, bed room]
    polygon_m: [[-4.05, 0.0], [0.0, 0.0], [0.0, 3.85], [-4.05, 3.85]]
  - id: dining_room
    names: [dining room, diner, eating area]
    polygon_m: [[-3.8, 3.85], [0.0, 3.85], [0.0, 7.25], [-3.8, 7.25]]
  - id: study
    names: [study, office, den]
    polygon_m: [[1.9, 0.0], [5.6, 0.0], [5.6, 3.35], [1.9, 3.35]]
  - id: guest_room
    names: [second bedroom, spare room, guest room]
    polygon_m: [[-3.6, 7.25], [0.0, 7.25], [0.0, 10.95], [-3.6, 10.95]]
  - id: kitchen
    names: [kitchen]
    polygon_m: [[-4.4, 10.95], [0.0, 10.95], [0.0, 15.2], [-4.4, 15.2]]
doors:
  - id: bedroom_door
    between: [hallway, bedroom]
    wall_x_m: 0.0
    y_from_m: 1.65
    y_to_m: 2.45
  - id: dining_room_door
    between: [hallway, dining_room]
    wall_x_m: 0.0
    y_from_m: 6.1
    y_to_m: 7.1
  - id: study_door
    between: [hallway, study]
    wall_x_m: 1.9
    y_from_m: 2.05
    y_to_m: 2.85
  - id: guest_room_door
    between: [hallway, guest_room]
    wall_x_m: 0.0
    y_from_m: 9.8
    y_to_m: 10.75
  - id: kitchen_door
    between: [hallway, kitchen]
    wall_x_m: 0.0
    y_from_m: 11.6
    y_to_m: 12.6
furniture:
  - id: hallway_bookshelf
    room: hallway
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [0.98, 0.17]
    size_m: [1.2, 0.3]
    front_yaw_rad: 1.5708
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [-2.53, 2.78]
    size_m: [1.6, 2.1]
    front_yaw_rad: -1.5708
  - id: bedroom_nightstand
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-1.455, 3.63]
    size_m: [0.45, 0.4]
    front_yaw_rad: -1.5708
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [-2.02, 0.27]
    size_m: [1.05, 0.5]
    front_yaw_rad: 1.5708
  - id: dining_room_dining_table
    room: dining_room
    category: dining table
    names: [dining table, table, kitchen table]
    center_m: [-2.16, 5.34]
    size_m: [0.85, 1.4]
    front_yaw_rad: 0.0
  - id: dining_room_chair_1
    room: dining_room
    category: chair
    names: [chair]
    center_m: [-2.86, 4.99]
    size_m: [0.45, 0.45]
    front_yaw_rad: 0.0
  - id: dining_room_chair_2
    room: dining_room
    category: chair
    names: [chair]
    center_m: [-1.46, 4.99]
    size_m: [0.45, 0.45]
    front_yaw_rad: 3.1416
  - id: dining_room_chair_3
    room: dining_room
    category: chair
    names: [chair]
    center_m: [-2.86, 5.69]
    size_m: [0.45, 0.45]
    front_yaw_rad: 0.0
  - id: dining_room_chair_4
    room: dining_room
    category: chair
    names: [chair]
    center_m: [-1.46, 5.69]
    size_m: [0.45, 0.45]
    front_yaw_rad: 3.1416
  - id: dining_room_sideboard
    room: dining_room
    category: sideboard
    names: [sideboard, buffet, credenza]
    center_m: [-3.1, 7.005]
    size_m: [1.25, 0.45]
    front_yaw_rad: -1.5708
  - id: study_desk
    room: study
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [5.255, 0.79]
    size_m: [0.65, 1.15]
    front_yaw_rad: 3.1416
  - id: study_chair
    room: study
    category: chair
    names: [chair]
    center_m: [4.58, 0.79]
    size_m: [0.5, 0.45]
    front_yaw_rad: 0.0
  - id: study_bookshelf
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [2.07, 0.85]
    size_m: [0.3, 1.1]
    front_yaw_rad: 0.0
  - id: study_armchair
    room: study
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [4.49, 2.905]
    size_m: [0.85, 0.85]
    front_yaw_rad: -1.5708
  - id: study_side_table
    room: study
    category: side table
    names: [side table, small table, little table, table]
    center_m: [5.215, 3.08]
    size_m: [0.5, 0.5]
    front_yaw_rad: -1.5708
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [-2.58, 9.52]
    size_m: [2.0, 0.95]
    front_yaw_rad: 0.0
  - id: guest_room_nightstand_1
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-3.38, 10.27]
    size_m: [0.4, 0.45]
    front_yaw_rad: 0.0
  - id: guest_room_nightstand_2
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-3.38, 8.77]
    size_m: [0.4, 0.45]
    front_yaw_rad: 0.0
  - id: guest_room_dresser
    room: guest_room
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [-1.54, 7.495]
    size_m: [1.25, 0.45]
    front_yaw_rad: 1.5708
  - id: guest_room_bookshelf
    room: guest_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [-0.195, 8.57]
    size_m: [0.35, 1.1]
    front_yaw_rad: 3.1416
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [-4.055, 11.44]
    size_m: [0.65, 0.75]
    front_yaw_rad: 0.0
  - id: kitchen_counter_1
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [-4.08, 12.285]
    size_m: [0.6, 0.9]
    front_yaw_rad: 0.0
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [-4.08, 13.055]
    size_m: [0.6, 0.6]
    front_yaw_rad: 0.0
  - id: kitchen_counter_2
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [-4.08, 13.825]
    size_m: [0.6, 0.9]
    front_yaw_rad: 0.0
  - id: kitchen_counter_3
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [-3.17, 14.88]
    size_m: [1.0, 0.6]
    front_yaw_rad: -1.5708
  - id: kitchen_island
    room: kitchen
    category: island
    names: [island, kitchen island, counter]
    center_m: [-1.87, 12.84]
    size_m: [0.85, 1.7]
    front_yaw_rad: 0.0
scenarios:
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': kitchen_counter_1
    offset_m: [0.1, -0.35]
    object_height_m: 0.02
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': study_desk
    offset_m: [-0.1, -0.25]
    object_height_m: 0.03
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': dining_room_dining_table
    offset_m: [-0.2, 0.5]
    object_height_m: 0.04
distractors:
  - object: picture frame
    'on': kitchen_island
    offset_m: [-0.3, -0.65]
    object_height_m: 0.2
  - object: lamp
    'on': bedroom_nightstand
    offset_m: [0.0, 0.1]
    object_height_m: 0.45
  - object: plant
    'on': guest_room_nightstand_2
    offset_m: [0.1, -0.1]
    object_height_m: 0.35
