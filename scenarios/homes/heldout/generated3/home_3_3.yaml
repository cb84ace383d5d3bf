# A generated home: python -m scenarios.homes.generate --seed 3
# home 3, sub-seed '3:3:0'; layout: hallway east-west.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_3_3
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 1.3, y_m: 1.2, yaw_rad: -2.0165}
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
    names: [hall, hallway, passage]
    polygon_m: [[0.0, 0.0], [12.1, 0.0], [12.1, 1.95], [0.0, 1.95]]
  - id: living_room
    names: [living room, lounge, sitting room]
    polygon_m: [[0.0, -4.3], [3.85, -4.3], [3.85, 0.0], [0.0, 0.0]]
  - id: study
    names: [study, library, den]
    polygon_m: [[0.0, 1.95], [3.75, 1.95], [3.75, 4.95], [0.0, 4.95]]
  - id: dining_room
    names: [dining room, diner, eating area]
    polygon_m: [[3.75, 1.95], [8.25, 1.95], [8.25, 6.55], [3.75, 6.55]]
  - id: bedroom
    names: [bedroom, sleeping room]
    polygon_m: [[3.85, -4.45], [8.4, -4.45], [8.4, 0.0], [3.85, 0.0]]
  - id: guest_room
    names: [second bedroom, spare room, guest room]
    polygon_m: [[8.25, 1.95], [12.1, 1.95], [12.1, 5.05], [8.25, 5.05]]
doors:
  - id: living_room_door
    between: [hallway, living_room]
    wall_y_m: 0.0
    x_from_m: 2.55
    x_to_m: 3.35
  - id: study_door
    between: [hallway, study]
    wall_y_m: 1.95
    x_from_m: 2.1
    x_to_m: 2.95
  - id: dining_room_door
    between: [hallway, dining_room]
    wall_y_m: 1.95
    x_from_m: 4.55
    x_to_m: 5.5
  - id: bedroom_door
    between: [hallway, bedroom]
    wall_y_m: 0.0
    x_from_m: 6.55
    x_to_m: 7.5
  - id: guest_room_door
    between: [hallway, guest_room]
    wall_y_m: 1.95
    x_from_m: 10.5
    x_to_m: 11.35
  - id: living_room_bedroom_door
    between: [living_room, bedroom]
    wall_x_m: 3.85
    y_from_m: -2.85
    y_to_m: -1.9
  - id: study_dining_room_door
    between: [study, dining_room]
    wall_x_m: 3.75
    y_from_m: 3.1
    y_to_m: 4.1
furniture:
  - id: hallway_console_table
    room: hallway
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [0.195, 0.62]
    size_m: [0.35, 0.95]
    front_yaw_rad: 0.0
  - id: hallway_bookshelf
    room: hallway
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [11.93, 0.69]
    size_m: [0.3, 1.15]
    front_yaw_rad: 3.1416
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [0.47, -3.01]
    size_m: [0.9, 2.1]
    front_yaw_rad: 0.0
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [1.62, -3.01]
    size_m: [0.6, 0.95]
    front_yaw_rad: 0.0
  - id: living_room_end_table
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [0.295, -1.635]
    size_m: [0.55, 0.55]
    front_yaw_rad: 0.0
  - id: study_desk
    room: study
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [0.345, 3.43]
    size_m: [0.65, 1.1]
    front_yaw_rad: 0.0
  - id: study_chair
    room: study
    category: chair
    names: [chair]
    center_m: [1.02, 3.43]
    size_m: [0.5, 0.45]
    front_yaw_rad: 3.1416
  - id: study_bookshelf
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [2.13, 4.755]
    size_m: [1.2, 0.35]
    front_yaw_rad: -1.5708
  - id: dining_room_dining_table
    room: dining_room
    category: dining table
    names: [dining table, table, kitchen table]
    center_m: [6.03, 4.32]
    size_m: [1.75, 0.9]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_1
    room: dining_room
    category: chair
    names: [chair]
    center_m: [5.447, 3.595]
    size_m: [0.5, 0.45]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_2
    room: dining_room
    category: chair
    names: [chair]
    center_m: [5.447, 5.045]
    size_m: [0.5, 0.45]
    front_yaw_rad: -1.5708
  - id: dining_room_chair_3
    room: dining_room
    category: chair
    names: [chair]
    center_m: [6.03, 3.595]
    size_m: [0.5, 0.45]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_4
    room: dining_room
    category: chair
    names: [chair]
    center_m: [6.03, 5.045]
    size_m: [0.5, 0.45]
    front_yaw_rad: -1.5708
  - id: dining_room_chair_5
    room: dining_room
    category: chair
    names: [chair]
    center_m: [6.613, 3.595]
    size_m: [0.5, 0.45]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_6
    room: dining_room
    category: chair
    names: [chair]
    center_m: [6.613, 5.045]
    size_m: [0.5, 0.45]
    front_yaw_rad: -1.5708
  - id: dining_room_sideboard
    room: dining_room
    category: sideboard
    names: [sideboard, buffet, credenza]
    center_m: [5.44, 6.305]
    size_m: [1.45, 0.45]
    front_yaw_rad: -1.5708
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [6.38, -3.405]
    size_m: [1.8, 2.05]
    front_yaw_rad: 1.5708
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [7.58, -4.205]
    size_m: [0.5, 0.45]
    front_yaw_rad: 1.5708
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [5.18, -4.205]
    size_m: [0.5, 0.45]
    front_yaw_rad: 1.5708
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [8.155, -2.64]
    size_m: [0.45, 1.35]
    front_yaw_rad: 3.1416
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [9.27, 3.91]
    size_m: [2.0, 1.55]
    front_yaw_rad: 0.0
  - id: guest_room_nightstand
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [8.47, 2.835]
    size_m: [0.4, 0.5]
    front_yaw_rad: 0.0
  - id: guest_room_bookshelf
    room: guest_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [11.93, 2.98]
    size_m: [0.3, 1.0]
    front_yaw_rad: 3.1416
scenarios:
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': living_room_end_table
    offset_m: [-0.15, -0.15]
    object_height_m: 0.03
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': guest_room_bed
    offset_m: [0.05, 0.2]
    object_height_m: 0.1
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': guest_room_nightstand
    offset_m: [0.0, 0.05]
    object_height_m: 0.03
distractors:
  - object: picture frame
    'on': bedroom_bed
    offset_m: [-0.05, 0.9]
    object_height_m: 0.2
  - object: candle
    'on': dining_room_dining_table
    offset_m: [-0.65, -0.05]
    object_height_m: 0.12
  - object: plant
    'on': bedroom_nightstand_2
    offset_m: [-0.05, -0.1]
    object_height_m: 0.35
  - object: tissue box
    'on': dining_room_sideboard
    offset_m: [0.1, 0.0]
    object_height_m: 0.12
