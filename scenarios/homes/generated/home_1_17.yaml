# A generated home: python -m scenarios.homes.generate --seed 1
# home 17, sub-seed '1:17:0'; layout: hallway north-south.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_1_17
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: -3.3, y_m: 1.6, yaw_rad: -1.0841}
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
    polygon_m: [[0.0, 0.0], [1.7, 0.0], [1.7, 4.45], [0.0, 4.45]]
  - id: bedroom
    names: [bedroom, master bedroom]
    polygon_m: [[-4.5, 0.0], [0.0, 0.0], [0.0, 4.45], [-4.5, 4.45]]
  - id: guest_room
    names: [spare bedroom, guest room]
    polygon_m: [[1.7, 0.0], [5.5, 0.0], [5.5, 3.65], [1.7, 3.65]]
doors:
  - id: bedroom_door
    between: [hallway, bedroom]
    wall_x_m: 0.0
    y_from_m: 1.65
    y_to_m: 2.45
  - id: guest_room_door
    between: [hallway, guest_room]
    wall_x_m: 1.7
    y_from_m: 1.7
    y_to_m: 2.55
furniture:
  - id: hallway_console_table
    room: hallway
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [0.195, 3.7]
    size_m: [0.35, 1.1]
    front_yaw_rad: 0.0
  - id: hallway_bookshelf
    room: hallway
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [0.63, 0.17]
    size_m: [1.15, 0.3]
    front_yaw_rad: 1.5708
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [-3.15, 3.405]
    size_m: [1.6, 2.05]
    front_yaw_rad: -1.5708
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-2.1, 4.205]
    size_m: [0.4, 0.45]
    front_yaw_rad: -1.5708
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-4.2, 4.205]
    size_m: [0.4, 0.45]
    front_yaw_rad: -1.5708
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [-0.73, 4.18]
    size_m: [1.0, 0.5]
    front_yaw_rad: -1.5708
  - id: bedroom_bookshelf
    room: bedroom
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [-0.73, 0.17]
    size_m: [0.9, 0.3]
    front_yaw_rad: 1.5708
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [4.48, 1.33]
    size_m: [2.0, 0.95]
    front_yaw_rad: 3.1416
  - id: guest_room_nightstand_1
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [5.28, 2.055]
    size_m: [0.4, 0.4]
    front_yaw_rad: 3.1416
  - id: guest_room_nightstand_2
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [5.28, 0.605]
    size_m: [0.4, 0.4]
    front_yaw_rad: 3.1416
  - id: guest_room_dresser
    room: guest_room
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [3.5, 3.38]
    size_m: [1.25, 0.5]
    front_yaw_rad: -1.5708
  - id: guest_room_armchair
    room: guest_room
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [2.12, 0.44]
    size_m: [0.8, 0.75]
    front_yaw_rad: 0.0
scenarios:
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': guest_room_nightstand_2
    offset_m: [-0.05, 0.0]
    object_height_m: 0.03
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': guest_room_dresser
    offset_m: [0.0, 0.0]
    object_height_m: 0.03
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': bedroom_bed
    offset_m: [0.35, 0.45]
    object_height_m: 0.04
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': hallway_console_table
    offset_m: [0.05, 0.2]
    object_height_m: 0.04
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': guest_room_nightstand_1
    offset_m: [0.0, -0.05]
    object_height_m: 0.1
distractors:
  - object: plant
    'on': guest_room_bed
    offset_m: [0.55, 0.35]
    object_height_m: 0.35
  - object: picture frame
    'on': bedroom_nightstand_2
    offset_m: [0.05, -0.05]
    object_height_m: 0.2
  - object: tissue box
    'on': bedroom_nightstand_1
    offset_m: [-0.1, -0.05]
    object_height_m: 0.12
  - object: candle
    'on': bedroom_dresser
    offset_m: [0.35, 0.0]
    object_height_m: 0.12
