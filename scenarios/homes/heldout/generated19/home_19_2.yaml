# A generated home: python -m scenarios.homes.generate --seed 19
# home 2, sub-seed '19:2:0'; layout: hallway east-west.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_19_2
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 2.8, y_m: 1.1, yaw_rad: 0.3147}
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
    polygon_m: [[0.0, 0.0], [5.0, 0.0], [5.0, 1.7], [0.0, 1.7]]
  - id: living_room
    names: [living room, lounge, sitting room]
    polygon_m: [[0.0, -4.75], [5.0, -4.75], [5.0, 0.0], [0.0, 0.0]]
doors:
  - id: living_room_door
    between: [hallway, living_room]
    wall_y_m: 0.0
    x_from_m: 3.55
    x_to_m: 4.45
furniture:
  - id: hallway_bookshelf
    room: hallway
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [0.17, 0.92]
    size_m: [0.3, 1.2]
    front_yaw_rad: 0.0
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [3.6, -4.255]
    size_m: [2.15, 0.95]
    front_yaw_rad: 1.5708
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [3.6, -3.13]
    size_m: [1.1, 0.5]
    front_yaw_rad: 1.5708
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [1.59, -0.22]
    size_m: [1.45, 0.4]
    front_yaw_rad: -1.5708
  - id: living_room_bookshelf
    room: living_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [4.83, -1.86]
    size_m: [0.3, 1.2]
    front_yaw_rad: 3.1416
scenarios:
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': living_room_coffee_table
    offset_m: [-0.1, -0.15]
    object_height_m: 0.1
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': living_room_tv_stand
    offset_m: [-0.65, 0.0]
    object_height_m: 0.04
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': living_room_coffee_table
    offset_m: [-0.2, 0.05]
    object_height_m: 0.03
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': living_room_tv_stand
    offset_m: [0.2, -0.05]
    object_height_m: 0.03
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': living_room_coffee_table
    offset_m: [0.1, -0.05]
    object_height_m: 0.03
distractors: []
