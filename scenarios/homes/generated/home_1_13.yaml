# A generated home: python -m scenarios.homes.generate --seed 1
# home 13, sub-seed '1:13:0'; layout: open.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_1_13
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 7.85, y_m: 6.56, yaw_rad: -1.3259}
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
    polygon_m: [[0.0, 0.0], [4.75, 0.0], [4.75, 8.4], [0.0, 8.4]]
  - id: dining_room
    names: [dining room, dining area]
    polygon_m: [[4.75, 0.0], [8.7, 0.0], [8.7, 4.16], [4.75, 4.16]]
  - id: living_room
    names: [lounge, living room, sitting room]
    polygon_m: [[4.75, 4.16], [8.7, 4.16], [8.7, 8.4], [4.75, 8.4]]
  - id: guest_room
    names: [spare bedroom, guest room]
    polygon_m: [[8.7, 0.0], [13.7, 0.0], [13.7, 4.66], [8.7, 4.66]]
  - id: study
    names: [study, library, den]
    polygon_m: [[8.7, 4.66], [13.7, 4.66], [13.7, 8.4], [8.7, 8.4]]
doors:
  - id: guest_room_study_door
    between: [guest_room, study]
    wall_y_m: 4.66
    x_from_m: 11.1
    x_to_m: 11.9
  - id: dining_room_living_room_door
    between: [dining_room, living_room]
    wall_y_m: 4.16
    x_from_m: 5.55
    x_to_m: 6.35
  - id: living_room_study_door
    between: [living_room, study]
    wall_x_m: 8.7
    y_from_m: 5.71
    y_to_m: 6.66
  - id: dining_room_guest_room_door
    between: [dining_room, guest_room]
    wall_x_m: 8.7
    y_from_m: 2.55
    y_to_m: 3.4
  - id: bedroom_dining_room_door
    between: [bedroom, dining_room]
    wall_x_m: 4.75
    y_from_m: 0.35
    y_to_m: 1.3
  - id: bedroom_living_room_door
    between: [bedroom, living_room]
    wall_x_m: 4.75
    y_from_m: 4.51
    y_to_m: 5.51
furniture:
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [1.3, 7.33]
    size_m: [1.55, 2.1]
    front_yaw_rad: -1.5708
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [2.35, 8.18]
    size_m: [0.45, 0.4]
    front_yaw_rad: -1.5708
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [0.25, 8.18]
    size_m: [0.45, 0.4]
    front_yaw_rad: -1.5708
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [1.91, 0.27]
    size_m: [1.0, 0.5]
    front_yaw_rad: 1.5708
  - id: bedroom_desk
    room: bedroom
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [0.32, 3.57]
    size_m: [0.6, 1.3]
    front_yaw_rad: 0.0
  - id: bedroom_chair
    room: bedroom
    category: chair
    names: [chair]
    center_m: [0.97, 3.57]
    size_m: [0.5, 0.45]
    front_yaw_rad: 3.1416
  - id: dining_room_dining_table
    room: dining_room
    category: dining table
    names: [dining table, table, kitchen table]
    center_m: [6.67, 1.92]
    size_m: [1.5, 0.9]
    front_yaw_rad: 0.0
  - id: dining_room_chair_1
    room: dining_room
    category: chair
    names: [chair]
    center_m: [6.295, 1.17]
    size_m: [0.45, 0.5]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_2
    room: dining_room
    category: chair
    names: [chair]
    center_m: [6.295, 2.67]
    size_m: [0.45, 0.5]
    front_yaw_rad: -1.5708
  - id: dining_room_chair_3
    room: dining_room
    category: chair
    names: [chair]
    center_m: [7.045, 1.17]
    size_m: [0.45, 0.5]
    front_yaw_rad: 1.5708
  - id: dining_room_chair_4
    room: dining_room
    category: chair
    names: [chair]
    center_m: [7.045, 2.67]
    size_m: [0.45, 0.5]
    front_yaw_rad: -1.5708
  - id: dining_room_chair_5
    room: dining_room
    category: chair
    names: [chair]
    center_m: [5.62, 1.92]
    size_m: [0.5, 0.45]
    front_yaw_rad: 0.0
  - id: dining_room_chair_6
    room: dining_room
    category: chair
    names: [chair]
    center_m: [7.72, 1.92]
    size_m: [0.5, 0.45]
    front_yaw_rad: 3.1416
  - id: dining_room_bookshelf
    room: dining_room
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [7.96, 0.195]
    size_m: [0.85, 0.35]
    front_yaw_rad: 1.5708
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [6.86, 7.905]
    size_m: [2.15, 0.95]
    front_yaw_rad: -1.5708
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [6.86, 6.805]
    size_m: [1.0, 0.45]
    front_yaw_rad: -1.5708
  - id: living_room_end_table
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [5.485, 8.155]
    size_m: [0.5, 0.45]
    front_yaw_rad: -1.5708
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [7.76, 4.405]
    size_m: [1.3, 0.45]
    front_yaw_rad: 1.5708
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [11.47, 1.045]
    size_m: [1.7, 2.05]
    front_yaw_rad: 1.5708
  - id: guest_room_nightstand_1
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [12.62, 0.22]
    size_m: [0.5, 0.4]
    front_yaw_rad: 1.5708
  - id: guest_room_nightstand_2
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [10.32, 0.22]
    size_m: [0.5, 0.4]
    front_yaw_rad: 1.5708
  - id: guest_room_dresser
    room: guest_room
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [13.43, 3.78]
    size_m: [0.5, 1.25]
    front_yaw_rad: 3.1416
  - id: guest_room_desk
    room: guest_room
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [8.995, 1.38]
    size_m: [0.55, 1.15]
    front_yaw_rad: 0.0
  - id: guest_room_chair
    room: guest_room
    category: chair
    names: [chair]
    center_m: [9.595, 1.38]
    size_m: [0.45, 0.5]
    front_yaw_rad: 3.1416
  - id: study_desk
    room: study
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [12.9, 8.105]
    size_m: [1.2, 0.55]
    front_yaw_rad: -1.5708
  - id: study_chair
    room: study
    category: chair
    names: [chair]
    center_m: [12.9, 7.505]
    size_m: [0.45, 0.45]
    front_yaw_rad: 1.5708
  - id: study_bookshelf
    room: study
    category: bookshelf
    names: [bookshelf, bookcase, shelves, shelf]
    center_m: [13.505, 5.41]
    size_m: [0.35, 1.05]
    front_yaw_rad: 3.1416
scenarios:
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': bedroom_desk
    offset_m: [0.05, -0.3]
    object_height_m: 0.03
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': living_room_tv_stand
    offset_m: [-0.25, -0.1]
    object_height_m: 0.05
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': bedroom_nightstand_1
    offset_m: [-0.1, -0.05]
    object_height_m: 0.03
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': study_desk
    offset_m: [0.0, 0.0]
    object_height_m: 0.02
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': dining_room_dining_table
    offset_m: [-0.6, -0.05]
    object_height_m: 0.1
distractors:
  - object: vase
    'on': guest_room_nightstand_1
    offset_m: [0.15, 0.0]
    object_height_m: 0.3
  - object: bowl
    'on': guest_room_nightstand_2
    offset_m: [-0.05, 0.0]
    object_height_m: 0.08
  - object: picture frame
    'on': living_room_end_table
    offset_m: [0.1, -0.15]
    object_height_m: 0.2
  - object: plant
    'on': guest_room_dresser
    offset_m: [-0.1, -0.05]
    object_height_m: 0.35
