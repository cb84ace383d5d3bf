# A generated home: python -m scenarios.homes.generate --seed 2
# home 1, sub-seed '2:1:0'; layout: hallway north-south.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_2_1
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 1.0, y_m: 1.7, yaw_rad: 1.6707}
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
    polygon_m: [[0.0, 0.0], [2.0, 0.0], [2.0, 11.7], [0.0, 11.7]]
  - id: bedroom
    names: [bedroom, bed room]
    polygon_m: [[-3.95, 0.0], [0.0, 0.0], [0.0, 3.7], [-3.95, 3.7]]
  - id: guest_room
    names: [spare bedroom, guest room]
    polygon_m: [[-3.95, 3.7], [0.0, 3.7], [0.0, 7.15], [-3.95, 7.15]]
  - id: dining_room
    names: [dining room, dining area]
    polygon_m: [[-3.25, 7.15], [0.0, 7.15], [0.0, 11.7], [-3.25, 11.7]]
doors:
  - id: bedroom_door
    between: [hallway, bedroom]
    wall_x_m: 0.0
    y_from_m: 2.35
    y_to_m: 3.2
  - id: guest_room_door
    between: [hallway, guest_room]
    wall_x_m: 0.0
    y_from_m: 3.85
    y_to_m: 4.7
  - id: dining_room_door
    between: [hallway, dining_room]
    wall_x_m: 0.0
    y_from_m: 10.4
    y_to_m: 11.3
  - id: bedroom_guest_room_door
    between: [bedroom, guest_room]
    wall_y_m: 3.7
    x_from_m: -1.95
    x_to_m: -0.95
furniture:
  - id: hallway_console_table
    room: hallway
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [1.805, 6.19]
    size_m: [0.35, 1.05]
    front_yaw_rad: 3.1416
  - id: hallway_bookshelf
    room: hallway
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [0.76, 0.195]
    size_m: [0.8, 0.35]
    front_yaw_rad: 1.5708
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [-2.11, 1.02]
    size_m: [1.75, 2.0]
    front_yaw_rad: 1.5708
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-0.96, 0.245]
    size_m: [0.45, 0.45]
    front_yaw_rad: 1.5708
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-3.26, 0.245]
    size_m: [0.45, 0.45]
    front_yaw_rad: 1.5708
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [-3.705, 3.1]
    size_m: [0.45, 1.0]
    front_yaw_rad: 0.0
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [-2.88, 5.9]
    size_m: [2.1, 1.5]
    front_yaw_rad: 0.0
  - id: guest_room_nightstand_1
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-3.73, 6.9]
    size_m: [0.4, 0.4]
    front_yaw_rad: 0.0
  - id: guest_room_nightstand_2
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-3.73, 4.9]
    size_m: [0.4, 0.4]
    front_yaw_rad: 0.0
  - id: guest_room_desk
    room: guest_room
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [-0.32, 6.39]
    size_m: [0.6, 1.4]
    front_yaw_rad: 3.1416
  - id: guest_room_chair
    room: guest_room
    category: chair
    names: [chair]
    center_m: [-0.945, 6.39]
    size_m: [0.45, 0.45]
    front_yaw_rad: 0.0
  - id: dining_room_dining_table
    room: dining_room
    category: dining table
    names: [dining table, table, kitchen table]
    center_m: [-1.62, 9.43]
    size_m: [0.9, 1.45]
    front_yaw_rad: 0.0
  - id: dining_room_chair_1
    room: dining_room
    category: chair
    names: [chair]
    center_m: [-2.345, 9.067]
    size_m: [0.45, 0.5]
    front_yaw_rad: 0.0
  - id: dining_room_chair_2
    room: dining_room
    category: chair
    names: [chair]
    center_m: [-0.895, 9.067]
    size_m: [0.45, 0.5]
    front_yaw_rad: 3.1416
  - id: dining_room_chair_3
    room: dining_room
    category: chair
    names: [chair]
    center_m: [-2.345, 9.793]
    size_m: [0.45, 0.5]
    front_yaw_rad: 0.0
  - id: dining_room_chair_4
    room: dining_room
    category: chair
    names: [chair]
    center_m: [-0.895, 9.793]
    size_m: [0.45, 0.5]
    front_yaw_rad: 3.1416
  - id: dining_room_sideboard
    room: dining_room
    category: sideboard
    names: [sideboard, buffet, credenza]
    center_m: [-0.77, 7.395]
    size_m: [1.35, 0.45]
    front_yaw_rad: 1.5708
scenarios:
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': dining_room_dining_table
    offset_m: [-0.15, -0.3]
    object_height_m: 0.04
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': bedroom_dresser
    offset_m: [-0.05, -0.1]
    object_height_m: 0.05
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': guest_room_desk
    offset_m: [0.15, 0.6]
    object_height_m: 0.03
distractors:
  - object: plant
    'on': guest_room_nightstand_2
    offset_m: [0.05, 0.05]
    object_height_m: 0.35
  - object: picture frame
    'on': hallway_console_table
    offset_m: [0.05, 0.35]
    object_height_m: 0.2
  - object: bowl
    'on': bedroom_nightstand_1
    offset_m: [0.05, -0.1]
    object_height_m: 0.08
  - object: lamp
    'on': bedroom_nightstand_2
    offset_m: [0.05, 0.0]
    object_height_m: 0.45
