# A generated home: python -m scenarios.homes.generate --seed 7
# home 3, sub-seed '7:3:1'; layout: hallway east-west.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_7_3
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 2.2, y_m: -3.35, yaw_rad: 0.3713}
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
    names: [hallway, hall, corridor]
    polygon_m: [[0.0, 0.0], [11.75, 0.0], [11.75, 1.95], [0.0, 1.95]]
  - id: living_room
    names: [lounge, living room, sitting room]
    polygon_m: [[0.0, -4.65], [4.8, -4.65], [4.8, 0.0], [0.0, 0.0]]
  - id: study
    names: [office, study, home office]
    polygon_m: [[4.8, -3.8], [8.2, -3.8], [8.2, 0.0], [4.8, 0.0]]
  - id: guest_room
    names: [guest room, spare bedroom, second bedroom]
    polygon_m: [[8.2, -3.65], [11.75, -3.65], [11.75, 0.0], [8.2, 0.0]]
doors:
  - id: living_room_door
    between: [hallway, living_room]
    wall_y_m: 0.0
    x_from_m: 3.65
    x_to_m: 4.45
  - id: study_door
    between: [hallway, study]
    wall_y_m: 0.0
    x_from_m: 6.75
    x_to_m: 7.6
  - id: guest_room_door
    between: [hallway, guest_room]
    wall_y_m: 0.0
    x_from_m: 9.2
    x_to_m: 10.0
  - id: living_room_study_door
    between: [living_room, study]
    wall_x_m: 4.8
    y_from_m: -1.35
    y_to_m: -0.45
furniture:
  - id: hallway_console_table
    room: hallway
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [11.58, 1.18]
    size_m: [0.3, 1.0]
    front_yaw_rad: 3.1416
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [0.445, -2.96]
    size_m: [0.85, 2.05]
    front_yaw_rad: 0.0
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [1.495, -2.96]
    size_m: [0.45, 1.2]
    front_yaw_rad: 0.0
  - id: living_room_end_table_1
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [0.27, -1.66]
    size_m: [0.5, 0.45]
    front_yaw_rad: 0.0
  - id: living_room_end_table_2
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [0.295, -4.26]
    size_m: [0.55, 0.45]
    front_yaw_rad: 0.0
  - id: study_desk
    room: study
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [7.855, -2.68]
    size_m: [0.65, 1.4]
    front_yaw_rad: 3.1416
  - id: study_chair
    room: study
    category: chair
    names: [chair]
    center_m: [7.205, -2.68]
    size_m: [0.45, 0.45]
    front_yaw_rad: 0.0
  - id: study_bookshelf
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [5.76, -3.605]
    size_m: [1.0, 0.35]
    front_yaw_rad: 1.5708
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [9.22, -2.58]
    size_m: [2.0, 0.95]
    front_yaw_rad: 0.0
  - id: guest_room_nightstand_1
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [8.445, -1.855]
    size_m: [0.45, 0.4]
    front_yaw_rad: 0.0
  - id: guest_room_nightstand_2
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [8.445, -3.305]
    size_m: [0.45, 0.4]
    front_yaw_rad: 0.0
  - id: guest_room_dresser
    room: guest_room
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [11.48, -0.69]
    size_m: [0.5, 1.25]
    front_yaw_rad: 3.1416
scenarios:
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': living_room_coffee_table
    offset_m: [0.05, 0.5]
    object_height_m: 0.04
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': living_room_end_table_2
    offset_m: [0.0, 0.15]
    object_height_m: 0.04
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': guest_room_nightstand_2
    offset_m: [0.05, 0.0]
    object_height_m: 0.02
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': guest_room_dresser
    offset_m: [-0.15, -0.55]
    object_height_m: 0.03
distractors:
  - object: bowl
    'on': guest_room_bed
    offset_m: [0.9, 0.2]
    object_height_m: 0.08
  - object: picture frame
    'on': living_room_end_table_1
    offset_m: [-0.1, -0.15]
    object_height_m: 0.2
  - object: vase
    'on': hallway_console_table
    offset_m: [0.0, -0.4]
    object_height_m: 0.3
  - object: lamp
    'on': study_desk
    offset_m: [-0.15, -0.6]
    object_height_m: 0.45
