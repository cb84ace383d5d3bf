# A generated home: python -m scenarios.homes.generate --seed 1
# home 7, sub-seed '1:7:0'; layout: hallway east-west.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_1_7
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 5.4, y_m: 1.2, yaw_rad: -0.4175}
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
    polygon_m: [[0.0, 0.0], [11.2, 0.0], [11.2, 1.85], [0.0, 1.85]]
  - id: living_room
    names: [family room, living room, den]
    polygon_m: [[0.0, -4.5], [4.65, -4.5], [4.65, 0.0], [0.0, 0.0]]
  - id: study
    names: [study, office, den]
    polygon_m: [[4.65, -3.6], [7.8500000000000005, -3.6], [7.8500000000000005, 0.0], [4.65, 0.0]]
  - id: guest_room
    names: [second bedroom, spare room, guest room]
    polygon_m: [[7.85, -3.05], [11.2, -3.05], [11.2, 0.0], [7.85, 0.0]]
  - id: dining_room
    names: [dining room, diner, eating area]
    polygon_m: [[0.0, 1.85], [3.45, 1.85], [3.45, 5.4], [0.0, 5.4]]
doors:
  - id: living_room_door
    between: [hallway, living_room]
    wall_y_m: 0.0
    x_from_m: 0.6
    x_to_m: 1.55
  - id: study_door
    between: [hallway, study]
    wall_y_m: 0.0
    x_from_m: 5.1
    x_to_m: 6.05
  - id: guest_room_door
    between: [hallway, guest_room]
    wall_y_m: 0.0
    x_from_m: 9.85
    x_to_m: 10.85
  - id: dining_room_door
    between: [hallway, dining_room]
    wall_y_m: 1.85
    x_from_m: 1.0
    x_to_m: 1.8
  - id: living_room_study_door
    between: [living_room, study]
    wall_x_m: 4.65
    y_from_m: -1.7
    y_to_m: -0.7
  - id: study_guest_room_door
    between: [study, guest_room]
    wall_x_m: 7.85
    y_from_m: -2.25
    y_to_m: -1.35
furniture:
  - id: hallway_console_table
    room: hallway
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [3.35, 1.68]
    size_m: [1.1, 0.3]
    front_yaw_rad: -1.5708
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [3.25, -4.03]
    size_m: [2.0, 0.9]
    front_yaw_rad: 1.5708
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [3.25, -2.955]
    size_m: [1.1, 0.45]
    front_yaw_rad: 1.5708
  - id: living_room_end_table
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [1.95, -4.205]
    size_m: [0.5, 0.55]
    front_yaw_rad: 1.5708
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [2.88, -0.22]
    size_m: [1.45, 0.4]
    front_yaw_rad: -1.5708
  - id: living_room_bookshelf
    room: living_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [0.17, -1.48]
    size_m: [0.3, 0.85]
    front_yaw_rad: 0.0
  - id: study_desk
    room: study
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [5.73, -3.28]
    size_m: [1.15, 0.6]
    front_yaw_rad: 1.5708
  - id: study_chair
    room: study
    category: chair
    names: [chair]
    center_m: [5.73, -2.655]
    size_m: [0.5, 0.45]
    front_yaw_rad: -1.5708
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [9.93, -2.03]
    size_m: [1.6, 2.0]
    front_yaw_rad: 1.5708
  - id: guest_room_nightstand_1
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [10.98, -2.805]
    size_m: [0.4, 0.45]
    front_yaw_rad: 1.5708
  - id: guest_room_nightstand_2
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [8.88, -2.805]
    size_m: [0.4, 0.45]
    front_yaw_rad: 1.5708
  - id: dining_room_dining_table
    room: dining_room
    category: dining table
    names: [dining table, table, kitchen table]
    center_m: [1.69, 3.84]
    size_m: [1.4, 0.8]
    front_yaw_rad: 0.0
  - id: dining_room_chair_1
    room: dining_room
    category: chair
    names: [chair]
    center_m: [1.34, 3.14]
    size_m: [0.45, 0.5]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_2
    room: dining_room
    category: chair
    names: [chair]
    center_m: [1.34, 4.54]
    size_m: [0.45, 0.5]
    front_yaw_rad: -1.5708
  - id: dining_room_chair_3
    room: dining_room
    category: chair
    names: [chair]
    center_m: [2.04, 3.14]
    size_m: [0.45, 0.5]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_4
    room: dining_room
    category: chair
    names: [chair]
    center_m: [2.04, 4.54]
    size_m: [0.45, 0.5]
    front_yaw_rad: -1.5708
  - id: dining_room_sideboard
    room: dining_room
    category: sideboard
    names: [sideboard, buffet, credenza]
    center_m: [3.18, 2.52]
    size_m: [0.5, 1.2]
    front_yaw_rad: 3.1416
scenarios:
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': living_room_end_table
    offset_m: [0.1, 0.05]
    object_height_m: 0.05
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': dining_room_sideboard
    offset_m: [0.1, -0.15]
    object_height_m: 0.03
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': living_room_tv_stand
    offset_m: [-0.2, -0.1]
    object_height_m: 0.04
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': guest_room_nightstand_1
    offset_m: [0.1, 0.1]
    object_height_m: 0.02
distractors:
  - object: bowl
    'on': guest_room_bed
    offset_m: [0.3, -0.9]
    object_height_m: 0.08
  - object: plant
    'on': guest_room_nightstand_2
    offset_m: [0.05, -0.1]
    object_height_m: 0.35
  - object: vase
    'on': living_room_coffee_table
    offset_m: [-0.05, -0.05]
    object_height_m: 0.3
  - object: picture frame
    'on': dining_room_dining_table
    offset_m: [-0.1, -0.3]
    object_height_m: 0.2
