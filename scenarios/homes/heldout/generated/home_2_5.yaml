# A generated home: python -m scenarios.homes.generate --seed 2
# home 5, sub-seed '2:5:1'; layout: hallway north-south.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_2_5
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 0.6, y_m: 2.7, yaw_rad: -0.126}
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
    polygon_m: [[0.0, 0.0], [1.5, 0.0], [1.5, 11.9], [0.0, 11.9]]
  - id: living_room
    names: [lounge, living room, sitting room]
    polygon_m: [[-4.05, 0.0], [0.0, 0.0], [0.0, 4.15], [-4.05, 4.15]]
  - id: guest_room
    names: [second bedroom, spare room, guest room]
    polygon_m: [[-3.2, 4.15], [0.0, 4.15], [0.0, 7.3500000000000005], [-3.2, 7.3500000000000005]]
  - id: bedroom
    names: [bedroom, bed room]
    polygon_m: [[-3.6, 7.35], [0.0, 7.35], [0.0, 11.899999999999999], [-3.6, 11.899999999999999]]
  - id: study
    names: [office, study, home office]
    polygon_m: [[1.5, 0.0], [5.0, 0.0], [5.0, 2.95], [1.5, 2.95]]
  - id: kitchen
    names: [kitchen, cookhouse]
    polygon_m: [[1.5, 2.95], [5.9, 2.95], [5.9, 7.05], [1.5, 7.05]]
doors:
  - id: living_room_door
    between: [hallway, living_room]
    wall_x_m: 0.0
    y_from_m: 1.4
    y_to_m: 2.35
  - id: guest_room_door
    between: [hallway, guest_room]
    wall_x_m: 0.0
    y_from_m: 4.45
    y_to_m: 5.25
  - id: bedroom_door
    between: [hallway, bedroom]
    wall_x_m: 0.0
    y_from_m: 9.25
    y_to_m: 10.2
  - id: study_door
    between: [hallway, study]
    wall_x_m: 1.5
    y_from_m: 0.6
    y_to_m: 1.6
  - id: kitchen_door
    between: [hallway, kitchen]
    wall_x_m: 1.5
    y_from_m: 4.2
    y_to_m: 5.05
  - id: study_kitchen_door
    between: [study, kitchen]
    wall_y_m: 2.95
    x_from_m: 1.8
    x_to_m: 2.8
furniture:
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [-3.605, 2.61]
    size_m: [0.85, 2.0]
    front_yaw_rad: 0.0
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [-2.555, 2.61]
    size_m: [0.45, 1.0]
    front_yaw_rad: 0.0
  - id: living_room_end_table
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [-3.805, 3.885]
    size_m: [0.45, 0.45]
    front_yaw_rad: 0.0
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [-0.93, 0.245]
    size_m: [1.35, 0.45]
    front_yaw_rad: 1.5708
  - id: living_room_armchair
    room: living_room
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [-3.43, 0.445]
    size_m: [0.8, 0.85]
    front_yaw_rad: 1.5708
  - id: living_room_side_table
    room: living_room
    category: side table
    names: [side table, small table, little table, table]
    center_m: [-2.73, 0.27]
    size_m: [0.5, 0.5]
    front_yaw_rad: 1.5708
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [-2.13, 6.12]
    size_m: [2.1, 1.45]
    front_yaw_rad: 0.0
  - id: guest_room_nightstand_1
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-2.98, 7.095]
    size_m: [0.4, 0.4]
    front_yaw_rad: 0.0
  - id: guest_room_nightstand_2
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-2.98, 5.145]
    size_m: [0.4, 0.4]
    front_yaw_rad: 0.0
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [-2.77, 10.83]
    size_m: [1.55, 2.1]
    front_yaw_rad: -1.5708
  - id: bedroom_nightstand
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-1.72, 11.655]
    size_m: [0.45, 0.45]
    front_yaw_rad: -1.5708
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [-2.22, 7.62]
    size_m: [1.1, 0.5]
    front_yaw_rad: 1.5708
  - id: study_desk
    room: study
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [4.705, 2.14]
    size_m: [0.55, 1.3]
    front_yaw_rad: 3.1416
  - id: study_chair
    room: study
    category: chair
    names: [chair]
    center_m: [4.08, 2.14]
    size_m: [0.5, 0.45]
    front_yaw_rad: 0.0
  - id: study_bookshelf
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [3.03, 0.195]
    size_m: [1.2, 0.35]
    front_yaw_rad: 1.5708
  - id: kitchen_sink
    room: kitchen
    category: sink
    names: [sink, kitchen sink]
    center_m: [5.58, 3.74]
    size_m: [0.6, 0.95]
    front_yaw_rad: 3.1416
  - id: kitchen_counter_1
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [5.58, 4.785]
    size_m: [0.6, 1.1]
    front_yaw_rad: 3.1416
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [5.58, 5.655]
    size_m: [0.6, 0.6]
    front_yaw_rad: 3.1416
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [5.53, 6.375]
    size_m: [0.7, 0.8]
    front_yaw_rad: 3.1416
  - id: kitchen_counter_2
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [3.83, 3.27]
    size_m: [0.8, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_island
    room: kitchen
    category: island
    names: [island, kitchen island, counter]
    center_m: [3.75, 5.17]
    size_m: [0.85, 1.2]
    front_yaw_rad: 0.0
scenarios:
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': study_desk
    offset_m: [0.0, 0.45]
    object_height_m: 0.05
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': guest_room_nightstand_1
    offset_m: [-0.1, -0.05]
    object_height_m: 0.1
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': guest_room_bed
    offset_m: [0.85, 0.6]
    object_height_m: 0.04
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': bedroom_dresser
    offset_m: [0.4, -0.05]
    object_height_m: 0.03
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': kitchen_island
    offset_m: [0.3, 0.25]
    object_height_m: 0.02
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': living_room_end_table
    offset_m: [-0.15, 0.05]
    object_height_m: 0.04
distractors:
  - object: lamp
    'on': kitchen_counter_2
    offset_m: [0.2, 0.15]
    object_height_m: 0.45
  - object: candle
    'on': living_room_tv_stand
    offset_m: [-0.5, 0.05]
    object_height_m: 0.12
  - object: plant
    'on': guest_room_nightstand_2
    offset_m: [-0.05, 0.1]
    object_height_m: 0.35
