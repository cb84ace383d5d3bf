# A generated home: python -m scenarios.homes.generate --seed 18
# home 3, sub-seed '18:3:0'; layout: open.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_18_3
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 4.0, y_m: 7.21, yaw_rad: 0.2043}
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
    polygon_m: [[0.0, 0.0], [4.6, 0.0], [4.6, 4.71], [0.0, 4.71]]
  - id: dining_room
    names: [dining room, diner, eating area]
    polygon_m: [[0.0, 4.71], [4.6, 4.71], [4.6, 8.15], [0.0, 8.15]]
doors:
  - id: living_room_dining_room_door
    between: [living_room, dining_room]
    wall_y_m: 4.71
    x_from_m: 0.45
    x_to_m: 1.4
furniture:
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [1.79, 0.495]
    size_m: [1.8, 0.95]
    front_yaw_rad: 1.5708
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [1.79, 1.645]
    size_m: [0.9, 0.55]
    front_yaw_rad: 1.5708
  - id: living_room_end_table
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [0.615, 0.27]
    size_m: [0.45, 0.5]
    front_yaw_rad: 1.5708
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [3.67, 4.49]
    size_m: [1.45, 0.4]
    front_yaw_rad: -1.5708
  - id: living_room_armchair
    room: living_room
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [4.18, 1.28]
    size_m: [0.8, 0.85]
    front_yaw_rad: 3.1416
  - id: living_room_side_table
    room: living_room
    category: side table
    names: [side table, small table, little table, table]
    center_m: [4.33, 2.005]
    size_m: [0.5, 0.5]
    front_yaw_rad: 3.1416
  - id: living_room_bookshelf
    room: living_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [0.195, 2.07]
    size_m: [0.35, 1.0]
    front_yaw_rad: 0.0
  - id: dining_room_dining_table
    room: dining_room
    category: dining table
    names: [dining table, table, kitchen table]
    center_m: [2.55, 6.45]
    size_m: [0.9, 1.4]
    front_yaw_rad: 0.0
  - id: dining_room_chair_1
    room: dining_room
    category: chair
    names: [chair]
    center_m: [1.8, 6.1]
    size_m: [0.5, 0.5]
    front_yaw_rad: 0.0
  - id: dining_room_chair_2
    room: dining_room
    category: chair
    names: [chair]
    center_m: [3.3, 6.1]
    size_m: [0.5, 0.5]
    front_yaw_rad: 3.1416
  - id: dining_room_chair_3
    room: dining_room
    category: chair
    names: [chair]
    center_m: [1.8, 6.8]
    size_m: [0.5, 0.5]
    front_yaw_rad: 0.0
  - id: dining_room_chair_4
    room: dining_room
    category: chair
    names: [chair]
    center_m: [3.3, 6.8]
    size_m: [0.5, 0.5]
    front_yaw_rad: 3.1416
  - id: dining_room_sideboard
    room: dining_room
    category: sideboard
    names: [sideboard, buffet, credenza]
    center_m: [0.27, 7.25]
    size_m: [0.5, 1.5]
    front_yaw_rad: 0.0
scenarios:
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': living_room_end_table
    offset_m: [0.05, 0.15]
    object_height_m: 0.02
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': living_room_tv_stand
    offset_m: [-0.2, 0.1]
    object_height_m: 0.03
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': living_room_coffee_table
    offset_m: [-0.3, -0.15]
    object_height_m: 0.04
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': dining_room_sideboard
    offset_m: [0.1, 0.05]
    object_height_m: 0.05
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': dining_room_dining_table
    offset_m: [0.3, 0.6]
    object_height_m: 0.04
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': living_room_side_table
    offset_m: [0.0, 0.0]
    object_height_m: 0.1
distractors: []
