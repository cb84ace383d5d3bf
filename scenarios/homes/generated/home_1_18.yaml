# A generated home: python -m scenarios.homes.generate --seed 1
# home 18, sub-seed '1:18:0'; layout: hallway east-west.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_1_18
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 1.2, y_m: 1.2, yaw_rad: -2.3921}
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
    polygon_m: [[0.0, 0.0], [4.8, 0.0], [4.8, 1.75], [0.0, 1.75]]
  - id: living_room
    names: [family room, living room, den]
    polygon_m: [[0.0, -4.05], [4.8, -4.05], [4.8, 0.0], [0.0, 0.0]]
  - id: dining_room
    names: [dining room, dining area]
    polygon_m: [[0.0, 1.75], [3.7, 1.75], [3.7, 5.15], [0.0, 5.15]]
doors:
  - id: living_room_door
    between: [hallway, living_room]
    wall_y_m: 0.0
    x_from_m: 3.1
    x_to_m: 4.1
  - id: dining_room_door
    between: [hallway, dining_room]
    wall_y_m: 1.75
    x_from_m: 1.15
    x_to_m: 2.05
furniture:
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [0.495, -1.97]
    size_m: [0.95, 2.0]
    front_yaw_rad: 0.0
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [1.645, -1.97]
    size_m: [0.55, 1.05]
    front_yaw_rad: 0.0
  - id: living_room_end_table
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [0.245, -0.695]
    size_m: [0.45, 0.45]
    front_yaw_rad: 0.0
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [4.555, -2.62]
    size_m: [0.45, 1.55]
    front_yaw_rad: 3.1416
  - id: living_room_armchair
    room: living_room
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [2.29, -3.63]
    size_m: [0.85, 0.8]
    front_yaw_rad: 1.5708
  - id: living_room_side_table
    room: living_room
    category: side table
    names: [side table, small table, little table, table]
    center_m: [2.99, -3.78]
    size_m: [0.45, 0.5]
    front_yaw_rad: 1.5708
  - id: living_room_console_table
    room: living_room
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [1.78, -0.195]
    size_m: [1.15, 0.35]
    front_yaw_rad: -1.5708
  - id: dining_room_dining_table
    room: dining_room
    category: dining table
    names: [dining table, table, kitchen table]
    center_m: [1.85, 3.45]
    size_m: [0.9, 1.4]
    front_yaw_rad: 0.0
  - id: dining_room_chair_1
    room: dining_room
    category: chair
    names: [chair]
    center_m: [1.125, 3.1]
    size_m: [0.45, 0.45]
    front_yaw_rad: 0.0
  - id: dining_room_chair_2
    room: dining_room
    category: chair
    names: [chair]
    center_m: [2.575, 3.1]
    size_m: [0.45, 0.45]
    front_yaw_rad: 3.1416
  - id: dining_room_chair_3
    room: dining_room
    category: chair
    names: [chair]
    center_m: [1.125, 3.8]
    size_m: [0.45, 0.45]
    front_yaw_rad: 0.0
  - id: dining_room_chair_4
    room: dining_room
    category: chair
    names: [chair]
    center_m: [2.575, 3.8]
    size_m: [0.45, 0.45]
    front_yaw_rad: 3.1416
  - id: dining_room_bookshelf
    room: dining_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [2.98, 4.955]
    size_m: [1.15, 0.35]
    front_yaw_rad: -1.5708
scenarios:
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': living_room_end_table
    offset_m: [-0.1, -0.15]
    object_height_m: 0.02
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': dining_room_dining_table
    offset_m: [0.25, -0.15]
    object_height_m: 0.03
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': living_room_coffee_table
    offset_m: [0.0, -0.1]
    object_height_m: 0.03
distractors:
  - object: tissue box
    'on': living_room_tv_stand
    offset_m: [0.05, 0.3]
    object_height_m: 0.12
  - object: vase
    'on': living_room_console_table
    offset_m: [-0.15, -0.1]
    object_height_m: 0.3
  - object: plant
    'on': living_room_side_table
    offset_m: [-0.05, 0.15]
    object_height_m: 0.35
