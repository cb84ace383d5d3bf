# A generated home: python -m scenarios.homes.generate --seed 5
# home 1, sub-seed '5:1:1'; layout: hallway east-west.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_5_1
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 5.1, y_m: 1.4, yaw_rad: 0.1343}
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
    polygon_m: [[0.0, 0.0], [11.15, 0.0], [11.15, 1.85], [0.0, 1.85]]
  - id: bedroom
    names: [bedroom, sleeping room]
    polygon_m: [[0.0, -4.6], [3.55, -4.6], [3.55, 0.0], [0.0, 0.0]]
  - id: guest_room
    names: [second bedroom, spare room, guest room]
    polygon_m: [[0.0, 1.85], [3.25, 1.85], [3.25, 5.85], [0.0, 5.85]]
  - id: kitchen
    names: [kitchen, galley]
    polygon_m: [[3.55, -3.45], [6.35, -3.45], [6.35, 0.0], [3.55, 0.0]]
  - id: living_room
    names: [sitting room, living room, lounge]
    polygon_m: [[6.35, -4.8], [11.149999999999999, -4.8], [11.149999999999999, 0.0], [6.35, 0.0]]
doors:
  - id: bedroom_door
    between: [hallway, bedroom]
    wall_y_m: 0.0
    x_from_m: 0.45
    x_to_m: 1.45
  - id: guest_room_door
    between: [hallway, guest_room]
    wall_y_m: 1.85
    x_from_m: 2.15
    x_to_m: 2.95
  - id: kitchen_door
    between: [hallway, kitchen]
    wall_y_m: 0.0
    x_from_m: 4.75
    x_to_m: 5.6
  - id: living_room_door
    between: [hallway, living_room]
    wall_y_m: 0.0
    x_from_m: 7.7
    x_to_m: 8.55
  - id: kitchen_living_room_door
    between: [kitchen, living_room]
    wall_x_m: 6.35
    y_from_m: -2.4
    y_to_m: -1.55
furniture:
  - id: hallway_console_table
    room: hallway
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [8.47, 1.68]
    size_m: [1.0, 0.3]
    front_yaw_rad: -1.5708
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [1.045, -2.41]
    size_m: [2.05, 1.55]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [0.245, -3.46]
    size_m: [0.45, 0.45]
    front_yaw_rad: 0.0
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [3.305, -0.73]
    size_m: [0.45, 1.2]
    front_yaw_rad: 3.1416
  - id: bedroom_desk
    room: bedroom
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [2.86, -4.305]
    size_m: [1.2, 0.55]
    front_yaw_rad: 1.5708
  - id: bedroom_chair
    room: bedroom
    category: chair
    names: [chair]
    center_m: [2.86, -3.705]
    size_m: [0.5, 0.45]
    front_yaw_rad: -1.5708
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [1.69, 4.83]
    size_m: [1.45, 2.0]
    front_yaw_rad: -1.5708
  - id: guest_room_nightstand_1
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [2.69, 5.63]
    size_m: [0.45, 0.4]
    front_yaw_rad: -1.5708
  - id: guest_room_nightstand_2
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [0.69, 5.63]
    size_m: [0.45, 0.4]
    front_yaw_rad: -1.5708
  - id: guest_room_dresser
    room: guest_room
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [0.87, 2.095]
    size_m: [1.25, 0.45]
    front_yaw_rad: 1.5708
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [3.895, -3.015]
    size_m: [0.65, 0.7]
    front_yaw_rad: 0.0
  - id: kitchen_counter
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [3.87, -2.12]
    size_m: [0.6, 1.05]
    front_yaw_rad: 0.0
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [3.87, -1.275]
    size_m: [0.6, 0.6]
    front_yaw_rad: 0.0
  - id: kitchen_sink
    room: kitchen
    category: sink
    names: [sink, kitchen sink]
    center_m: [3.87, -0.505]
    size_m: [0.6, 0.9]
    front_yaw_rad: 0.0
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [10.705, -2.98]
    size_m: [0.85, 1.8]
    front_yaw_rad: 3.1416
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [9.58, -2.98]
    size_m: [0.6, 1.0]
    front_yaw_rad: 3.1416
  - id: living_room_end_table
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [10.905, -4.18]
    size_m: [0.45, 0.5]
    front_yaw_rad: 3.1416
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [6.595, -3.97]
    size_m: [0.45, 1.3]
    front_yaw_rad: 0.0
  - id: living_room_armchair
    room: living_room
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [8.38, -4.355]
    size_m: [0.8, 0.85]
    front_yaw_rad: 1.5708
scenarios:
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': living_room_tv_stand
    offset_m: [-0.05, -0.05]
    object_height_m: 0.1
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': guest_room_bed
    offset_m: [-0.35, -0.7]
    object_height_m: 0.02
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': bedroom_desk
    offset_m: [0.4, -0.15]
    object_height_m: 0.04
distractors:
  - object: picture frame
    'on': hallway_console_table
    offset_m: [0.35, 0.0]
    object_height_m: 0.2
  - object: candle
    'on': living_room_end_table
    offset_m: [0.0, 0.05]
    object_height_m: 0.12
