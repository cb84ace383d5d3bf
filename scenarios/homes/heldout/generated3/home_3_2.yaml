# A generated home: python -m scenarios.homes.generate --seed 3
# home 2, sub-seed '3:2:0'; layout: hallway north-south.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_3_2
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 0.9, y_m: 10.9, yaw_rad: -2.481}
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
    polygon_m: [[0.0, 0.0], [1.55, 0.0], [1.55, 11.6], [0.0, 11.6]]
  - id: bedroom
    names: [bedroom, sleeping room]
    polygon_m: [[-4.25, 0.0], [0.0, 0.0], [0.0, 3.8], [-4.25, 3.8]]
  - id: living_room
    names: [family room, living room, den]
    polygon_m: [[1.55, 0.0], [5.2, 0.0], [5.2, 4.6], [1.55, 4.6]]
  - id: guest_room
    names: [spare bedroom, guest room]
    polygon_m: [[1.55, 4.6], [4.85, 4.6], [4.85, 8.1], [1.55, 8.1]]
  - id: study
    names: [study, office, den]
    polygon_m: [[1.55, 8.1], [4.65, 8.1], [4.65, 11.6], [1.55, 11.6]]
doors:
  - id: bedroom_door
    between: [hallway, bedroom]
    wall_x_m: 0.0
    y_from_m: 0.45
    y_to_m: 1.25
  - id: living_room_door
    between: [hallway, living_room]
    wall_x_m: 1.55
    y_from_m: 1.1
    y_to_m: 2.0
  - id: guest_room_door
    between: [hallway, guest_room]
    wall_x_m: 1.55
    y_from_m: 6.35
    y_to_m: 7.3
  - id: study_door
    between: [hallway, study]
    wall_x_m: 1.55
    y_from_m: 10.25
    y_to_m: 11.1
furniture:
  - id: hallway_console_table
    room: hallway
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [0.17, 4.36]
    size_m: [0.3, 1.2]
    front_yaw_rad: 0.0
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [-3.23, 1.85]
    size_m: [2.0, 1.8]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-4.005, 3.0]
    size_m: [0.45, 0.4]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-4.005, 0.7]
    size_m: [0.45, 0.4]
    front_yaw_rad: 0.0
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [-0.27, 2.99]
    size_m: [0.5, 1.25]
    front_yaw_rad: 3.1416
  - id: bedroom_bookshelf
    room: bedroom
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [-1.97, 3.605]
    size_m: [1.0, 0.35]
    front_yaw_rad: -1.5708
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [4.1, 0.445]
    size_m: [1.9, 0.85]
    front_yaw_rad: 1.5708
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [4.1, 1.52]
    size_m: [1.0, 0.5]
    front_yaw_rad: 1.5708
  - id: living_room_end_table
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [2.875, 0.295]
    size_m: [0.45, 0.55]
    front_yaw_rad: 1.5708
  - id: living_room_armchair
    room: living_room
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [2.87, 4.155]
    size_m: [0.85, 0.85]
    front_yaw_rad: -1.5708
  - id: living_room_side_table
    room: living_room
    category: side table
    names: [side table, small table, little table, table]
    center_m: [3.595, 4.355]
    size_m: [0.5, 0.45]
    front_yaw_rad: -1.5708
  - id: living_room_bookshelf
    room: living_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [5.005, 3.52]
    size_m: [0.35, 0.95]
    front_yaw_rad: 3.1416
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [3.79, 7.08]
    size_m: [0.9, 2.0]
    front_yaw_rad: -1.5708
  - id: guest_room_nightstand
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [4.515, 7.88]
    size_m: [0.45, 0.4]
    front_yaw_rad: -1.5708
  - id: guest_room_armchair
    room: guest_room
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [3.56, 4.995]
    size_m: [0.75, 0.75]
    front_yaw_rad: 1.5708
  - id: study_desk
    room: study
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [4.33, 10.94]
    size_m: [0.6, 1.2]
    front_yaw_rad: 3.1416
  - id: study_chair
    room: study
    category: chair
    names: [chair]
    center_m: [3.68, 10.94]
    size_m: [0.5, 0.5]
    front_yaw_rad: 0.0
  - id: study_bookshelf
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [2.53, 8.27]
    size_m: [1.05, 0.3]
    front_yaw_rad: 1.5708
scenarios:
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': bedroom_nightstand_1
    offset_m: [0.0, -0.05]
    object_height_m: 0.05
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': bedroom_bed
    offset_m: [-0.6, -0.45]
    object_height_m: 0.04
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': bedroom_dresser
    offset_m: [-0.1, 0.0]
    object_height_m: 0.02
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': guest_room_bed
    offset_m: [0.05, 0.9]
    object_height_m: 0.03
distractors:
  - object: candle
    'on': study_desk
    offset_m: [0.05, 0.05]
    object_height_m: 0.12
  - object: plant
    'on': living_room_end_table
    offset_m: [-0.1, 0.15]
    object_height_m: 0.35
