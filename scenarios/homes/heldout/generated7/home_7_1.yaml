# A generated home: python -m scenarios.homes.generate --seed 7
# home 1, sub-seed '7:1:0'; layout: open.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_7_1
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 1.0, y_m: 3.8, yaw_rad: -0.5612}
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
  - id: bedroom
    names: [bedroom, sleeping room]
    polygon_m: [[0.0, 0.0], [4.85, 0.0], [4.85, 4.65], [0.0, 4.65]]
  - id: guest_room
    names: [guest room, spare bedroom, second bedroom]
    polygon_m: [[4.85, 0.0], [8.25, 0.0], [8.25, 4.65], [4.85, 4.65]]
doors:
  - id: bedroom_guest_room_door
    between: [bedroom, guest_room]
    wall_x_m: 4.85
    y_from_m: 1.1
    y_to_m: 1.9
furniture:
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [2.99, 3.58]
    size_m: [1.5, 2.1]
    front_yaw_rad: -1.5708
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [3.99, 4.43]
    size_m: [0.4, 0.4]
    front_yaw_rad: -1.5708
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [1.99, 4.43]
    size_m: [0.4, 0.4]
    front_yaw_rad: -1.5708
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [0.27, 0.73]
    size_m: [0.5, 1.0]
    front_yaw_rad: 0.0
  - id: bedroom_bookshelf
    room: bedroom
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [4.13, 0.195]
    size_m: [1.15, 0.35]
    front_yaw_rad: 1.5708
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [5.82, 3.605]
    size_m: [1.45, 2.05]
    front_yaw_rad: -1.5708
  - id: guest_room_nightstand
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [6.795, 4.405]
    size_m: [0.4, 0.45]
    front_yaw_rad: -1.5708
  - id: guest_room_desk
    room: guest_room
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [7.905, 0.89]
    size_m: [0.65, 1.25]
    front_yaw_rad: 3.1416
  - id: guest_room_chair
    room: guest_room
    category: chair
    names: [chair]
    center_m: [7.23, 0.89]
    size_m: [0.5, 0.5]
    front_yaw_rad: 0.0
scenarios:
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': guest_room_nightstand
    offset_m: [0.1, 0.05]
    object_height_m: 0.03
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': guest_room_desk
    offset_m: [0.2, -0.35]
    object_height_m: 0.1
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': bedroom_nightstand_2
    offset_m: [-0.05, 0.05]
    object_height_m: 0.04
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': bedroom_bed
    offset_m: [0.55, 0.9]
    object_height_m: 0.04
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': bedroom_dresser
    offset_m: [-0.15, 0.35]
    object_height_m: 0.05
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': bedroom_nightstand_1
    offset_m: [0.05, -0.05]
    object_height_m: 0.03
distractors:
  - object: vase
    'on': guest_room_bed
    offset_m: [-0.45, 0.1]
    object_height_m: 0.3
