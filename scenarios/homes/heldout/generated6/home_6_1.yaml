# A generated home: python -m scenarios.homes.generate --seed 6
# home 1, sub-seed '6:1:0'; layout: open.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_6_1
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 2.9, y_m: 5.19, yaw_rad: -1.4842}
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
    names: [lounge, living room, sitting room]
    polygon_m: [[0.0, 0.0], [3.6, 0.0], [3.6, 4.49], [0.0, 4.49]]
  - id: dining_room
    names: [dining room, dining area]
    polygon_m: [[0.0, 4.49], [3.6, 4.49], [3.6, 7.85], [0.0, 7.85]]
doors:
  - id: living_room_dining_room_door
    between: [living_room, dining_room]
    wall_y_m: 4.49
    x_from_m: 2.35
    x_to_m: 3.35
furniture:
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [0.99, 0.47]
    size_m: [1.8, 0.9]
    front_yaw_rad: 1.5708
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [0.99, 1.62]
    size_m: [0.9, 0.6]
    front_yaw_rad: 1.5708
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [0.93, 4.245]
    size_m: [1.35, 0.45]
    front_yaw_rad: -1.5708
  - id: living_room_armchair
    room: living_room
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [3.155, 1.72]
    size_m: [0.85, 0.75]
    front_yaw_rad: 3.1416
  - id: living_room_side_table
    room: living_room
    category: side table
    names: [side table, small table, little table, table]
    center_m: [3.355, 2.37]
    size_m: [0.45, 0.45]
    front_yaw_rad: 3.1416
  - id: dining_room_dining_table
    room: dining_room
    category: dining table
    names: [dining table, table, kitchen table]
    center_m: [1.48, 6.15]
    size_m: [1.45, 0.9]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_1
    room: dining_room
    category: chair
    names: [chair]
    center_m: [1.117, 5.425]
    size_m: [0.451, 0.45]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_2
    room: dining_room
    category: chair
    names: [chair]
    center_m: [1.117, 6.875]
    size_m: [0.451, 0.45]
    front_yaw_rad: -1.5708
  - id: dining_room_chair_3
    room: dining_room
    category: chair
    names: [chair]
    center_m: [1.842, 5.425]
    size_m: [0.45, 0.45]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_4
    room: dining_room
    category: chair
    names: [chair]
    center_m: [1.842, 6.875]
    size_m: [0.45, 0.45]
    front_yaw_rad: -1.5708
  - id: dining_room_sideboard
    room: dining_room
    category: sideboard
    names: [sideboard, buffet, credenza]
    center_m: [3.33, 6.93]
    size_m: [0.5, 1.25]
    front_yaw_rad: 3.1416
scenarios:
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': living_room_tv_stand
    offset_m: [-0.45, -0.1]
    object_height_m: 0.04
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': dining_room_dining_table
    offset_m: [-0.1, -0.05]
    object_height_m: 0.03
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': living_room_side_table
    offset_m: [-0.05, 0.1]
    object_height_m: 0.03
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': living_room_coffee_table
    offset_m: [0.25, 0.0]
    object_height_m: 0.02
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': dining_room_sideboard
    offset_m: [-0.1, 0.4]
    object_height_m: 0.1
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': living_room_tv_stand
    offset_m: [-0.5, -0.05]
    object_height_m: 0.05
distractors: []
