# A generated home: python -m scenarios.homes.generate --seed 8
# home 3, sub-seed '8:3:2'; layout: open.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_8_3
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 3.0, y_m: 3.6, yaw_rad: -2.0912}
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
    names: [family room, living room, den]
    polygon_m: [[0.0, 0.0], [3.85, 0.0], [3.85, 4.22], [0.0, 4.22]]
  - id: dining_room
    names: [dining room, dining area]
    polygon_m: [[0.0, 4.22], [3.85, 4.22], [3.85, 8.3], [0.0, 8.3]]
doors:
  - id: living_room_dining_room_door
    between: [living_room, dining_room]
    wall_y_m: 4.22
    x_from_m: 2.0
    x_to_m: 2.95
furniture:
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [1.97, 0.495]
    size_m: [2.2, 0.95]
    front_yaw_rad: 1.5708
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [1.97, 1.645]
    size_m: [1.05, 0.55]
    front_yaw_rad: 1.5708
  - id: living_room_end_table_1
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [3.395, 0.27]
    size_m: [0.55, 0.5]
    front_yaw_rad: 1.5708
  - id: living_room_end_table_2
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [0.595, 0.295]
    size_m: [0.45, 0.55]
    front_yaw_rad: 1.5708
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [0.74, 4.0]
    size_m: [1.25, 0.4]
    front_yaw_rad: -1.5708
  - id: living_room_console_table
    room: living_room
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [0.17, 1.95]
    size_m: [0.3, 1.15]
    front_yaw_rad: 0.0
  - id: dining_room_dining_table
    room: dining_room
    category: dining table
    names: [dining table, table, kitchen table]
    center_m: [2.13, 6.53]
    size_m: [1.4, 0.8]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_1
    room: dining_room
    category: chair
    names: [chair]
    center_m: [1.78, 5.855]
    size_m: [0.5, 0.45]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_2
    room: dining_room
    category: chair
    names: [chair]
    center_m: [1.78, 7.205]
    size_m: [0.5, 0.45]
    front_yaw_rad: -1.5708
  - id: dining_room_chair_3
    room: dining_room
    category: chair
    names: [chair]
    center_m: [2.48, 5.855]
    size_m: [0.5, 0.45]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_4
    room: dining_room
    category: chair
    names: [chair]
    center_m: [2.48, 7.205]
    size_m: [0.5, 0.45]
    front_yaw_rad: -1.5708
  - id: dining_room_sideboard
    room: dining_room
    category: sideboard
    names: [sideboard, buffet, credenza]
    center_m: [0.245, 5.2]
    size_m: [0.45, 1.55]
    front_yaw_rad: 0.0
scenarios:
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': living_room_tv_stand
    offset_m: [0.45, 0.1]
    object_height_m: 0.04
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': living_room_console_table
    offset_m: [0.05, -0.45]
    object_height_m: 0.1
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': dining_room_sideboard
    offset_m: [-0.05, -0.65]
    object_height_m: 0.04
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': living_room_end_table_1
    offset_m: [0.0, 0.1]
    object_height_m: 0.03
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': living_room_coffee_table
    offset_m: [0.35, -0.1]
    object_height_m: 0.02
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': living_room_end_table_2
    offset_m: [0.15, -0.05]
    object_height_m: 0.05
distractors:
  - object: picture frame
    'on': dining_room_dining_table
    offset_m: [-0.35, 0.2]
    object_height_m: 0.2
