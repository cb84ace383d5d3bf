# A generated home: python -m scenarios.homes.generate --seed 11
# home 0, sub-seed '11:0:0'; layout: hallway north-south.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_11_0
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 0.8, y_m: 8.8, yaw_rad: -2.9125}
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
    polygon_m: [[0.0, 0.0], [1.55, 0.0], [1.55, 9.4], [0.0, 9.4]]
  - id: living_room
    names: [lounge, living room, sitting room]
    polygon_m: [[-4.65, 0.0], [0.0, 0.0], [0.0, 5.35], [-4.65, 5.35]]
  - id: dining_room
    names: [dining room, diner, eating area]
    polygon_m: [[-3.3, 5.35], [0.0, 5.35], [0.0, 9.399999999999999], [-3.3, 9.399999999999999]]
doors:
  - id: living_room_door
    between: [hallway, living_room]
    wall_x_m: 0.0
    y_from_m: 1.45
    y_to_m: 2.35
  - id: dining_room_door
    between: [hallway, dining_room]
    wall_x_m: 0.0
    y_from_m: 8.25
    y_to_m: 9.05
furniture:
  - id: hallway_console_table
    room: hallway
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [0.195, 5.23]
    size_m: [0.35, 1.1]
    front_yaw_rad: 0.0
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [-2.27, 0.495]
    size_m: [2.1, 0.95]
    front_yaw_rad: 1.5708
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [-2.27, 1.595]
    size_m: [1.2, 0.45]
    front_yaw_rad: 1.5708
  - id: living_room_end_table
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [-0.895, 0.245]
    size_m: [0.55, 0.45]
    front_yaw_rad: 1.5708
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [-2.27, 5.105]
    size_m: [1.25, 0.45]
    front_yaw_rad: -1.5708
  - id: dining_room_dining_table
    room: dining_room
    category: dining table
    names: [dining table, table, kitchen table]
    center_m: [-1.5, 7.12]
    size_m: [1.6, 0.9]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_1
    room: dining_room
    category: chair
    names: [chair]
    center_m: [-1.9, 6.37]
    size_m: [0.45, 0.5]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_2
    room: dining_room
    category: chair
    names: [chair]
    center_m: [-1.9, 7.87]
    size_m: [0.45, 0.5]
    front_yaw_rad: -1.5708
  - id: dining_room_chair_3
    room: dining_room
    category: chair
    names: [chair]
    center_m: [-1.1, 6.37]
    size_m: [0.45, 0.5]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_4
    room: dining_room
    category: chair
    names: [chair]
    center_m: [-1.1, 7.87]
    size_m: [0.45, 0.5]
    front_yaw_rad: -1.5708
  - id: dining_room_sideboard
    room: dining_room
    category: sideboard
    names: [sideboard, buffet, credenza]
    center_m: [-2.11, 9.155]
    size_m: [1.25, 0.45]
    front_yaw_rad: -1.5708
scenarios:
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': hallway_console_table
    offset_m: [0.05, 0.2]
    object_height_m: 0.03
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': living_room_end_table
    offset_m: [-0.1, 0.05]
    object_height_m: 0.03
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': living_room_coffee_table
    offset_m: [0.5, 0.05]
    object_height_m: 0.05
distractors:
  - object: plant
    'on': living_room_tv_stand
    offset_m: [-0.5, 0.0]
    object_height_m: 0.35
  - object: lamp
    'on': dining_room_dining_table
    offset_m: [0.25, -0.25]
    object_height_m: 0.45
  - object: tissue box
    'on': dining_room_sideboard
    offset_m: [-0.05, 0.05]
    object_height_m: 0.12
