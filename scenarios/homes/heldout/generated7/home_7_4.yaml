# A generated home: python -m scenarios.homes.generate --seed 7
# home 4, sub-seed '7:4:1'; layout: open.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_7_4
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 4.0, y_m: 1.2, yaw_rad: -2.2038}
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
    names: [bedroom, master bedroom]
    polygon_m: [[0.0, 0.0], [4.5, 0.0], [4.5, 3.07], [0.0, 3.07]]
  - id: living_room
    names: [living room, lounge, sitting room]
    polygon_m: [[0.0, 3.07], [4.5, 3.07], [4.5, 7.05], [0.0, 7.05]]
  - id: guest_room
    names: [guest room, spare bedroom, second bedroom]
    polygon_m: [[4.5, 0.0], [9.15, 0.0], [9.15, 7.05], [4.5, 7.05]]
  - id: study
    names: [study, library, den]
    polygon_m: [[9.15, 0.0], [13.9, 0.0], [13.9, 3.87], [9.15, 3.87]]
  - id: kitchen
    names: [kitchen, galley]
    polygon_m: [[9.15, 3.87], [13.9, 3.87], [13.9, 7.05], [9.15, 7.05]]
doors:
  - id: bedroom_guest_room_door
    between: [bedroom, guest_room]
    wall_x_m: 4.5
    y_from_m: 1.45
    y_to_m: 2.25
  - id: study_kitchen_door
    between: [study, kitchen]
    wall_y_m: 3.87
    x_from_m: 12.7
    x_to_m: 13.6
  - id: guest_room_kitchen_door
    between: [guest_room, kitchen]
    wall_x_m: 9.15
    y_from_m: 4.37
    y_to_m: 5.22
  - id: living_room_guest_room_door
    between: [living_room, guest_room]
    wall_x_m: 4.5
    y_from_m: 5.17
    y_to_m: 6.02
furniture:
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [1.98, 1.045]
    size_m: [1.55, 2.05]
    front_yaw_rad: 1.5708
  - id: bedroom_nightstand
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [3.03, 0.22]
    size_m: [0.45, 0.4]
    front_yaw_rad: 1.5708
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [0.27, 0.85]
    size_m: [0.5, 1.35]
    front_yaw_rad: 0.0
  - id: bedroom_bookshelf
    room: bedroom
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [2.08, 2.9]
    size_m: [1.15, 0.3]
    front_yaw_rad: -1.5708
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [3.2, 3.515]
    size_m: [1.8, 0.85]
    front_yaw_rad: 1.5708
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [3.2, 4.565]
    size_m: [1.2, 0.45]
    front_yaw_rad: 1.5708
  - id: living_room_end_table
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [2.025, 3.34]
    size_m: [0.45, 0.5]
    front_yaw_rad: 1.5708
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [2.98, 6.83]
    size_m: [1.45, 0.4]
    front_yaw_rad: -1.5708
  - id: living_room_bookshelf
    room: living_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [0.17, 5.68]
    size_m: [0.3, 1.05]
    front_yaw_rad: 0.0
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [6.85, 6.005]
    size_m: [1.4, 2.05]
    front_yaw_rad: -1.5708
  - id: guest_room_nightstand_1
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [7.825, 6.805]
    size_m: [0.45, 0.45]
    front_yaw_rad: -1.5708
  - id: guest_room_nightstand_2
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [5.875, 6.805]
    size_m: [0.45, 0.45]
    front_yaw_rad: -1.5708
  - id: guest_room_dresser
    room: guest_room
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [6.27, 0.27]
    size_m: [1.3, 0.5]
    front_yaw_rad: 1.5708
  - id: guest_room_desk
    room: guest_room
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [8.805, 2.69]
    size_m: [0.65, 1.3]
    front_yaw_rad: 3.1416
  - id: guest_room_chair
    room: guest_room
    category: chair
    names: [chair]
    center_m: [8.155, 2.69]
    size_m: [0.45, 0.45]
    front_yaw_rad: 0.0
  - id: study_desk
    room: study
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [11.24, 0.345]
    size_m: [1.3, 0.65]
    front_yaw_rad: 1.5708
  - id: study_chair
    room: study
    category: chair
    names: [chair]
    center_m: [11.24, 1.02]
    size_m: [0.5, 0.5]
    front_yaw_rad: -1.5708
  - id: study_bookshelf_1
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [9.32, 0.88]
    size_m: [0.3, 1.15]
    front_yaw_rad: 0.0
  - id: study_bookshelf_2
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [9.32, 3.19]
    size_m: [0.3, 1.15]
    front_yaw_rad: 0.0
  - id: kitchen_sink
    room: kitchen
    category: sink
    names: [sink, kitchen sink]
    center_m: [9.645, 6.73]
    size_m: [0.9, 0.6]
    front_yaw_rad: -1.5708
  - id: kitchen_counter_1
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [10.69, 6.73]
    size_m: [1.15, 0.6]
    front_yaw_rad: -1.5708
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [11.585, 6.73]
    size_m: [0.6, 0.6]
    front_yaw_rad: -1.5708
  - id: kitchen_counter_2
    room: kitchen
    category: counter
    names: [counter, countertop, worktop, kitchen counter]
    center_m: [12.405, 6.73]
    size_m: [1.0, 0.6]
    front_yaw_rad: -1.5708
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [13.325, 6.68]
    size_m: [0.8, 0.7]
    front_yaw_rad: -1.5708
scenarios:
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': kitchen_counter_1
    offset_m: [-0.35, 0.05]
    object_height_m: 0.02
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': bedroom_dresser
    offset_m: [-0.15, 0.0]
    object_height_m: 0.03
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': guest_room_dresser
    offset_m: [0.0, 0.05]
    object_height_m: 0.1
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': guest_room_desk
    offset_m: [-0.15, -0.45]
    object_height_m: 0.03
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': guest_room_bed
    offset_m: [0.0, -0.3]
    object_height_m: 0.04
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': bedroom_bed
    offset_m: [-0.5, 0.65]
    object_height_m: 0.04
distractors:
  - object: plant
    'on': kitchen_counter_2
    offset_m: [-0.2, 0.05]
    object_height_m: 0.35
  - object: picture frame
    'on': living_room_coffee_table
    offset_m: [-0.15, -0.05]
    object_height_m: 0.2
  - object: lamp
    'on': guest_room_nightstand_2
    offset_m: [-0.05, 0.05]
    object_height_m: 0.45
  - object: tissue box
    'on': bedroom_nightstand
    offset_m: [-0.05, 0.0]
    object_height_m: 0.12
