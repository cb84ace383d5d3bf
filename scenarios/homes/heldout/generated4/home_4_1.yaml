# A generated home: python -m scenarios.homes.generate --seed 4
# home 1, sub-seed '4:1:2'; layout: open.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_4_1
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 2.9, y_m: 2.5, yaw_rad: -1.2078}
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
    polygon_m: [[0.0, 0.0], [4.4, 0.0], [4.4, 8.3], [0.0, 8.3]]
  - id: study
    names: [study, library, den]
    polygon_m: [[4.4, 0.0], [8.850000000000001, 0.0], [8.850000000000001, 4.22], [4.4, 4.22]]
  - id: living_room
    names: [living room, lounge, sitting room]
    polygon_m: [[4.4, 4.22], [8.850000000000001, 4.22], [8.850000000000001, 8.3], [4.4, 8.3]]
  - id: guest_room
    names: [guest room, spare bedroom, second bedroom]
    polygon_m: [[8.85, 0.0], [12.399999999999999, 0.0], [12.399999999999999, 3.97], [8.85, 3.97]]
  - id: dining_room
    names: [dining room, dining area]
    polygon_m: [[8.85, 3.97], [12.399999999999999, 3.97], [12.399999999999999, 8.3], [8.85, 8.3]]
doors:
  - id: study_living_room_door
    between: [study, living_room]
    wall_y_m: 4.22
    x_from_m: 6.4
    x_to_m: 7.4
  - id: guest_room_dining_room_door
    between: [guest_room, dining_room]
    wall_y_m: 3.97
    x_from_m: 10.35
    x_to_m: 11.25
  - id: bedroom_study_door
    between: [bedroom, study]
    wall_x_m: 4.4
    y_from_m: 2.05
    y_to_m: 3.05
  - id: living_room_dining_room_door
    between: [living_room, dining_room]
    wall_x_m: 8.85
    y_from_m: 4.57
    y_to_m: 5.57
furniture:
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [3.03, 7.255]
    size_m: [1.7, 2.05]
    front_yaw_rad: -1.5708
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [4.155, 8.08]
    size_m: [0.45, 0.4]
    front_yaw_rad: -1.5708
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [1.905, 8.08]
    size_m: [0.45, 0.4]
    front_yaw_rad: -1.5708
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [0.27, 5.58]
    size_m: [0.5, 1.3]
    front_yaw_rad: 0.0
  - id: bedroom_armchair
    room: bedroom
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [1.86, 0.395]
    size_m: [0.85, 0.75]
    front_yaw_rad: 1.5708
  - id: bedroom_side_table
    room: bedroom
    category: side table
    names: [side table, small table, little table, table]
    center_m: [2.585, 0.27]
    size_m: [0.5, 0.5]
    front_yaw_rad: 1.5708
  - id: study_desk
    room: study
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [5.12, 0.345]
    size_m: [1.3, 0.65]
    front_yaw_rad: 1.5708
  - id: study_chair
    room: study
    category: chair
    names: [chair]
    center_m: [5.12, 0.995]
    size_m: [0.45, 0.45]
    front_yaw_rad: -1.5708
  - id: study_bookshelf_1
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [7.1, 0.195]
    size_m: [1.05, 0.35]
    front_yaw_rad: 1.5708
  - id: study_bookshelf_2
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [5.33, 4.025]
    size_m: [1.0, 0.35]
    front_yaw_rad: -1.5708
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [6.76, 7.805]
    size_m: [2.2, 0.95]
    front_yaw_rad: -1.5708
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [6.76, 6.63]
    size_m: [1.15, 0.6]
    front_yaw_rad: -1.5708
  - id: living_room_end_table_1
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [8.135, 8.055]
    size_m: [0.45, 0.45]
    front_yaw_rad: -1.5708
  - id: living_room_end_table_2
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [5.36, 8.055]
    size_m: [0.5, 0.45]
    front_yaw_rad: -1.5708
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [4.645, 6.46]
    size_m: [0.45, 1.5]
    front_yaw_rad: 0.0
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [10.69, 1.07]
    size_m: [1.8, 2.1]
    front_yaw_rad: 1.5708
  - id: guest_room_nightstand_1
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [11.865, 0.22]
    size_m: [0.45, 0.4]
    front_yaw_rad: 1.5708
  - id: guest_room_nightstand_2
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [9.515, 0.22]
    size_m: [0.45, 0.4]
    front_yaw_rad: 1.5708
  - id: guest_room_dresser
    room: guest_room
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [9.12, 3.29]
    size_m: [0.5, 1.15]
    front_yaw_rad: 0.0
  - id: dining_room_dining_table
    room: dining_room
    category: dining table
    names: [dining table, table, kitchen table]
    center_m: [10.92, 6.58]
    size_m: [1.6, 0.8]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_1
    room: dining_room
    category: chair
    names: [chair]
    center_m: [10.52, 5.905]
    size_m: [0.45, 0.45]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_2
    room: dining_room
    category: chair
    names: [chair]
    center_m: [10.52, 7.255]
    size_m: [0.45, 0.45]
    front_yaw_rad: -1.5708
  - id: dining_room_chair_3
    room: dining_room
    category: chair
    names: [chair]
    center_m: [11.32, 5.905]
    size_m: [0.45, 0.45]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_4
    room: dining_room
    category: chair
    names: [chair]
    center_m: [11.32, 7.255]
    size_m: [0.45, 0.45]
    front_yaw_rad: -1.5708
scenarios:
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': living_room_coffee_table
    offset_m: [-0.25, 0.2]
    object_height_m: 0.05
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': bedroom_nightstand_2
    offset_m: [0.1, -0.1]
    object_height_m: 0.04
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': guest_room_bed
    offset_m: [0.7, 0.45]
    object_height_m: 0.03
distractors:
  - object: lamp
    'on': bedroom_dresser
    offset_m: [0.15, -0.2]
    object_height_m: 0.45
  - object: tissue box
    'on': dining_room_dining_table
    offset_m: [-0.4, -0.25]
    object_height_m: 0.12
  - object: plant
    'on': bedroom_bed
    offset_m: [-0.75, -0.15]
    object_height_m: 0.35
