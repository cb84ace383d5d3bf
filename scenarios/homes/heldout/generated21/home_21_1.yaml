# A generated home: python -m scenarios.homes.generate --seed 21
# home 1, sub-seed '21:1:0'; layout: hallway east-west.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_21_1
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 1.8, y_m: 1.0, yaw_rad: 0.7161}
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
    polygon_m: [[0.0, 0.0], [4.55, 0.0], [4.55, 1.65], [0.0, 1.65]]
  - id: living_room
    names: [family room, living room, den]
    polygon_m: [[0.0, -4.15], [4.55, -4.15], [4.55, 0.0], [0.0, 0.0]]
doors:
  - id: living_room_door
    between: [hallway, living_room]
    wall_y_m: 0.0
    x_from_m: 1.4
    x_to_m: 2.25
furniture:
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [2.05, -3.705]
    size_m: [2.05, 0.85]
    front_yaw_rad: 1.5708
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [2.05, -2.605]
    size_m: [0.95, 0.55]
    front_yaw_rad: 1.5708
  - id: living_room_end_table
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [3.375, -3.905]
    size_m: [0.5, 0.45]
    front_yaw_rad: 1.5708
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [3.72, -0.245]
    size_m: [1.3, 0.45]
    front_yaw_rad: -1.5708
  - id: living_room_armchair
    room: living_room
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [0.395, -2.07]
    size_m: [0.75, 0.85]
    front_yaw_rad: 0.0
  - id: living_room_side_table
    room: living_room
    category: side table
    names: [side table, small table, little table, table]
    center_m: [0.245, -1.345]
    size_m: [0.45, 0.5]
    front_yaw_rad: 0.0
  - id: living_room_bookshelf
    room: living_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [0.195, -3.57]
    size_m: [0.35, 0.85]
    front_yaw_rad: 0.0
scenarios:
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': living_room_tv_stand
    offset_m: [0.2, 0.05]
    object_height_m: 0.03
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': living_room_end_table
    offset_m: [0.15, 0.05]
    object_height_m: 0.05
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': living_room_side_table
    offset_m: [0.0, 0.1]
    object_height_m: 0.03
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': living_room_coffee_table
    offset_m: [-0.2, -0.05]
    object_height_m: 0.04
distractors: []
