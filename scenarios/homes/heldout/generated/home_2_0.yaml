# A generated home: python -m scenarios.homes.generate --seed 2
# home 0, sub-seed '2:0:0'; layout: hallway north-south.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_2_0
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: -2.15, y_m: 3.2, yaw_rad: -0.2533}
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
    names: [corridor, hallway, hall]
    polygon_m: [[0.0, 0.0], [1.8, 0.0], [1.8, 7.65], [0.0, 7.65]]
  - id: living_room
    names: [sitting room, living room, lounge]
    polygon_m: [[-4.95, 0.0], [0.0, 0.0], [0.0, 3.7], [-4.95, 3.7]]
  - id: study
    names: [study, library, den]
    polygon_m: [[-3.75, 3.7], [0.0, 3.7], [0.0, 7.45], [-3.75, 7.45]]
  - id: dining_room
    names: [dining room, dining area]
    polygon_m: [[1.8, 0.0], [5.85, 0.0], [5.85, 4.0], [1.8, 4.0]]
  - id: kitchen
    names: [kitchen]
    polygon_m: [[1.8, 4.0], [4.7, 4.0], [4.7, 7.65], [1.8, 7.65]]
doors:
  - id: living_room_door
    between: [hallway, living_room]
    wall_x_m: 0.0
    y_from_m: 2.5
    y_to_m: 3.45
  - id: study_door
    between: [hallway, study]
    wall_x_m: 0.0
    y_from_m: 4.6
    y_to_m: 5.5
  - id: dining_room_door
    between: [hallway, dining_room]
    wall_x_m: 1.8
    y_from_m: 2.05
    y_to_m: 2.9
  - id: kitchen_door
    between: [hallway, kitchen]
    wall_x_m: 1.8
    y_from_m: 6.25
    y_to_m: 7.25
  - id: living_room_study_door
    between: [living_room, study]
    wall_y_m: 3.7
    x_from_m: -3.1
    x_to_m: -2.25
furniture:
  - id: hallway_console_table
    room: hallway
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [1.63, 4.87]
    size_m: [0.3, 1.05]
    front_yaw_rad: 3.1416
  - id: hallway_bookshelf
    room: hallway
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [0.69, 0.17]
    size_m: [1.15, 0.3]
    front_yaw_rad: 1.5708
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [-1.04, 0.47]
    size_m: [2.0, 0.9]
    front_yaw_rad: 1.5708
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [-1.04, 1.62]
    size_m: [1.2, 0.6]
    front_yaw_rad: 1.5708
  - id: living_room_end_table
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [-2.315, 0.245]
    size_m: [0.45, 0.45]
    front_yaw_rad: 1.5708
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [-4.3, 3.455]
    size_m: [1.25, 0.45]
    front_yaw_rad: -1.5708
  - id: study_desk
    room: study
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [-0.78, 7.13]
    size_m: [1.3, 0.6]
    front_yaw_rad: -1.5708
  - id: study_chair
    room: study
    category: chair
    names: [chair]
    center_m: [-0.78, 6.505]
    size_m: [0.5, 0.45]
    front_yaw_rad: 1.5708
  - id: study_bookshelf
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [-3.58, 5.3]
    size_m: [0.3, 1.1]
    front_yaw_rad: 0.0
  - id: study_armchair
    room: study
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [-3.03, 7.055]
    size_m: [0.75, 0.75]
    front_yaw_rad: -1.5708
  - id: study_side_table
    room: study
    category: side table
    names: [side table, small table, little table, table]
    center_m: [-2.38, 7.18]
    size_m: [0.45, 0.5]
    front_yaw_rad: -1.5708
  - id: dining_room_dining_table
    room: dining_room
    category: dining table
    names: [dining table, table, kitchen table]
    center_m: [3.91, 2.14]
    size_m: [1.4, 0.9]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_1
    room: dining_room
    category: chair
    names: [chair]
    center_m: [3.56, 1.415]
    size_m: [0.45, 0.45]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_2
    room: dining_room
    category: chair
    names: [chair]
    center_m: [3.56, 2.865]
    size_m: [0.45, 0.45]
    front_yaw_rad: -1.5708
  - id: dining_room_chair_3
    room: dining_room
    category: chair
    names: [chair]
    center_m: [4.26, 1.415]
    size_m: [0.45, 0.45]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_4
    room: dining_room
    category: chair
    names: [chair]
    center_m: [4.26, 2.865]
    size_m: [0.45, 0.45]
    front_yaw_rad: -1.5708
  - id: dining_room_sideboard
    room: dining_room
    category: sideboard
    names: [sideboard, buffet, credenza]
    center_m: [2.81, 0.27]
    size_m: [1.2, 0.5]
    front_yaw_rad: 1.5708
  - id: kitchen_sink
    room: kitchen
    category: sink
    names: [sink, kitchen sink]
    center_m: [2.49, 4.32]
    size_m: [0.9, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_stove
    room: kitchen
    category: stove
    names: [stove, cooker, range, oven]
    center_m: [3.26, 4.32]
    size_m: [0.6, 0.6]
    front_yaw_rad: 1.5708
  - id: kitchen_fridge
    room: kitchen
    category: fridge
    names: [fridge, refrigerator]
    center_m: [3.98, 4.37]
    size_m: [0.8, 0.7]
    front_yaw_rad: 1.5708
  - id: kitchen_table
    room: kitchen
    category: table
    names: [table, kitchen table, small table]
    center_m: [4.33, 6.47]
    size_m: [0.7, 1.0]
    front_yaw_rad: 3.1416
  - id: kitchen_chair_1
    room: kitchen
    category: chair
    names: [chair]
    center_m: [4.33, 7.27]
    size_m: [0.45, 0.5]
    front_yaw_rad: -1.5708
  - id: kitchen_chair_2
    room: kitchen
    category: chair
    names: [chair]
    center_m: [4.33, 5.695]
    size_m: [0.45, 0.45]
    front_yaw_rad: 1.5708
scenarios:
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': study_side_table
    offset_m: [0.0, -0.05]
    object_height_m: 0.1
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': living_room_tv_stand
    offset_m: [-0.35, -0.1]
    object_height_m: 0.03
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': living_room_end_table
    offset_m: [0.0, -0.05]
    object_height_m: 0.02
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': kitchen_table
    offset_m: [-0.05, 0.4]
    object_height_m: 0.03
distractors:
  - object: plant
    'on': study_desk
    offset_m: [0.35, -0.05]
    object_height_m: 0.35
  - object: bowl
    'on': dining_room_sideboard
    offset_m: [0.4, 0.1]
    object_height_m: 0.08
