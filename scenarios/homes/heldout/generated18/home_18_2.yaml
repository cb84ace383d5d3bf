# A generated home: python -m scenarios.homes.generate --seed 18
# home 2, sub-seed '18:2:0'; layout: open.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_18_2
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 11.7, y_m: 5.6, yaw_rad: -2.4677}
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
    names: [bedroom, master bedroom]
    polygon_m: [[0.0, 0.0], [4.8, 0.0], [4.8, 6.95], [0.0, 6.95]]
  - id: living_room
    names: [lounge, living room, sitting room]
    polygon_m: [[4.8, 0.0], [8.1, 0.0], [8.1, 3.03], [4.8, 3.03]]
  - id: guest_room
    names: [guest room, spare bedroom, second bedroom]
    polygon_m: [[4.8, 3.03], [8.1, 3.03], [8.1, 6.95], [4.8, 6.95]]
  - id: study
    names: [study, library, den]
    polygon_m: [[8.1, 0.0], [12.6, 0.0], [12.6, 6.95], [8.1, 6.95]]
doors:
  - id: bedroom_guest_room_door
    between: [bedroom, guest_room]
    wall_x_m: 4.8
    y_from_m: 3.53
    y_to_m: 4.33
  - id: living_room_study_door
    between: [living_room, study]
    wall_x_m: 8.1
    y_from_m: 0.2
    y_to_m: 1.15
  - id: living_room_guest_room_door
    between: [living_room, guest_room]
    wall_y_m: 3.03
    x_from_m: 6.4
    x_to_m: 7.25
  - id: guest_room_study_door
    between: [guest_room, study]
    wall_x_m: 8.1
    y_from_m: 3.38
    y_to_m: 4.28
furniture:
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [3.03, 5.88]
    size_m: [1.5, 2.1]
    front_yaw_rad: -1.5708
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [4.03, 6.73]
    size_m: [0.4, 0.4]
    front_yaw_rad: -1.5708
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [2.03, 6.73]
    size_m: [0.4, 0.4]
    front_yaw_rad: -1.5708
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [0.245, 6.04]
    size_m: [0.45, 1.2]
    front_yaw_rad: 0.0
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [5.295, 0.96]
    size_m: [0.95, 1.85]
    front_yaw_rad: 0.0
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [6.395, 0.96]
    size_m: [0.45, 1.0]
    front_yaw_rad: 0.0
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [7.26, 5.905]
    size_m: [1.0, 2.05]
    front_yaw_rad: -1.5708
  - id: guest_room_nightstand
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [6.51, 6.73]
    size_m: [0.4, 0.4]
    front_yaw_rad: -1.5708
  - id: guest_room_dresser
    room: guest_room
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [5.07, 6.27]
    size_m: [0.5, 1.1]
    front_yaw_rad: 0.0
  - id: study_desk
    room: study
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [10.47, 6.655]
    size_m: [1.15, 0.55]
    front_yaw_rad: -1.5708
  - id: study_chair
    room: study
    category: chair
    names: [chair]
    center_m: [10.47, 6.055]
    size_m: [0.45, 0.45]
    front_yaw_rad: 1.5708
  - id: study_bookshelf_1
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [8.27, 5.67]
    size_m: [0.3, 0.85]
    front_yaw_rad: 0.0
  - id: study_bookshelf_2
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [12.405, 2.53]
    size_m: [0.35, 1.15]
    front_yaw_rad: 3.1416
scenarios:
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': study_desk
    offset_m: [-0.4, -0.05]
    object_height_m: 0.04
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': bedroom_nightstand_2
    offset_m: [-0.1, 0.05]
    object_height_m: 0.02
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': bedroom_dresser
    offset_m: [-0.05, 0.5]
    object_height_m: 0.03
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': living_room_coffee_table
    offset_m: [-0.1, -0.05]
    object_height_m: 0.1
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': guest_room_nightstand
    offset_m: [0.0, 0.1]
    object_height_m: 0.04
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': guest_room_dresser
    offset_m: [0.15, -0.4]
    object_height_m: 0.03
distractors:
  - object: tissue box
    'on': guest_room_bed
    offset_m: [-0.2, -0.2]
    object_height_m: 0.12
  - object: vase
    'on': bedroom_bed
    offset_m: [0.05, 0.25]
    object_height_m: 0.3
