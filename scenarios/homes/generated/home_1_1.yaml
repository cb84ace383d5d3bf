# A generated home: python -m scenarios.homes.generate --seed 1
# home 1, sub-seed '1:1:1'; layout: open.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_1_1
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 12.65, y_m: 1.3, yaw_rad: -3.0722}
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
    polygon_m: [[0.0, 0.0], [4.8, 0.0], [4.8, 3.72], [0.0, 3.72]]
  - id: guest_room
    names: [second bedroom, spare room, guest room]
    polygon_m: [[0.0, 3.72], [4.8, 3.72], [4.8, 8.05], [0.0, 8.05]]
  - id: kitchen
    names: [kitchen, cookhouse]
    polygon_m: [[4.8, 0.0], [9.75, 0.0], [9.75, 4.52], [4.8, 4.52]]
  - id: study
    names: [office, study, home office]
    polygon_m: [[4.8, 4.52], [9.75, 4.52], [9.75, 8.05], [4.8, 8.05]]
  - id: living_room
    names: [lounge, living room, sitting room]
    polygon_m: [[9.75, 0.0], [14.05, 0.0], [14.05, 8.05], [9.75, 8.05]]
doors:
  - id: bedroom_guest_room_door
    between: [bedroom, guest_room]
    wall_y_m: 3.72
    x_from_m: 0.95
    x_to_m: 1.75
  - id: kitchen_living_room_door
    between: [kitchen, living_room]
    wall_x_m: 9.75
    y_from_m: 0.65
    y_to_m: 1.5
  - id: bedroom_kitchen_door
    between: [bedroom, kitchen]
    wall_x_m: 4.8
    y_from_m: 2.0
    y_to_m: 2.8
  - id: guest_room_study_door
    between: [guest_room, study]
    wall_x_m: 4.8
    y_from_m: 6.77
    y_to_m: 7.72
  - id: kitchen_study_door
    between: [kitchen, study]
    wall_y_m: 4.52
    x_from_m: 8.65
    x_to_m: 9.5
  - id: study_living_room_door
    between: [study, living_room]
    wall_x_m: 9.75
    y_from_m: 5.92
    y_to_m: 6.77
furniture:
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [2.46, 1.02]
    size_m: [1.75, 2.0]
    front_yaw_rad: 1.5708
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [3.61, 0.245]
    size_m: [0.45, 0.45]
    front_yaw_rad: 1.5708
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [1.31, 0.245]
    size_m: [0.45, 0.45]
    front_yaw_rad: 1.5708
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [1.59, 6.98]
    size_m: [1.8, 2.1]
    front_yaw_rad: -1.5708
  - id: guest_room_nightstand_1
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [2.79, 7.83]
    size_m: [0.5, 0.4]
    front_yaw_rad: -1.5708
  - id: guest_room_nightstand_2
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [0.39, 7.83]
    size_m: [0.5, 0.4]
    front_yaw_rad: -1.5708
  - id: guest_room_desk
    room: guest_room
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [4.505, 5.53]
    size_m: [0.55, 1.35]
    front_yaw_rad: 3.1416
  - id: guest_room_chair
    room: guest_room
    category: chair
    names: [chair]
    center_m: [3.88, 5.53]
    size_m: [0.5, 0.5]
    front_yaw_rad: 0.0
  - id: guest_room_armchair
    room: guest_room
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [3.16, 4.115]
    size_m: [0.8, 0.75]
    front_yaw_rad: 1.5708
  - id: guest_room_bookshelf
    room: guest_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [0.195, 4.78]
    size_m: [0.35, 1.0]
    front_yaw_rad: 0.0
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [5.63, 0.32]
    size_m: [0.6, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [6.35, 0.37]
    size_m: [0.8, 0.7]
    front_yaw_rad: 1.5708
  - id: kitchen_island
    room: kitchen
    category: island
    names: [island, kitchen island, counter]
    center_m: [7.44, 2.55]
    size_m: [0.9, 1.8]
    front_yaw_rad: 0.0
  - id: study_desk
    room: study
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [6.1, 4.865]
    size_m: [1.35, 0.65]
    front_yaw_rad: 1.5708
  - id: study_chair
    room: study
    category: chair
    names: [chair]
    center_m: [6.1, 5.54]
    size_m: [0.45, 0.5]
    front_yaw_rad: -1.5708
  - id: study_bookshelf_1
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [7.15, 7.88]
    size_m: [0.9, 0.3]
    front_yaw_rad: -1.5708
  - id: study_bookshelf_2
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [9.2, 7.855]
    size_m: [1.05, 0.35]
    front_yaw_rad: -1.5708
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [13.555, 3.88]
    size_m: [0.95, 2.0]
    front_yaw_rad: 3.1416
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [12.38, 3.88]
    size_m: [0.6, 1.15]
    front_yaw_rad: 3.1416
  - id: living_room_end_table_1
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [13.805, 5.155]
    size_m: [0.45, 0.45]
    front_yaw_rad: 3.1416
  - id: living_room_end_table_2
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [13.805, 2.605]
    size_m: [0.45, 0.45]
    front_yaw_rad: 3.1416
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [9.995, 2.73]
    size_m: [0.45, 1.25]
    front_yaw_rad: 0.0
scenarios:
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': bedroom_bed
    offset_m: [-0.25, 0.7]
    object_height_m: 0.03
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': living_room_end_table_2
    offset_m: [-0.1, 0.05]
    object_height_m: 0.03
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': guest_room_nightstand_2
    offset_m: [-0.05, 0.0]
    object_height_m: 0.02
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': bedroom_nightstand_2
    offset_m: [-0.05, 0.1]
    object_height_m: 0.04
distractors:
  - object: picture frame
    'on': study_desk
    offset_m: [-0.5, -0.1]
    object_height_m: 0.2
  - object: tissue box
    'on': kitchen_island
    offset_m: [-0.35, -0.5]
    object_height_m: 0.12
