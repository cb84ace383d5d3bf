# A generated home: python -m scenarios.homes.generate --seed 7
# home 0, sub-seed '7:0:0'; layout: open.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_7_0
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 2.8, y_m: 5.01, yaw_rad: -0.2494}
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
    polygon_m: [[0.0, 0.0], [4.75, 0.0], [4.75, 3.01], [0.0, 3.01]]
  - id: living_room
    names: [lounge, living room, sitting room]
    polygon_m: [[0.0, 3.01], [4.75, 3.01], [4.75, 6.65], [0.0, 6.65]]
doors:
  - id: bedroom_living_room_door
    between: [bedroom, living_room]
    wall_y_m: 3.01
    x_from_m: 1.4
    x_to_m: 2.3
furniture:
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [3.73, 1.74]
    size_m: [2.0, 1.55]
    front_yaw_rad: 3.1416
  - id: bedroom_nightstand
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [4.53, 2.765]
    size_m: [0.4, 0.4]
    front_yaw_rad: 3.1416
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [0.245, 1.08]
    size_m: [0.45, 1.0]
    front_yaw_rad: 0.0
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [1.62, 6.155]
    size_m: [1.95, 0.95]
    front_yaw_rad: -1.5708
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [1.62, 5.055]
    size_m: [1.05, 0.45]
    front_yaw_rad: -1.5708
  - id: living_room_end_table
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [0.32, 6.405]
    size_m: [0.55, 0.45]
    front_yaw_rad: -1.5708
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [3.71, 3.255]
    size_m: [1.3, 0.45]
    front_yaw_rad: 1.5708
  - id: living_room_armchair
    room: living_room
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [0.395, 3.47]
    size_m: [0.75, 0.85]
    front_yaw_rad: 0.0
scenarios:
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': living_room_tv_stand
    offset_m: [-0.1, 0.05]
    object_height_m: 0.04
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': living_room_end_table
    offset_m: [-0.1, -0.15]
    object_height_m: 0.03
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': living_room_coffee_table
    offset_m: [0.35, -0.15]
    object_height_m: 0.03
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': bedroom_dresser
    offset_m: [0.1, 0.05]
    object_height_m: 0.03
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': bedroom_nightstand
    offset_m: [0.0, -0.05]
    object_height_m: 0.02
distractors:
  - object: bowl
    'on': bedroom_bed
    offset_m: [0.85, 0.45]
    object_height_m: 0.08
