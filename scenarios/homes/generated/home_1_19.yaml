# A generated home: python -m scenarios.homes.generate --seed 1
# home 19, sub-seed '1:19:0'; layout: hallway east-west.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_1_19
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 5.8, y_m: 1.4, yaw_rad: 1.1797}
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
    polygon_m: [[0.0, 0.0], [7.75, 0.0], [7.75, 1.95], [0.0, 1.95]]
  - id: bedroom
    names: [bedroom, bed room]
    polygon_m: [[0.0, -3.8], [4.05, -3.8], [4.05, 0.0], [0.0, 0.0]]
  - id: living_room
    names: [living room, lounge, sitting room]
    polygon_m: [[4.05, -4.45], [7.75, -4.45], [7.75, 0.0], [4.05, 0.0]]
doors:
  - id: bedroom_door
    between: [hallway, bedroom]
    wall_y_m: 0.0
    x_from_m: 0.6
    x_to_m: 1.45
  - id: living_room_door
    between: [hallway, living_room]
    wall_y_m: 0.0
    x_from_m: 5.3
    x_to_m: 6.25
  - id: bedroom_living_room_door
    between: [bedroom, living_room]
    wall_x_m: 4.05
    y_from_m: -2.45
    y_to_m: -1.6
furniture:
  - id: hallway_console_table
    room: hallway
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [7.58, 0.9]
    size_m: [0.3, 0.9]
    front_yaw_rad: 3.1416
  - id: hallway_bookshelf
    room: hallway
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [2.62, 0.195]
    size_m: [1.0, 0.35]
    front_yaw_rad: 1.5708
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [1.83, -2.78]
    size_m: [1.6, 2.0]
    front_yaw_rad: 1.5708
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [2.88, -3.555]
    size_m: [0.4, 0.45]
    front_yaw_rad: 1.5708
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [0.78, -3.555]
    size_m: [0.4, 0.45]
    front_yaw_rad: 1.5708
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [2.73, -0.27]
    size_m: [1.15, 0.5]
    front_yaw_rad: -1.5708
  - id: bedroom_bookshelf
    room: bedroom
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [0.17, -1.96]
    size_m: [0.3, 1.1]
    front_yaw_rad: 0.0
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [6.01, -3.98]
    size_m: [2.05, 0.9]
    front_yaw_rad: 1.5708
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [6.01, -2.905]
    size_m: [1.15, 0.45]
    front_yaw_rad: 1.5708
  - id: living_room_end_table_1
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [7.335, -4.205]
    size_m: [0.5, 0.45]
    front_yaw_rad: 1.5708
  - id: living_room_end_table_2
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [4.66, -4.155]
    size_m: [0.55, 0.55]
    front_yaw_rad: 1.5708
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [7.505, -1.9]
    size_m: [0.45, 1.3]
    front_yaw_rad: 3.1416
  - id: living_room_bookshelf
    room: living_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [4.22, -0.57]
    size_m: [0.3, 0.8]
    front_yaw_rad: 0.0
scenarios:
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': bedroom_bed
    offset_m: [0.4, -0.45]
    object_height_m: 0.02
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': living_room_end_table_1
    offset_m: [-0.1, -0.05]
    object_height_m: 0.05
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': living_room_end_table_2
    offset_m: [-0.15, 0.15]
    object_height_m: 0.03
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': bedroom_dresser
    offset_m: [0.0, 0.15]
    object_height_m: 0.1
distractors:
  - object: tissue box
    'on': hallway_console_table
    offset_m: [0.05, -0.15]
    object_height_m: 0.12
  - object: picture frame
    'on': living_room_tv_stand
    offset_m: [-0.05, -0.3]
    object_height_m: 0.2
  - object: vase
    'on': bedroom_nightstand_2
    offset_m: [0.1, -0.05]
    object_height_m: 0.3
  - object: lamp
    'on': living_room_coffee_table
    offset_m: [0.25, 0.05]
    object_height_m: 0.45
