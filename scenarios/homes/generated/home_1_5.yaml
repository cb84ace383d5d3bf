# A generated home: python -m scenarios.homes.generate --seed 1
# home 5, sub-seed '1:5:0'; layout: hallway east-west.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_1_5
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 1.2, y_m: 1.2, yaw_rad: 2.7501}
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
    polygon_m: [[0.0, 0.0], [7.55, 0.0], [7.55, 1.95], [0.0, 1.95]]
  - id: living_room
    names: [living room, lounge, sitting room]
    polygon_m: [[0.0, -4.3], [3.8, -4.3], [3.8, 0.0], [0.0, 0.0]]
  - id: kitchen
    names: [kitchen, galley]
    polygon_m: [[3.8, -4.4], [7.55, -4.4], [7.55, 0.0], [3.8, 0.0]]
doors:
  - id: living_room_door
    between: [hallway, living_room]
    wall_y_m: 0.0
    x_from_m: 0.15
    x_to_m: 1.1
  - id: kitchen_door
    between: [hallway, kitchen]
    wall_y_m: 0.0
    x_from_m: 4.35
    x_to_m: 5.15
furniture:
  - id: hallway_bookshelf
    room: hallway
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [7.355, 0.98]
    size_m: [0.35, 1.1]
    front_yaw_rad: 3.1416
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [1.99, -3.855]
    size_m: [1.85, 0.85]
    front_yaw_rad: 1.5708
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [1.99, -2.73]
    size_m: [1.05, 0.6]
    front_yaw_rad: 1.5708
  - id: living_room_end_table
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [3.19, -4.005]
    size_m: [0.45, 0.55]
    front_yaw_rad: 1.5708
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [2.69, -0.245]
    size_m: [1.2, 0.45]
    front_yaw_rad: -1.5708
  - id: living_room_armchair
    room: living_room
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [0.42, -2.01]
    size_m: [0.8, 0.8]
    front_yaw_rad: 0.0
  - id: living_room_bookshelf
    room: living_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [3.605, -1.77]
    size_m: [0.35, 0.95]
    front_yaw_rad: 3.1416
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [4.745, -4.03]
    size_m: [0.7, 0.7]
    front_yaw_rad: 1.5708
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [5.415, -4.08]
    size_m: [0.6, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_counter
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [6.41, -4.08]
    size_m: [1.35, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_island
    room: kitchen
    category: island
    names: [island, kitchen island, counter]
    center_m: [5.69, -1.85]
    size_m: [0.85, 1.65]
    front_yaw_rad: 0.0
scenarios:
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': kitchen_counter
    offset_m: [-0.35, -0.1]
    object_height_m: 0.03
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': living_room_end_table
    offset_m: [0.05, -0.1]
    object_height_m: 0.1
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': living_room_coffee_table
    offset_m: [0.05, -0.2]
    object_height_m: 0.04
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': kitchen_island
    offset_m: [0.35, -0.55]
    object_height_m: 0.03
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': living_room_tv_stand
    offset_m: [-0.5, 0.1]
    object_height_m: 0.02
distractors: []
