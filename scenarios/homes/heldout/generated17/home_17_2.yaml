# A generated home: python -m scenarios.homes.generate --seed 17
# home 2, sub-seed '17:2:0'; layout: hallway north-south.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_17_2
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 0.7, y_m: 6.2, yaw_rad: -2.3907}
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
    polygon_m: [[0.0, 0.0], [1.55, 0.0], [1.55, 9.55], [0.0, 9.55]]
  - id: bedroom
    names: [bedroom, sleeping room]
    polygon_m: [[-4.6, 0.0], [0.0, 0.0], [0.0, 4.2], [-4.6, 4.2]]
  - id: living_room
    names: [sitting room, living room, lounge]
    polygon_m: [[-4.55, 4.2], [0.0, 4.2], [0.0, 9.55], [-4.55, 9.55]]
  - id: dining_room
    names: [dining room, diner, eating area]
    polygon_m: [[1.55, 0.0], [5.05, 0.0], [5.05, 3.95], [1.55, 3.95]]
doors:
  - id: bedroom_door
    between: [hallway, bedroom]
    wall_x_m: 0.0
    y_from_m: 2.25
    y_to_m: 3.25
  - id: living_room_door
    between: [hallway, living_room]
    wall_x_m: 0.0
    y_from_m: 6.5
    y_to_m: 7.3
  - id: dining_room_door
    between: [hallway, dining_room]
    wall_x_m: 1.55
    y_from_m: 1.15
    y_to_m: 2.1
furniture:
  - id: hallway_console_table
    room: hallway
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [0.62, 0.17]
    size_m: [1.15, 0.3]
    front_yaw_rad: 1.5708
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [-3.58, 2.46]
    size_m: [2.0, 1.65]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-4.355, 3.585]
    size_m: [0.45, 0.5]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-4.355, 1.335]
    size_m: [0.45, 0.5]
    front_yaw_rad: 0.0
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [-1.79, 0.245]
    size_m: [1.05, 0.45]
    front_yaw_rad: 1.5708
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [-1.64, 4.645]
    size_m: [2.15, 0.85]
    front_yaw_rad: 1.5708
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [-1.64, 5.72]
    size_m: [1.1, 0.5]
    front_yaw_rad: 1.5708
  - id: living_room_end_table
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [-0.29, 4.495]
    size_m: [0.45, 0.55]
    front_yaw_rad: 1.5708
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [-2.41, 9.33]
    size_m: [1.55, 0.4]
    front_yaw_rad: -1.5708
  - id: living_room_bookshelf
    room: living_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [-4.38, 7.94]
    size_m: [0.3, 0.95]
    front_yaw_rad: 0.0
  - id: living_room_console_table
    room: living_room
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [-4.38, 4.74]
    size_m: [0.3, 0.9]
    front_yaw_rad: 0.0
  - id: dining_room_dining_table
    room: dining_room
    category: dining table
    names: [dining table, table, kitchen table]
    center_m: [3.7, 1.68]
    size_m: [1.4, 0.8]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_1
    room: dining_room
    category: chair
    names: [chair]
    center_m: [3.35, 1.005]
    size_m: [0.5, 0.45]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_2
    room: dining_room
    category: chair
    names: [chair]
    center_m: [3.35, 2.355]
    size_m: [0.5, 0.45]
    front_yaw_rad: -1.5708
  - id: dining_room_chair_3
    room: dining_room
    category: chair
    names: [chair]
    center_m: [4.05, 1.005]
    size_m: [0.5, 0.45]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_4
    room: dining_room
    category: chair
    names: [chair]
    center_m: [4.05, 2.355]
    size_m: [0.5, 0.45]
    front_yaw_rad: -1.5708
  - id: dining_room_sideboard
    room: dining_room
    category: sideboard
    names: [sideboard, buffet, credenza]
    center_m: [2.69, 3.68]
    size_m: [1.4, 0.5]
    front_yaw_rad: -1.5708
scenarios:
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': bedroom_nightstand_1
    offset_m: [0.0, 0.0]
    object_height_m: 0.1
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': living_room_tv_stand
    offset_m: [-0.35, -0.1]
    object_height_m: 0.04
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': dining_room_sideboard
    offset_m: [0.5, 0.1]
    object_height_m: 0.03
distractors:
  - object: vase
    'on': living_room_console_table
    offset_m: [-0.05, 0.2]
    object_height_m: 0.3
  - object: picture frame
    'on': bedroom_bed
    offset_m: [-0.2, -0.7]
    object_height_m: 0.2
  - object: plant
    'on': bedroom_dresser
    offset_m: [0.1, 0.0]
    object_height_m: 0.35
