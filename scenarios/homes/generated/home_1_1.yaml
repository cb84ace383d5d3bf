# A generated home: python -m scenarios.homes.generate --seed 1
# home 1, sub-seed '1:1:0'; layout: open.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_1_1
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 9.55, y_m: 5.63, yaw_rad: -0.324}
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
    polygon_m: [[0.0, 0.0], [3.2, 0.0], [3.2, 7.95], [0.0, 7.95]]
  - id: guest_room
    names: [spare bedroom, guest room]
    polygon_m: [[3.2, 0.0], [8.15, 0.0], [8.15, 4.58], [3.2, 4.58]]
  - id: bedroom
    names: [bedroom, master bedroom]
    polygon_m: [[3.2, 4.58], [8.15, 4.58], [8.15, 7.95], [3.2, 7.95]]
  - id: dining_room
    names: [dining room, dining area]
    polygon_m: [[8.15, 0.0], [12.850000000000001, 0.0], [12.850000000000001, 3.83], [8.15, 3.83]]
  - id: kitchen
    names: [kitchen, galley]
    polygon_m: [[8.15, 3.83], [12.850000000000001, 3.83], [12.850000000000001, 7.95], [8.15, 7.95]]
doors:
  - id: guest_room_dining_room_door
    between: [guest_room, dining_room]
    wall_x_m: 8.15
    y_from_m: 0.7
    y_to_m: 1.65
  - id: guest_room_bedroom_door
    between: [guest_room, bedroom]
    wall_y_m: 4.58
    x_from_m: 5.75
    x_to_m: 6.55
  - id: dining_room_kitchen_door
    between: [dining_room, kitchen]
    wall_y_m: 3.83
    x_from_m: 11.8
    x_to_m: 12.7
  - id: living_room_bedroom_door
    between: [living_room, bedroom]
    wall_x_m: 3.2
    y_from_m: 5.68
    y_to_m: 6.53
furniture:
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [1.22, 7.455]
    size_m: [2.15, 0.95]
    front_yaw_rad: -1.5708
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [1.22, 6.28]
    size_m: [1.1, 0.6]
    front_yaw_rad: -1.5708
  - id: living_room_end_table
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [2.62, 7.655]
    size_m: [0.55, 0.55]
    front_yaw_rad: -1.5708
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [1.29, 0.22]
    size_m: [1.6, 0.4]
    front_yaw_rad: 1.5708
  - id: living_room_armchair
    room: living_room
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [2.755, 2.8]
    size_m: [0.85, 0.85]
    front_yaw_rad: 3.1416
  - id: living_room_bookshelf
    room: living_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [3.03, 0.89]
    size_m: [0.3, 1.2]
    front_yaw_rad: 3.1416
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [4.83, 1.07]
    size_m: [1.65, 2.1]
    front_yaw_rad: 1.5708
  - id: guest_room_nightstand_1
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [5.93, 0.245]
    size_m: [0.45, 0.45]
    front_yaw_rad: 1.5708
  - id: guest_room_nightstand_2
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [3.73, 0.245]
    size_m: [0.45, 0.45]
    front_yaw_rad: 1.5708
  - id: guest_room_dresser
    room: guest_room
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [3.91, 4.31]
    size_m: [1.15, 0.5]
    front_yaw_rad: -1.5708
  - id: guest_room_desk
    room: guest_room
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [7.855, 3.0]
    size_m: [0.55, 1.1]
    front_yaw_rad: 3.1416
  - id: guest_room_chair
    room: guest_room
    category: chair
    names: [chair]
    center_m: [7.255, 3.0]
    size_m: [0.45, 0.45]
    front_yaw_rad: 0.0
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [5.83, 6.93]
    size_m: [1.65, 2.0]
    front_yaw_rad: -1.5708
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [6.93, 7.73]
    size_m: [0.45, 0.4]
    front_yaw_rad: -1.5708
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [4.73, 7.73]
    size_m: [0.45, 0.4]
    front_yaw_rad: -1.5708
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [7.905, 6.11]
    size_m: [0.45, 1.4]
    front_yaw_rad: 3.1416
  - id: dining_room_dining_table
    room: dining_room
    category: dining table
    names: [dining table, table, kitchen table]
    center_m: [10.5, 1.92]
    size_m: [1.5, 0.8]
    front_yaw_rad: 0.0
  - id: dining_room_chair_1
    room: dining_room
    category: chair
    names: [chair]
    center_m: [10.125, 1.245]
    size_m: [0.5, 0.45]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_2
    room: dining_room
    category: chair
    names: [chair]
    center_m: [10.125, 2.595]
    size_m: [0.5, 0.45]
    front_yaw_rad: -1.5708
  - id: dining_room_chair_3
    room: dining_room
    category: chair
    names: [chair]
    center_m: [10.875, 1.245]
    size_m: [0.5, 0.45]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_4
    room: dining_room
    category: chair
    names: [chair]
    center_m: [10.875, 2.595]
    size_m: [0.5, 0.45]
    front_yaw_rad: -1.5708
  - id: dining_room_sideboard
    room: dining_room
    category: sideboard
    names: [sideboard, buffet, credenza]
    center_m: [12.58, 0.71]
    size_m: [0.5, 1.25]
    front_yaw_rad: 3.1416
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [10.735, 7.63]
    size_m: [0.6, 0.6]
    front_yaw_rad: -1.5708
  - id: kitchen_counter_1
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [11.48, 7.63]
    size_m: [0.85, 0.6]
    front_yaw_rad: -1.5708
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [12.325, 7.605]
    size_m: [0.8, 0.65]
    front_yaw_rad: -1.5708
  - id: kitchen_counter_2
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [8.47, 4.925]
    size_m: [0.6, 1.0]
    front_yaw_rad: 0.0
  - id: kitchen_counter_3
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [8.47, 6.22]
    size_m: [0.6, 1.55]
    front_yaw_rad: 0.0
scenarios:
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': dining_room_dining_table
    offset_m: [-0.35, 0.1]
    object_height_m: 0.04
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': guest_room_nightstand_1
    offset_m: [-0.1, 0.1]
    object_height_m: 0.03
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': guest_room_dresser
    offset_m: [0.2, 0.1]
    object_height_m: 0.03
distractors:
  - object: tissue box
    'on': kitchen_counter_1
    offset_m: [-0.2, 0.15]
    object_height_m: 0.12
  - object: plant
    'on': living_room_end_table
    offset_m: [-0.1, 0.0]
    object_height_m: 0.35
  - object: vase
    'on': kitchen_counter_2
    offset_m: [0.15, 0.0]
    object_height_m: 0.3
  - object: lamp
    'on': kitchen_counter_3
    offset_m: [0.0, 0.0]
    object_height_m: 0.45
