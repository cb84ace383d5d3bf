# A generated home: python -m scenarios.homes.generate --seed 1
# home 18, sub-seed '1:18:1'; layout: hallway east-west.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_1_18
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 8.25, y_m: -0.85, yaw_rad: -2.0681}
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
    polygon_m: [[0.0, 0.0], [9.25, 0.0], [9.25, 1.55], [0.0, 1.55]]
  - id: bedroom
    names: [bedroom, master bedroom]
    polygon_m: [[0.0, -4.55], [4.45, -4.55], [4.45, 0.0], [0.0, 0.0]]
  - id: living_room
    names: [living room, lounge, sitting room]
    polygon_m: [[4.45, -4.15], [9.25, -4.15], [9.25, 0.0], [4.45, 0.0]]
doors:
  - id: bedroom_door
    between: [hallway, bedroom]
    wall_y_m: 0.0
    x_from_m: 2.05
    x_to_m: 2.95
  - id: living_room_door
    between: [hallway, living_room]
    wall_y_m: 0.0
    x_from_m: 7.8
    x_to_m: 8.65
furniture:
  - id: hallway_console_table
    room: hallway
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [0.195, 0.71]
    size_m: [0.35, 1.2]
    front_yaw_rad: 0.0
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [1.89, -3.48]
    size_m: [1.55, 2.1]
    front_yaw_rad: 1.5708
  - id: bedroom_nightstand
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [2.94, -4.33]
    size_m: [0.45, 0.4]
    front_yaw_rad: 1.5708
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [0.245, -1.14]
    size_m: [0.45, 1.4]
    front_yaw_rad: 0.0
  - id: bedroom_armchair
    room: bedroom
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [4.03, -1.82]
    size_m: [0.8, 0.75]
    front_yaw_rad: 3.1416
  - id: bedroom_side_table
    room: bedroom
    category: side table
    names: [side table, small table, little table, table]
    center_m: [4.205, -1.17]
    size_m: [0.45, 0.45]
    front_yaw_rad: 3.1416
  - id: bedroom_bookshelf
    room: bedroom
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [4.255, -4.02]
    size_m: [0.35, 0.9]
    front_yaw_rad: 3.1416
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [8.755, -2.9]
    size_m: [0.95, 1.8]
    front_yaw_rad: 3.1416
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [7.655, -2.9]
    size_m: [0.45, 0.95]
    front_yaw_rad: 3.1416
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [4.695, -3.32]
    size_m: [0.45, 1.6]
    front_yaw_rad: 0.0
  - id: living_room_console_table
    room: living_room
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [4.62, -0.74]
    size_m: [0.3, 1.1]
    front_yaw_rad: 0.0
scenarios:
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': living_room_console_table
    offset_m: [0.0, 0.2]
    object_height_m: 0.04
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': living_room_coffee_table
    offset_m: [0.05, 0.25]
    object_height_m: 0.02
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': bedroom_bed
    offset_m: [0.6, 0.65]
    object_height_m: 0.1
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': bedroom_dresser
    offset_m: [0.1, -0.4]
    object_height_m: 0.03
distractors:
  - object: picture frame
    'on': bedroom_nightstand
    offset_m: [0.0, 0.05]
    object_height_m: 0.2
  - object: lamp
    'on': living_room_tv_stand
    offset_m: [0.1, 0.45]
    object_height_m: 0.45
  - object: vase
    'on': bedroom_side_table
    offset_m: [0.05, 0.15]
    object_height_m: 0.3
