# A generated home: python -m scenarios.homes.generate --seed 1
# home 19, sub-seed '1:19:0'; layout: hallway north-south.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_1_19
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: -2.75, y_m: 4.75, yaw_rad: -1.1172}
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
    polygon_m: [[0.0, 0.0], [1.95, 0.0], [1.95, 7.75], [0.0, 7.75]]
  - id: bedroom
    names: [bedroom, bed room]
    polygon_m: [[-3.8, 0.0], [0.0, 0.0], [0.0, 4.05], [-3.8, 4.05]]
  - id: living_room
    names: [living room, lounge, sitting room]
    polygon_m: [[-4.45, 4.05], [0.0, 4.05], [0.0, 7.75], [-4.45, 7.75]]
doors:
  - id: bedroom_door
    between: [hallway, bedroom]
    wall_x_m: 0.0
    y_from_m: 0.6
    y_to_m: 1.45
  - id: living_room_door
    between: [hallway, living_room]
    wall_x_m: 0.0
    y_from_m: 5.3
    y_to_m: 6.25
  - id: bedroom_living_room_door
    between: [bedroom, living_room]
    wall_y_m: 4.05
    x_from_m: -2.45
    x_to_m: -1.6
furniture:
  - id: hallway_console_table
    room: hallway
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [1.78, 3.36]
    size_m: [0.3, 1.1]
    front_yaw_rad: 3.1416
  - id: hallway_bookshelf
    room: hallway
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [1.37, 7.555]
    size_m: [1.0, 0.35]
    front_yaw_rad: -1.5708
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [-2.78, 1.53]
    size_m: [2.0, 1.65]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-3.58, 2.655]
    size_m: [0.4, 0.5]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-3.58, 0.405]
    size_m: [0.4, 0.5]
    front_yaw_rad: 0.0
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [-0.27, 3.2]
    size_m: [0.5, 1.25]
    front_yaw_rad: 3.1416
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [-2.36, 7.28]
    size_m: [2.2, 0.9]
    front_yaw_rad: -1.5708
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [-2.36, 6.18]
    size_m: [1.05, 0.5]
    front_yaw_rad: -1.5708
  - id: living_room_end_table
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [-0.96, 7.455]
    size_m: [0.5, 0.55]
    front_yaw_rad: -1.5708
scenarios:
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': living_room_coffee_table
    offset_m: [0.25, 0.1]
    object_height_m: 0.05
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': hallway_console_table
    offset_m: [0.05, 0.3]
    object_height_m: 0.04
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': living_room_end_table
    offset_m: [-0.15, -0.15]
    object_height_m: 0.03
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': bedroom_nightstand_2
    offset_m: [0.0, 0.15]
    object_height_m: 0.02
distractors:
  - object: bowl
    'on': bedroom_bed
    offset_m: [-0.6, -0.35]
    object_height_m: 0.08
  - object: plant
    'on': bedroom_dresser
    offset_m: [-0.1, -0.2]
    object_height_m: 0.35
