# A generated home: python -m scenarios.homes.generate --seed 20
# home 3, sub-seed '20:3:0'; layout: hallway east-west.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_20_3
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 6.2, y_m: 0.5, yaw_rad: 0.2392}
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
    polygon_m: [[0.0, 0.0], [7.95, 0.0], [7.95, 1.6], [0.0, 1.6]]
  - id: living_room
    names: [living room, lounge, sitting room]
    polygon_m: [[0.0, -4.95], [3.8, -4.95], [3.8, 0.0], [0.0, 0.0]]
  - id: kitchen
    names: [kitchen]
    polygon_m: [[3.8, -4.55], [7.95, -4.55], [7.95, 0.0], [3.8, 0.0]]
  - id: bedroom
    names: [bedroom, master bedroom]
    polygon_m: [[0.0, 1.6], [3.5, 1.6], [3.5, 5.699999999999999], [0.0, 5.699999999999999]]
doors:
  - id: living_room_door
    between: [hallway, living_room]
    wall_y_m: 0.0
    x_from_m: 0.5
    x_to_m: 1.35
  - id: kitchen_door
    between: [hallway, kitchen]
    wall_y_m: 0.0
    x_from_m: 5.6
    x_to_m: 6.6
  - id: bedroom_door
    between: [hallway, bedroom]
    wall_y_m: 1.6
    x_from_m: 0.55
    x_to_m: 1.4
furniture:
  - id: hallway_console_table
    room: hallway
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [3.46, 0.195]
    size_m: [0.9, 0.35]
    front_yaw_rad: 1.5708
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [0.495, -2.73]
    size_m: [0.95, 1.95]
    front_yaw_rad: 0.0
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [1.67, -2.73]
    size_m: [0.6, 1.2]
    front_yaw_rad: 0.0
  - id: living_room_armchair
    room: living_room
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [3.405, -1.44]
    size_m: [0.75, 0.85]
    front_yaw_rad: 3.1416
  - id: living_room_side_table
    room: living_room
    category: side table
    names: [side table, small table, little table, table]
    center_m: [3.53, -0.74]
    size_m: [0.5, 0.45]
    front_yaw_rad: 3.1416
  - id: living_room_bookshelf
    room: living_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [1.93, -4.78]
    size_m: [0.8, 0.3]
    front_yaw_rad: 1.5708
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [4.815, -4.23]
    size_m: [0.6, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_counter
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [5.61, -4.23]
    size_m: [0.95, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_sink
    room: kitchen
    category: sink
    names: [sink, kitchen sink]
    center_m: [6.53, -4.23]
    size_m: [0.85, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [7.35, -4.205]
    size_m: [0.75, 0.65]
    front_yaw_rad: 1.5708
  - id: kitchen_island
    room: kitchen
    category: island
    names: [island, kitchen island, counter]
    center_m: [5.88, -2.27]
    size_m: [1.65, 0.8]
    front_yaw_rad: 1.5708
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [1.48, 4.655]
    size_m: [1.6, 2.05]
    front_yaw_rad: -1.5708
  - id: bedroom_nightstand
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [0.405, 5.48]
    size_m: [0.45, 0.4]
    front_yaw_rad: -1.5708
scenarios:
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': living_room_coffee_table
    offset_m: [0.15, 0.5]
    object_height_m: 0.1
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': bedroom_bed
    offset_m: [-0.35, 0.25]
    object_height_m: 0.03
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': bedroom_nightstand
    offset_m: [-0.1, -0.1]
    object_height_m: 0.05
distractors:
  - object: vase
    'on': kitchen_island
    offset_m: [0.25, -0.05]
    object_height_m: 0.3
  - object: bowl
    'on': kitchen_counter
    offset_m: [-0.3, 0.1]
    object_height_m: 0.08
  - object: tissue box
    'on': living_room_side_table
    offset_m: [-0.1, 0.1]
    object_height_m: 0.12
