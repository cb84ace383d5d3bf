# A generated home: python -m scenarios.homes.generate --seed 9
# home 0, sub-seed '9:0:2'; layout: hallway north-south.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_9_0
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 1.0, y_m: 7.4, yaw_rad: -1.5725}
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
    names: [hallway, hall, corridor]
    polygon_m: [[0.0, 0.0], [1.75, 0.0], [1.75, 9.1], [0.0, 9.1]]
  - id: living_room
    names: [living room, lounge, sitting room]
    polygon_m: [[-4.3, 0.0], [0.0, 0.0], [0.0, 5.15], [-4.3, 5.15]]
  - id: guest_room
    names: [guest room, spare bedroom, second bedroom]
    polygon_m: [[1.75, 0.0], [4.85, 0.0], [4.85, 3.15], [1.75, 3.15]]
  - id: dining_room
    names: [dining room, dining area]
    polygon_m: [[-3.8, 5.15], [0.0, 5.15], [0.0, 9.100000000000001], [-3.8, 9.100000000000001]]
  - id: bedroom
    names: [bedroom, sleeping room]
    polygon_m: [[1.75, 3.15], [4.95, 3.15], [4.95, 6.85], [1.75, 6.85]]
doors:
  - id: living_room_door
    between: [hallway, living_room]
    wall_x_m: 0.0
    y_from_m: 1.75
    y_to_m: 2.75
  - id: guest_room_door
    between: [hallway, guest_room]
    wall_x_m: 1.75
    y_from_m: 1.95
    y_to_m: 2.9
  - id: dining_room_door
    between: [hallway, dining_room]
    wall_x_m: 0.0
    y_from_m: 6.4
    y_to_m: 7.3
  - id: bedroom_door
    between: [hallway, bedroom]
    wall_x_m: 1.75
    y_from_m: 3.95
    y_to_m: 4.9
  - id: guest_room_bedroom_door
    between: [guest_room, bedroom]
    wall_y_m: 3.15
    x_from_m: 2.85
    x_to_m: 3.65
furniture:
  - id: hallway_console_table
    room: hallway
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [0.68, 8.93]
    size_m: [1.15, 0.3]
    front_yaw_rad: -1.5708
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [-3.855, 2.75]
    size_m: [0.85, 2.1]
    front_yaw_rad: 0.0
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [-2.78, 2.75]
    size_m: [0.5, 1.15]
    front_yaw_rad: 0.0
  - id: living_room_end_table
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [-4.03, 1.425]
    size_m: [0.5, 0.45]
    front_yaw_rad: 0.0
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [-0.245, 4.42]
    size_m: [0.45, 1.4]
    front_yaw_rad: 3.1416
  - id: living_room_armchair
    room: living_room
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [-1.36, 0.395]
    size_m: [0.85, 0.75]
    front_yaw_rad: 1.5708
  - id: living_room_side_table
    room: living_room
    category: side table
    names: [side table, small table, little table, table]
    center_m: [-0.635, 0.245]
    size_m: [0.5, 0.45]
    front_yaw_rad: 1.5708
  - id: living_room_bookshelf
    room: living_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [-1.56, 4.98]
    size_m: [0.8, 0.3]
    front_yaw_rad: -1.5708
  - id: living_room_console_table
    room: living_room
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [-3.17, 0.195]
    size_m: [0.95, 0.35]
    front_yaw_rad: 1.5708
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [3.83, 0.95]
    size_m: [2.0, 0.9]
    front_yaw_rad: 3.1416
  - id: guest_room_nightstand_1
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [4.605, 1.65]
    size_m: [0.45, 0.4]
    front_yaw_rad: 3.1416
  - id: guest_room_nightstand_2
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [4.605, 0.25]
    size_m: [0.45, 0.4]
    front_yaw_rad: 3.1416
  - id: guest_room_dresser
    room: guest_room
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [1.995, 0.74]
    size_m: [0.45, 1.2]
    front_yaw_rad: 0.0
  - id: dining_room_dining_table
    room: dining_room
    category: dining table
    names: [dining table, table, kitchen table]
    center_m: [-2.11, 6.93]
    size_m: [1.4, 0.8]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_1
    room: dining_room
    category: chair
    names: [chair]
    center_m: [-2.46, 6.23]
    size_m: [0.45, 0.5]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_2
    room: dining_room
    category: chair
    names: [chair]
    center_m: [-2.46, 7.63]
    size_m: [0.45, 0.5]
    front_yaw_rad: -1.5708
  - id: dining_room_chair_3
    room: dining_room
    category: chair
    names: [chair]
    center_m: [-1.76, 6.23]
    size_m: [0.45, 0.5]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_4
    room: dining_room
    category: chair
    names: [chair]
    center_m: [-1.76, 7.63]
    size_m: [0.45, 0.5]
    front_yaw_rad: -1.5708
  - id: dining_room_sideboard
    room: dining_room
    category: sideboard
    names: [sideboard, buffet, credenza]
    center_m: [-1.46, 8.855]
    size_m: [1.35, 0.45]
    front_yaw_rad: -1.5708
  - id: dining_room_bookshelf
    room: dining_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [-3.63, 7.17]
    size_m: [0.3, 1.05]
    front_yaw_rad: 0.0
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [3.88, 5.92]
    size_m: [2.1, 1.8]
    front_yaw_rad: 3.1416
  - id: bedroom_nightstand
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [4.73, 4.745]
    size_m: [0.4, 0.45]
    front_yaw_rad: 3.1416
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [1.995, 6.24]
    size_m: [0.45, 1.05]
    front_yaw_rad: 0.0
scenarios:
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': bedroom_dresser
    offset_m: [-0.15, 0.0]
    object_height_m: 0.05
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': guest_room_dresser
    offset_m: [0.1, -0.35]
    object_height_m: 0.03
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': dining_room_sideboard
    offset_m: [0.3, 0.0]
    object_height_m: 0.04
distractors:
  - object: picture frame
    'on': guest_room_nightstand_2
    offset_m: [0.05, 0.05]
    object_height_m: 0.2
  - object: vase
    'on': living_room_console_table
    offset_m: [-0.3, 0.1]
    object_height_m: 0.3
