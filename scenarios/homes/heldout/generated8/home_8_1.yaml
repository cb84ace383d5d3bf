# A generated home: python -m scenarios.homes.generate --seed 8
# home 1, sub-seed '8:1:0'; layout: hallway east-west.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_8_1
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 7.05, y_m: -0.5, yaw_rad: 2.061}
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
    polygon_m: [[0.0, 0.0], [8.45, 0.0], [8.45, 1.65], [0.0, 1.65]]
  - id: living_room
    names: [living room, lounge, sitting room]
    polygon_m: [[0.0, -4.25], [4.55, -4.25], [4.55, 0.0], [0.0, 0.0]]
  - id: guest_room
    names: [second bedroom, spare room, guest room]
    polygon_m: [[4.55, -3.1], [8.45, -3.1], [8.45, 0.0], [4.55, 0.0]]
doors:
  - id: living_room_door
    between: [hallway, living_room]
    wall_y_m: 0.0
    x_from_m: 0.35
    x_to_m: 1.35
  - id: guest_room_door
    between: [hallway, guest_room]
    wall_y_m: 0.0
    x_from_m: 6.8
    x_to_m: 7.6
  - id: living_room_guest_room_door
    between: [living_room, guest_room]
    wall_x_m: 4.55
    y_from_m: -2.4
    y_to_m: -1.45
furniture:
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [0.445, -2.44]
    size_m: [0.85, 1.95]
    front_yaw_rad: 0.0
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [1.52, -2.44]
    size_m: [0.5, 1.05]
    front_yaw_rad: 0.0
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [2.94, -0.22]
    size_m: [1.55, 0.4]
    front_yaw_rad: -1.5708
  - id: living_room_armchair
    room: living_room
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [3.54, -3.805]
    size_m: [0.75, 0.85]
    front_yaw_rad: 1.5708
  - id: living_room_side_table
    room: living_room
    category: side table
    names: [side table, small table, little table, table]
    center_m: [4.19, -3.98]
    size_m: [0.45, 0.5]
    front_yaw_rad: 1.5708
  - id: living_room_bookshelf
    room: living_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [1.89, -4.055]
    size_m: [0.85, 0.35]
    front_yaw_rad: 1.5708
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [7.405, -2.0]
    size_m: [2.05, 1.0]
    front_yaw_rad: 3.1416
  - id: guest_room_nightstand
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [8.205, -2.8]
    size_m: [0.45, 0.5]
    front_yaw_rad: 3.1416
  - id: guest_room_desk
    room: guest_room
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [5.47, -0.295]
    size_m: [1.35, 0.55]
    front_yaw_rad: -1.5708
  - id: guest_room_chair
    room: guest_room
    category: chair
    names: [chair]
    center_m: [5.47, -0.895]
    size_m: [0.45, 0.45]
    front_yaw_rad: 1.5708
scenarios:
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': living_room_coffee_table
    offset_m: [-0.05, -0.45]
    object_height_m: 0.04
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': living_room_side_table
    offset_m: [0.05, 0.05]
    object_height_m: 0.05
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': living_room_tv_stand
    offset_m: [0.35, 0.05]
    object_height_m: 0.03
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': guest_room_desk
    offset_m: [0.1, -0.05]
    object_height_m: 0.1
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': guest_room_bed
    offset_m: [0.0, 0.25]
    object_height_m: 0.02
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': guest_room_nightstand
    offset_m: [0.05, 0.15]
    object_height_m: 0.03
distractors: []
