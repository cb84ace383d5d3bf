# A generated home: python -m scenarios.homes.generate --seed 9
# home 1, sub-seed '9:1:0'; layout: open.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_9_1
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 2.0, y_m: 2.8, yaw_rad: -2.6074}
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
    polygon_m: [[0.0, 0.0], [4.65, 0.0], [4.65, 7.6], [0.0, 7.6]]
  - id: bedroom
    names: [bedroom, sleeping room]
    polygon_m: [[4.65, 0.0], [8.3, 0.0], [8.3, 3.84], [4.65, 3.84]]
  - id: guest_room
    names: [second bedroom, spare room, guest room]
    polygon_m: [[4.65, 3.84], [8.3, 3.84], [8.3, 7.6], [4.65, 7.6]]
doors:
  - id: living_room_guest_room_door
    between: [living_room, guest_room]
    wall_x_m: 4.65
    y_from_m: 5.14
    y_to_m: 6.14
  - id: bedroom_guest_room_door
    between: [bedroom, guest_room]
    wall_y_m: 3.84
    x_from_m: 5.75
    x_to_m: 6.75
furniture:
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [1.12, 7.155]
    size_m: [1.85, 0.85]
    front_yaw_rad: -1.5708
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [1.12, 6.03]
    size_m: [1.1, 0.6]
    front_yaw_rad: -1.5708
  - id: living_room_end_table
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [2.345, 7.33]
    size_m: [0.5, 0.5]
    front_yaw_rad: -1.5708
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [2.34, 0.245]
    size_m: [1.55, 0.45]
    front_yaw_rad: 1.5708
  - id: living_room_armchair
    room: living_room
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [4.255, 1.24]
    size_m: [0.75, 0.75]
    front_yaw_rad: 3.1416
  - id: living_room_side_table
    room: living_room
    category: side table
    names: [side table, small table, little table, table]
    center_m: [4.38, 1.89]
    size_m: [0.5, 0.45]
    front_yaw_rad: 3.1416
  - id: living_room_bookshelf
    room: living_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [3.91, 7.405]
    size_m: [0.95, 0.35]
    front_yaw_rad: -1.5708
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [5.695, 1.53]
    size_m: [2.05, 1.75]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [4.87, 2.705]
    size_m: [0.4, 0.5]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [4.87, 0.355]
    size_m: [0.4, 0.5]
    front_yaw_rad: 0.0
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [8.055, 2.2]
    size_m: [0.45, 1.15]
    front_yaw_rad: 3.1416
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [7.255, 6.18]
    size_m: [2.05, 1.75]
    front_yaw_rad: 3.1416
  - id: guest_room_nightstand_1
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [8.055, 7.33]
    size_m: [0.45, 0.45]
    front_yaw_rad: 3.1416
  - id: guest_room_nightstand_2
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [8.055, 5.03]
    size_m: [0.45, 0.45]
    front_yaw_rad: 3.1416
scenarios:
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': bedroom_nightstand_2
    offset_m: [0.05, -0.1]
    object_height_m: 0.03
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': bedroom_nightstand_1
    offset_m: [0.05, 0.0]
    object_height_m: 0.04
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': guest_room_bed
    offset_m: [0.15, -0.15]
    object_height_m: 0.03
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': living_room_end_table
    offset_m: [0.0, -0.1]
    object_height_m: 0.02
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': living_room_coffee_table
    offset_m: [-0.2, 0.05]
    object_height_m: 0.04
distractors:
  - object: bowl
    'on': bedroom_bed
    offset_m: [0.55, -0.8]
    object_height_m: 0.08
  - object: picture frame
    'on': living_room_side_table
    offset_m: [0.0, 0.1]
    object_height_m: 0.2
  - object: vase
    'on': bedroom_dresser
    offset_m: [0.05, -0.4]
    object_height_m: 0.3
