# A generated home: python -m scenarios.homes.generate --seed 5
# home 3, sub-seed '5:3:0'; layout: hallway north-south.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_5_3
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 1.2, y_m: 1.8, yaw_rad: -2.9784}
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
    polygon_m: [[0.0, 0.0], [1.8, 0.0], [1.8, 7.55], [0.0, 7.55]]
  - id: living_room
    names: [family room, living room, den]
    polygon_m: [[-4.95, 0.0], [0.0, 0.0], [0.0, 4.2], [-4.95, 4.2]]
  - id: bedroom
    names: [bedroom, sleeping room]
    polygon_m: [[-3.55, 4.2], [0.0, 4.2], [0.0, 7.550000000000001], [-3.55, 7.550000000000001]]
doors:
  - id: living_room_door
    between: [hallway, living_room]
    wall_x_m: 0.0
    y_from_m: 0.6
    y_to_m: 1.6
  - id: bedroom_door
    between: [hallway, bedroom]
    wall_x_m: 0.0
    y_from_m: 5.05
    y_to_m: 6.0
furniture:
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [-1.67, 3.73]
    size_m: [2.1, 0.9]
    front_yaw_rad: -1.5708
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [-1.67, 2.655]
    size_m: [0.95, 0.45]
    front_yaw_rad: -1.5708
  - id: living_room_end_table
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [-0.345, 3.93]
    size_m: [0.45, 0.5]
    front_yaw_rad: -1.5708
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [-2.66, 0.22]
    size_m: [1.25, 0.4]
    front_yaw_rad: 1.5708
  - id: living_room_console_table
    room: living_room
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [-4.755, 2.2]
    size_m: [0.35, 1.15]
    front_yaw_rad: 0.0
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [-2.505, 5.42]
    size_m: [2.05, 1.4]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-3.305, 4.445]
    size_m: [0.45, 0.45]
    front_yaw_rad: 0.0
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [-1.85, 7.305]
    size_m: [1.15, 0.45]
    front_yaw_rad: -1.5708
scenarios:
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': living_room_end_table
    offset_m: [-0.05, -0.05]
    object_height_m: 0.03
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': bedroom_dresser
    offset_m: [-0.1, 0.0]
    object_height_m: 0.04
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': living_room_tv_stand
    offset_m: [0.3, 0.0]
    object_height_m: 0.03
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': bedroom_nightstand
    offset_m: [0.1, -0.1]
    object_height_m: 0.04
distractors:
  - object: plant
    'on': bedroom_bed
    offset_m: [-0.15, -0.3]
    object_height_m: 0.35
  - object: tissue box
    'on': living_room_console_table
    offset_m: [0.1, 0.1]
    object_height_m: 0.12
  - object: lamp
    'on': living_room_coffee_table
    offset_m: [-0.2, -0.15]
    object_height_m: 0.45
