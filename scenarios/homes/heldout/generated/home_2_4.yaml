# A generated home: python -m scenarios.homes.generate --seed 2
# home 4, sub-seed '2:4:0'; layout: open.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_2_4
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 6.9, y_m: 1.6, yaw_rad: -1.134}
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
    names: [family room, living room, den]
    polygon_m: [[0.0, 0.0], [4.1, 0.0], [4.1, 7.75], [0.0, 7.75]]
  - id: dining_room
    names: [dining room, diner, eating area]
    polygon_m: [[4.1, 0.0], [7.8, 0.0], [7.8, 7.75], [4.1, 7.75]]
  - id: guest_room
    names: [guest room, spare bedroom, second bedroom]
    polygon_m: [[7.8, 0.0], [11.3, 0.0], [11.3, 4.2], [7.8, 4.2]]
  - id: bedroom
    names: [bedroom, sleeping room]
    polygon_m: [[7.8, 4.2], [11.3, 4.2], [11.3, 7.75], [7.8, 7.75]]
doors:
  - id: dining_room_guest_room_door
    between: [dining_room, guest_room]
    wall_x_m: 7.8
    y_from_m: 0.65
    y_to_m: 1.65
  - id: dining_room_bedroom_door
    between: [dining_room, bedroom]
    wall_x_m: 7.8
    y_from_m: 5.1
    y_to_m: 6.1
  - id: living_room_dining_room_door
    between: [living_room, dining_room]
    wall_x_m: 4.1
    y_from_m: 2.9
    y_to_m: 3.8
furniture:
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [0.495, 2.83]
    size_m: [0.95, 1.8]
    front_yaw_rad: 0.0
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [1.67, 2.83]
    size_m: [0.6, 1.15]
    front_yaw_rad: 0.0
  - id: living_room_end_table
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [0.27, 4.005]
    size_m: [0.5, 0.45]
    front_yaw_rad: 0.0
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [3.855, 6.09]
    size_m: [0.45, 1.6]
    front_yaw_rad: 3.1416
  - id: living_room_armchair
    room: living_room
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [3.705, 1.07]
    size_m: [0.75, 0.75]
    front_yaw_rad: 3.1416
  - id: living_room_side_table
    room: living_room
    category: side table
    names: [side table, small table, little table, table]
    center_m: [3.83, 1.72]
    size_m: [0.5, 0.45]
    front_yaw_rad: 3.1416
  - id: living_room_bookshelf
    room: living_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [1.54, 0.17]
    size_m: [0.9, 0.3]
    front_yaw_rad: 1.5708
  - id: dining_room_dining_table
    room: dining_room
    category: dining table
    names: [dining table, table, kitchen table]
    center_m: [6.35, 3.29]
    size_m: [1.55, 0.8]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_1
    room: dining_room
    category: chair
    names: [chair]
    center_m: [5.962, 2.615]
    size_m: [0.5, 0.45]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_2
    room: dining_room
    category: chair
    names: [chair]
    center_m: [5.962, 3.965]
    size_m: [0.5, 0.45]
    front_yaw_rad: -1.5708
  - id: dining_room_chair_3
    room: dining_room
    category: chair
    names: [chair]
    center_m: [6.737, 2.615]
    size_m: [0.5, 0.45]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_4
    room: dining_room
    category: chair
    names: [chair]
    center_m: [6.737, 3.965]
    size_m: [0.5, 0.45]
    front_yaw_rad: -1.5708
  - id: dining_room_bookshelf
    room: dining_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [4.27, 6.26]
    size_m: [0.3, 1.1]
    front_yaw_rad: 0.0
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [10.04, 3.18]
    size_m: [1.8, 2.0]
    front_yaw_rad: -1.5708
  - id: guest_room_nightstand
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [8.84, 3.955]
    size_m: [0.5, 0.45]
    front_yaw_rad: -1.5708
  - id: guest_room_dresser
    room: guest_room
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [9.6, 0.245]
    size_m: [1.3, 0.45]
    front_yaw_rad: 1.5708
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [10.02, 6.68]
    size_m: [1.6, 2.1]
    front_yaw_rad: -1.5708
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [11.07, 7.53]
    size_m: [0.4, 0.4]
    front_yaw_rad: -1.5708
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [8.97, 7.53]
    size_m: [0.4, 0.4]
    front_yaw_rad: -1.5708
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [9.43, 4.47]
    size_m: [1.05, 0.5]
    front_yaw_rad: 1.5708
scenarios:
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': bedroom_nightstand_1
    offset_m: [0.0, -0.05]
    object_height_m: 0.05
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': living_room_side_table
    offset_m: [0.1, -0.1]
    object_height_m: 0.1
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': bedroom_bed
    offset_m: [0.15, 0.3]
    object_height_m: 0.03
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': guest_room_bed
    offset_m: [0.65, 0.25]
    object_height_m: 0.04
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': living_room_coffee_table
    offset_m: [0.05, 0.0]
    object_height_m: 0.03
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': living_room_end_table
    offset_m: [-0.15, -0.15]
    object_height_m: 0.04
distractors:
  - object: tissue box
    'on': living_room_tv_stand
    offset_m: [0.05, 0.1]
    object_height_m: 0.12
  - object: picture frame
    'on': bedroom_nightstand_2
    offset_m: [-0.1, 0.1]
    object_height_m: 0.2
