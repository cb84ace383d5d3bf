# A generated home: python -m scenarios.homes.generate --seed 13
# home 3, sub-seed '13:3:0'; layout: open.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_13_3
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 6.95, y_m: 7.0, yaw_rad: -1.2006}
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
    polygon_m: [[0.0, 0.0], [4.45, 0.0], [4.45, 4.57], [0.0, 4.57]]
  - id: kitchen
    names: [kitchen]
    polygon_m: [[0.0, 4.57], [4.45, 4.57], [4.45, 8.05], [0.0, 8.05]]
  - id: dining_room
    names: [dining room, diner, eating area]
    polygon_m: [[4.45, 0.0], [8.15, 0.0], [8.15, 8.05], [4.45, 8.05]]
  - id: guest_room
    names: [guest room, spare bedroom, second bedroom]
    polygon_m: [[8.15, 0.0], [13.100000000000001, 0.0], [13.100000000000001, 8.05], [8.15, 8.05]]
doors:
  - id: kitchen_dining_room_door
    between: [kitchen, dining_room]
    wall_x_m: 4.45
    y_from_m: 5.57
    y_to_m: 6.47
  - id: dining_room_guest_room_door
    between: [dining_room, guest_room]
    wall_x_m: 8.15
    y_from_m: 1.55
    y_to_m: 2.55
  - id: bedroom_dining_room_door
    between: [bedroom, dining_room]
    wall_x_m: 4.45
    y_from_m: 2.55
    y_to_m: 3.45
furniture:
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [1.07, 2.24]
    size_m: [2.1, 1.6]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [0.245, 3.29]
    size_m: [0.45, 0.4]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [0.245, 1.19]
    size_m: [0.45, 0.4]
    front_yaw_rad: 0.0
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [3.78, 4.3]
    size_m: [1.15, 0.5]
    front_yaw_rad: -1.5708
  - id: bedroom_armchair
    room: bedroom
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [3.0, 0.42]
    size_m: [0.8, 0.8]
    front_yaw_rad: 1.5708
  - id: bedroom_side_table
    room: bedroom
    category: side table
    names: [side table, small table, little table, table]
    center_m: [3.7, 0.27]
    size_m: [0.5, 0.5]
    front_yaw_rad: 1.5708
  - id: kitchen_counter_1
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [1.39, 7.73]
    size_m: [0.8, 0.6]
    front_yaw_rad: -1.5708
  - id: kitchen_sink
    room: kitchen
    category: sink
    names: [sink, kitchen sink]
    center_m: [2.26, 7.73]
    size_m: [0.9, 0.6]
    front_yaw_rad: -1.5708
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [3.03, 7.73]
    size_m: [0.6, 0.6]
    front_yaw_rad: -1.5708
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [3.7, 7.705]
    size_m: [0.7, 0.65]
    front_yaw_rad: -1.5708
  - id: kitchen_counter_2
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [1.59, 4.89]
    size_m: [1.5, 0.6]
    front_yaw_rad: 1.5708
  - id: dining_room_dining_table
    room: dining_room
    category: dining table
    names: [dining table, table, kitchen table]
    center_m: [6.36, 4.54]
    size_m: [0.8, 1.75]
    front_yaw_rad: 0.0
  - id: dining_room_chair_1
    room: dining_room
    category: chair
    names: [chair]
    center_m: [5.685, 3.957]
    size_m: [0.45, 0.45]
    front_yaw_rad: 0.0
  - id: dining_room_chair_2
    room: dining_room
    category: chair
    names: [chair]
    center_m: [7.035, 3.957]
    size_m: [0.45, 0.45]
    front_yaw_rad: 3.1416
  - id: dining_room_chair_3
    room: dining_room
    category: chair
    names: [chair]
    center_m: [5.685, 4.54]
    size_m: [0.45, 0.45]
    front_yaw_rad: 0.0
  - id: dining_room_chair_4
    room: dining_room
    category: chair
    names: [chair]
    center_m: [7.035, 4.54]
    size_m: [0.45, 0.45]
    front_yaw_rad: 3.1416
  - id: dining_room_chair_5
    room: dining_room
    category: chair
    names: [chair]
    center_m: [5.685, 5.123]
    size_m: [0.45, 0.45]
    front_yaw_rad: 0.0
  - id: dining_room_chair_6
    room: dining_room
    category: chair
    names: [chair]
    center_m: [7.035, 5.123]
    size_m: [0.45, 0.45]
    front_yaw_rad: 3.1416
  - id: dining_room_chair_7
    room: dining_room
    category: chair
    names: [chair]
    center_m: [6.36, 3.39]
    size_m: [0.45, 0.45]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_8
    room: dining_room
    category: chair
    names: [chair]
    center_m: [6.36, 5.69]
    size_m: [0.45, 0.45]
    front_yaw_rad: -1.5708
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [11.46, 1.02]
    size_m: [1.45, 2.0]
    front_yaw_rad: 1.5708
  - id: guest_room_nightstand_1
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [12.485, 0.22]
    size_m: [0.5, 0.4]
    front_yaw_rad: 1.5708
  - id: guest_room_nightstand_2
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [10.435, 0.22]
    size_m: [0.5, 0.4]
    front_yaw_rad: 1.5708
  - id: guest_room_desk
    room: guest_room
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [8.445, 4.52]
    size_m: [0.55, 1.1]
    front_yaw_rad: 0.0
  - id: guest_room_chair
    room: guest_room
    category: chair
    names: [chair]
    center_m: [9.045, 4.52]
    size_m: [0.45, 0.5]
    front_yaw_rad: 3.1416
  - id: guest_room_armchair
    room: guest_room
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [11.58, 7.605]
    size_m: [0.85, 0.85]
    front_yaw_rad: -1.5708
  - id: guest_room_side_table
    room: guest_room
    category: side table
    names: [side table, small table, little table, table]
    center_m: [12.28, 7.805]
    size_m: [0.45, 0.45]
    front_yaw_rad: -1.5708
scenarios:
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': bedroom_dresser
    offset_m: [0.4, 0.05]
    object_height_m: 0.03
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': kitchen_counter_2
    offset_m: [0.1, -0.05]
    object_height_m: 0.03
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': guest_room_nightstand_2
    offset_m: [0.15, 0.05]
    object_height_m: 0.03
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': guest_room_nightstand_1
    offset_m: [-0.1, -0.05]
    object_height_m: 0.04
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': guest_room_bed
    offset_m: [-0.55, 0.55]
    object_height_m: 0.1
distractors:
  - object: plant
    'on': bedroom_bed
    offset_m: [0.75, 0.15]
    object_height_m: 0.35
  - object: picture frame
    'on': kitchen_counter_1
    offset_m: [-0.05, -0.15]
    object_height_m: 0.2
  - object: vase
    'on': guest_room_side_table
    offset_m: [-0.05, -0.05]
    object_height_m: 0.3
