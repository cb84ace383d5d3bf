# A generated home: python -m scenarios.homes.generate --seed 14
# home 2, sub-seed '14:2:0'; layout: hallway north-south.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_14_2
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: -0.5, y_m: 1.6, yaw_rad: 0.254}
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
    polygon_m: [[0.0, 0.0], [1.55, 0.0], [1.55, 6.85], [0.0, 6.85]]
  - id: bedroom
    names: [bedroom, sleeping room]
    polygon_m: [[-3.5, 0.0], [0.0, 0.0], [0.0, 3.4], [-3.5, 3.4]]
  - id: guest_room
    names: [guest room, spare bedroom, second bedroom]
    polygon_m: [[-3.9, 3.4], [0.0, 3.4], [0.0, 6.85], [-3.9, 6.85]]
doors:
  - id: bedroom_door
    between: [hallway, bedroom]
    wall_x_m: 0.0
    y_from_m: 1.9
    y_to_m: 2.75
  - id: guest_room_door
    between: [hallway, guest_room]
    wall_x_m: 0.0
    y_from_m: 4.05
    y_to_m: 5.0
  - id: bedroom_guest_room_door
    between: [bedroom, guest_room]
    wall_y_m: 3.4
    x_from_m: -1.3
    x_to_m: -0.45
furniture:
  - id: hallway_console_table
    room: hallway
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [1.0, 0.17]
    size_m: [0.9, 0.3]
    front_yaw_rad: 1.5708
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [-2.455, 1.54]
    size_m: [2.05, 1.75]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-3.28, 2.69]
    size_m: [0.4, 0.45]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-3.28, 0.39]
    size_m: [0.4, 0.45]
    front_yaw_rad: 0.0
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [-2.855, 4.93]
    size_m: [2.05, 1.8]
    front_yaw_rad: 0.0
  - id: guest_room_nightstand_1
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-3.655, 6.13]
    size_m: [0.45, 0.5]
    front_yaw_rad: 0.0
  - id: guest_room_nightstand_2
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-3.655, 3.73]
    size_m: [0.45, 0.5]
    front_yaw_rad: 0.0
  - id: guest_room_dresser
    room: guest_room
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [-0.245, 6.21]
    size_m: [0.45, 1.15]
    front_yaw_rad: 3.1416
scenarios:
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': guest_room_nightstand_1
    offset_m: [0.1, 0.0]
    object_height_m: 0.03
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': guest_room_bed
    offset_m: [-0.15, 0.7]
    object_height_m: 0.03
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': bedroom_bed
    offset_m: [0.0, -0.65]
    object_height_m: 0.04
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': hallway_console_table
    offset_m: [0.35, 0.0]
    object_height_m: 0.02
distractors:
  - object: lamp
    'on': guest_room_dresser
    offset_m: [0.05, -0.5]
    object_height_m: 0.45
  - object: picture frame
    'on': bedroom_nightstand_2
    offset_m: [-0.05, -0.05]
    object_height_m: 0.2
  - object: tissue box
    'on': bedroom_nightstand_1
    offset_m: [0.05, 0.0]
    object_height_m: 0.12
