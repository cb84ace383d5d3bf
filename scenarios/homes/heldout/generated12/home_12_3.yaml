# A generated home: python -m scenarios.homes.generate --seed 12
# home 3, sub-seed '12:3:1'; layout: open.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_12_3
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 2.4, y_m: 1.5, yaw_rad: 0.7623}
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
  - id: living_room
    names: [living room, lounge, sitting room]
    polygon_m: [[0.0, 0.0], [4.9, 0.0], [4.9, 3.53], [0.0, 3.53]]
  - id: guest_room
    names: [guest room, spare bedroom, second bedroom]
    polygon_m: [[0.0, 3.53], [4.9, 3.53], [4.9, 7.2], [0.0, 7.2]]
  - id: dining_room
    names: [dining room, dining area]
    polygon_m: [[4.9, 0.0], [8.7, 0.0], [8.7, 7.2], [4.9, 7.2]]
  - id: bedroom
    names: [bedroom, bed room]
    polygon_m: [[8.7, 0.0], [13.049999999999999, 0.0], [13.049999999999999, 4.33], [8.7, 4.33]]
  - id: study
    names: [office, study, home office]
    polygon_m: [[8.7, 4.33], [13.049999999999999, 4.33], [13.049999999999999, 7.2], [8.7, 7.2]]
doors:
  - id: dining_room_bedroom_door
    between: [dining_room, bedroom]
    wall_x_m: 8.7
    y_from_m: 1.0
    y_to_m: 1.9
  - id: dining_room_study_door
    between: [dining_room, study]
    wall_x_m: 8.7
    y_from_m: 5.73
    y_to_m: 6.68
  - id: guest_room_dining_room_door
    between: [guest_room, dining_room]
    wall_x_m: 4.9
    y_from_m: 5.03
    y_to_m: 5.88
  - id: living_room_dining_room_door
    between: [living_room, dining_room]
    wall_x_m: 4.9
    y_from_m: 2.15
    y_to_m: 3.0
  - id: living_room_guest_room_door
    between: [living_room, guest_room]
    wall_y_m: 3.53
    x_from_m: 1.5
    x_to_m: 2.5
furniture:
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [0.47, 1.16]
    size_m: [0.9, 2.2]
    front_yaw_rad: 0.0
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [1.545, 1.16]
    size_m: [0.45, 1.2]
    front_yaw_rad: 0.0
  - id: living_room_end_table
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [0.27, 2.585]
    size_m: [0.5, 0.55]
    front_yaw_rad: 0.0
  - id: living_room_armchair
    room: living_room
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [3.44, 0.445]
    size_m: [0.85, 0.85]
    front_yaw_rad: 1.5708
  - id: living_room_side_table
    room: living_room
    category: side table
    names: [side table, small table, little table, table]
    center_m: [4.165, 0.245]
    size_m: [0.5, 0.45]
    front_yaw_rad: 1.5708
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [1.68, 6.13]
    size_m: [1.75, 2.1]
    front_yaw_rad: -1.5708
  - id: guest_room_nightstand_1
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [2.83, 6.98]
    size_m: [0.45, 0.4]
    front_yaw_rad: -1.5708
  - id: guest_room_nightstand_2
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [0.53, 6.98]
    size_m: [0.45, 0.4]
    front_yaw_rad: -1.5708
  - id: guest_room_dresser
    room: guest_room
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [4.0, 3.775]
    size_m: [1.35, 0.45]
    front_yaw_rad: 1.5708
  - id: dining_room_dining_table
    room: dining_room
    category: dining table
    names: [dining table, table, kitchen table]
    center_m: [7.22, 3.77]
    size_m: [1.65, 0.8]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_1
    room: dining_room
    category: chair
    names: [chair]
    center_m: [6.808, 3.07]
    size_m: [0.449, 0.5]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_2
    room: dining_room
    category: chair
    names: [chair]
    center_m: [6.808, 4.47]
    size_m: [0.449, 0.5]
    front_yaw_rad: -1.5708
  - id: dining_room_chair_3
    room: dining_room
    category: chair
    names: [chair]
    center_m: [7.632, 3.07]
    size_m: [0.45, 0.5]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_4
    room: dining_room
    category: chair
    names: [chair]
    center_m: [7.632, 4.47]
    size_m: [0.45, 0.5]
    front_yaw_rad: -1.5708
  - id: dining_room_sideboard
    room: dining_room
    category: sideboard
    names: [sideboard, buffet, credenza]
    center_m: [6.07, 6.955]
    size_m: [1.5, 0.45]
    front_yaw_rad: -1.5708
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [12.03, 2.95]
    size_m: [2.0, 1.75]
    front_yaw_rad: 3.1416
  - id: bedroom_nightstand
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [12.805, 4.075]
    size_m: [0.45, 0.4]
    front_yaw_rad: 3.1416
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [11.09, 0.27]
    size_m: [1.2, 0.5]
    front_yaw_rad: 1.5708
  - id: bedroom_armchair
    room: bedroom
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [9.145, 2.97]
    size_m: [0.85, 0.85]
    front_yaw_rad: 0.0
  - id: bedroom_side_table
    room: bedroom
    category: side table
    names: [side table, small table, little table, table]
    center_m: [8.97, 3.695]
    size_m: [0.5, 0.5]
    front_yaw_rad: 0.0
  - id: bedroom_bookshelf
    room: bedroom
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [12.88, 0.58]
    size_m: [0.3, 1.1]
    front_yaw_rad: 3.1416
  - id: study_desk
    room: study
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [10.1, 4.65]
    size_m: [1.35, 0.6]
    front_yaw_rad: 1.5708
  - id: study_chair
    room: study
    category: chair
    names: [chair]
    center_m: [10.1, 5.275]
    size_m: [0.45, 0.45]
    front_yaw_rad: -1.5708
  - id: study_bookshelf_1
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [11.79, 7.03]
    size_m: [0.95, 0.3]
    front_yaw_rad: -1.5708
  - id: study_bookshelf_2
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [10.04, 7.005]
    size_m: [0.85, 0.35]
    front_yaw_rad: -1.5708
scenarios:
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': bedroom_side_table
    offset_m: [0.1, -0.15]
    object_height_m: 0.03
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': guest_room_bed
    offset_m: [-0.1, -0.25]
    object_height_m: 0.02
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': study_desk
    offset_m: [0.25, 0.15]
    object_height_m: 0.05
distractors:
  - object: picture frame
    'on': bedroom_bed
    offset_m: [0.75, -0.45]
    object_height_m: 0.2
  - object: tissue box
    'on': bedroom_nightstand
    offset_m: [-0.1, -0.05]
    object_height_m: 0.12
  - object: plant
    'on': bedroom_dresser
    offset_m: [0.25, -0.15]
    object_height_m: 0.35
  - object: vase
    'on': guest_room_nightstand_2
    offset_m: [0.1, 0.0]
    object_height_m: 0.3
