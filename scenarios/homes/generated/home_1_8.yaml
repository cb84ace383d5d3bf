# A generated home: python -m scenarios.homes.generate --seed 1
# home 8, sub-seed '1:8:1'; layout: hallway north-south.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_1_8
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 1.4, y_m: 4.4, yaw_rad: 3.098}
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
    polygon_m: [[0.0, 0.0], [1.85, 0.0], [1.85, 10.3], [0.0, 10.3]]
  - id: living_room
    names: [living room, lounge, sitting room]
    polygon_m: [[-4.45, 0.0], [0.0, 0.0], [0.0, 5.4], [-4.45, 5.4]]
  - id: dining_room
    names: [dining room, dining area]
    polygon_m: [[1.85, 0.0], [5.75, 0.0], [5.75, 4.3], [1.85, 4.3]]
  - id: study
    names: [study, library, den]
    polygon_m: [[1.85, 4.3], [5.550000000000001, 4.3], [5.550000000000001, 7.199999999999999], [1.85, 7.199999999999999]]
  - id: guest_room
    names: [spare bedroom, guest room]
    polygon_m: [[1.85, 7.2], [5.35, 7.2], [5.35, 10.3], [1.85, 10.3]]
  - id: bedroom
    names: [bedroom, sleeping room]
    polygon_m: [[-3.55, 5.4], [0.0, 5.4], [0.0, 9.2], [-3.55, 9.2]]
doors:
  - id: living_room_door
    between: [hallway, living_room]
    wall_x_m: 0.0
    y_from_m: 3.0
    y_to_m: 4.0
  - id: dining_room_door
    between: [hallway, dining_room]
    wall_x_m: 1.85
    y_from_m: 0.9
    y_to_m: 1.75
  - id: study_door
    between: [hallway, study]
    wall_x_m: 1.85
    y_from_m: 4.45
    y_to_m: 5.35
  - id: guest_room_door
    between: [hallway, guest_room]
    wall_x_m: 1.85
    y_from_m: 8.9
    y_to_m: 9.8
  - id: bedroom_door
    between: [hallway, bedroom]
    wall_x_m: 0.0
    y_from_m: 6.95
    y_to_m: 7.85
furniture:
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [-4.005, 3.27]
    size_m: [0.85, 2.15]
    front_yaw_rad: 0.0
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [-2.955, 3.27]
    size_m: [0.45, 1.05]
    front_yaw_rad: 0.0
  - id: living_room_end_table
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [-4.205, 1.895]
    size_m: [0.45, 0.5]
    front_yaw_rad: 0.0
  - id: dining_room_dining_table
    room: dining_room
    category: dining table
    names: [dining table, table, kitchen table]
    center_m: [4.11, 2.33]
    size_m: [1.75, 0.85]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_1
    room: dining_room
    category: chair
    names: [chair]
    center_m: [3.527, 1.63]
    size_m: [0.5, 0.45]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_2
    room: dining_room
    category: chair
    names: [chair]
    center_m: [3.527, 3.03]
    size_m: [0.5, 0.45]
    front_yaw_rad: -1.5708
  - id: dining_room_chair_3
    room: dining_room
    category: chair
    names: [chair]
    center_m: [4.11, 1.63]
    size_m: [0.5, 0.45]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_4
    room: dining_room
    category: chair
    names: [chair]
    center_m: [4.11, 3.03]
    size_m: [0.5, 0.45]
    front_yaw_rad: -1.5708
  - id: dining_room_chair_5
    room: dining_room
    category: chair
    names: [chair]
    center_m: [4.693, 1.63]
    size_m: [0.5, 0.45]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_6
    room: dining_room
    category: chair
    names: [chair]
    center_m: [4.693, 3.03]
    size_m: [0.5, 0.45]
    front_yaw_rad: -1.5708
  - id: dining_room_sideboard
    room: dining_room
    category: sideboard
    names: [sideboard, buffet, credenza]
    center_m: [4.71, 0.245]
    size_m: [1.45, 0.45]
    front_yaw_rad: 1.5708
  - id: study_desk
    room: study
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [5.205, 6.05]
    size_m: [0.65, 1.4]
    front_yaw_rad: 3.1416
  - id: study_chair
    room: study
    category: chair
    names: [chair]
    center_m: [4.53, 6.05]
    size_m: [0.5, 0.45]
    front_yaw_rad: 0.0
  - id: study_bookshelf
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [3.33, 7.005]
    size_m: [1.15, 0.35]
    front_yaw_rad: -1.5708
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [4.08, 8.245]
    size_m: [1.55, 2.05]
    front_yaw_rad: 1.5708
  - id: guest_room_nightstand_1
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [5.105, 7.42]
    size_m: [0.4, 0.4]
    front_yaw_rad: 1.5708
  - id: guest_room_nightstand_2
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [3.055, 7.42]
    size_m: [0.4, 0.4]
    front_yaw_rad: 1.5708
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [-2.48, 6.73]
    size_m: [2.1, 1.45]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-3.305, 7.705]
    size_m: [0.45, 0.4]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-3.305, 5.755]
    size_m: [0.45, 0.4]
    front_yaw_rad: 0.0
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [-1.18, 8.955]
    size_m: [1.4, 0.45]
    front_yaw_rad: -1.5708
scenarios:
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': guest_room_bed
    offset_m: [-0.55, 0.45]
    object_height_m: 0.03
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': living_room_end_table
    offset_m: [0.0, 0.05]
    object_height_m: 0.04
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': dining_room_dining_table
    offset_m: [0.15, -0.25]
    object_height_m: 0.04
distractors:
  - object: lamp
    'on': bedroom_bed
    offset_m: [-0.7, -0.5]
    object_height_m: 0.45
  - object: vase
    'on': dining_room_sideboard
    offset_m: [-0.4, 0.05]
    object_height_m: 0.3
  - object: picture frame
    'on': guest_room_nightstand_2
    offset_m: [-0.1, 0.1]
    object_height_m: 0.2
