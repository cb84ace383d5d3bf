# A generated home: python -m scenarios.homes.generate --seed 19
# home 3, sub-seed '19:3:0'; layout: open.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_19_3
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 4.8, y_m: 1.8, yaw_rad: 2.5934}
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
  - id: living_room
    names: [family room, living room, den]
    polygon_m: [[0.0, 0.0], [3.7, 0.0], [3.7, 3.65], [0.0, 3.65]]
  - id: kitchen
    names: [kitchen]
    polygon_m: [[3.7, 0.0], [7.15, 0.0], [7.15, 3.65], [3.7, 3.65]]
  - id: guest_room
    names: [guest room, spare bedroom, second bedroom]
    polygon_m: [[7.15, 0.0], [11.55, 0.0], [11.55, 3.65], [7.15, 3.65]]
doors:
  - id: living_room_kitchen_door
    between: [living_room, kitchen]
    wall_x_m: 3.7
    y_from_m: 1.4
    y_to_m: 2.2
  - id: kitchen_guest_room_door
    between: [kitchen, guest_room]
    wall_x_m: 7.15
    y_from_m: 0.4
    y_to_m: 1.35
furniture:
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [1.35, 3.18]
    size_m: [1.9, 0.9]
    front_yaw_rad: -1.5708
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [1.35, 2.03]
    size_m: [1.0, 0.6]
    front_yaw_rad: -1.5708
  - id: living_room_end_table
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [2.575, 3.38]
    size_m: [0.45, 0.5]
    front_yaw_rad: -1.5708
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [1.14, 0.22]
    size_m: [1.4, 0.4]
    front_yaw_rad: 1.5708
  - id: living_room_bookshelf
    room: living_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [3.18, 0.17]
    size_m: [0.8, 0.3]
    front_yaw_rad: 1.5708
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [4.4, 3.28]
    size_m: [0.7, 0.7]
    front_yaw_rad: -1.5708
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [5.07, 3.33]
    size_m: [0.6, 0.6]
    front_yaw_rad: -1.5708
  - id: kitchen_sink
    room: kitchen
    category: sink
    names: [sink, kitchen sink]
    center_m: [5.89, 3.33]
    size_m: [1.0, 0.6]
    front_yaw_rad: -1.5708
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [10.48, 2.4]
    size_m: [2.1, 1.0]
    front_yaw_rad: 3.1416
  - id: guest_room_nightstand_1
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [11.305, 3.15]
    size_m: [0.45, 0.4]
    front_yaw_rad: 3.1416
  - id: guest_room_nightstand_2
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [11.305, 1.65]
    size_m: [0.45, 0.4]
    front_yaw_rad: 3.1416
  - id: guest_room_bookshelf
    room: guest_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [9.05, 0.17]
    size_m: [0.8, 0.3]
    front_yaw_rad: 1.5708
scenarios:
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': guest_room_nightstand_1
    offset_m: [0.05, 0.05]
    object_height_m: 0.02
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': guest_room_bed
    offset_m: [-0.5, 0.0]
    object_height_m: 0.1
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': living_room_end_table
    offset_m: [-0.1, 0.15]
    object_height_m: 0.04
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': living_room_coffee_table
    offset_m: [-0.35, 0.1]
    object_height_m: 0.05
distractors:
  - object: picture frame
    'on': guest_room_nightstand_2
    offset_m: [-0.05, -0.05]
    object_height_m: 0.2
  - object: bowl
    'on': living_room_tv_stand
    offset_m: [-0.05, -0.1]
    object_height_m: 0.08
