# A generated home: python -m scenarios.homes.generate --seed 16
# home 0, sub-seed '16:0:0'; layout: hallway north-south.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_16_0
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: -2.35, y_m: 2.4, yaw_rad: 2.4949}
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
    polygon_m: [[0.0, 0.0], [1.6, 0.0], [1.6, 8.55], [0.0, 8.55]]
  - id: living_room
    names: [lounge, living room, sitting room]
    polygon_m: [[-4.75, 0.0], [0.0, 0.0], [0.0, 4.95], [-4.75, 4.95]]
  - id: guest_room
    names: [guest room, spare bedroom, second bedroom]
    polygon_m: [[-3.3, 4.95], [0.0, 4.95], [0.0, 8.55], [-3.3, 8.55]]
doors:
  - id: living_room_door
    between: [hallway, living_room]
    wall_x_m: 0.0
    y_from_m: 1.25
    y_to_m: 2.05
  - id: guest_room_door
    between: [hallway, guest_room]
    wall_x_m: 0.0
    y_from_m: 6.05
    y_to_m: 7.0
furniture:
  - id: hallway_console_table
    room: hallway
    category: console table
    names: [console table, hall table, narrow table, table]
    center_m: [0.97, 8.38]
    size_m: [0.9, 0.3]
    front_yaw_rad: -1.5708
  - id: living_room_couch
    room: living_room
    category: couch
    names: [couch, sofa, settee]
    center_m: [-4.255, 2.92]
    size_m: [0.95, 2.05]
    front_yaw_rad: 0.0
  - id: living_room_coffee_table
    room: living_room
    category: coffee table
    names: [coffee table, low table, table]
    center_m: [-3.13, 2.92]
    size_m: [0.5, 1.2]
    front_yaw_rad: 0.0
  - id: living_room_end_table_1
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [-4.455, 4.22]
    size_m: [0.55, 0.45]
    front_yaw_rad: 0.0
  - id: living_room_end_table_2
    room: living_room
    category: end table
    names: [end table, side table, little table, small table, table]
    center_m: [-4.48, 1.57]
    size_m: [0.5, 0.55]
    front_yaw_rad: 0.0
  - id: living_room_tv_stand
    room: living_room
    category: tv stand
    names: [tv stand, tv, television, entertainment center]
    center_m: [-0.22, 3.45]
    size_m: [0.4, 1.25]
    front_yaw_rad: 3.1416
  - id: guest_room_bed
    room: guest_room
    category: bed
    names: [bed]
    center_m: [-2.32, 7.48]
    size_m: [1.0, 2.1]
    front_yaw_rad: -1.5708
  - id: guest_room_nightstand_1
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-1.57, 8.33]
    size_m: [0.4, 0.4]
    front_yaw_rad: -1.5708
  - id: guest_room_nightstand_2
    room: guest_room
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [-3.07, 8.33]
    size_m: [0.4, 0.4]
    front_yaw_rad: -1.5708
  - id: guest_room_armchair
    room: guest_room
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [-1.37, 5.395]
    size_m: [0.8, 0.85]
    front_yaw_rad: 1.5708
  - id: guest_room_side_table
    room: guest_room
    category: side table
    names: [side table, small table, little table, table]
    center_m: [-0.695, 5.195]
    size_m: [0.45, 0.45]
    front_yaw_rad: 1.5708
scenarios:
  - id: keys
    object: keys
    names: [keys, key, keyring, car keys, house keys]
    'on': living_room_tv_stand
    offset_m: [0.05, -0.3]
    object_height_m: 0.03
  - id: glasses_case
    object: glasses case
    names: [glasses case, glasses, eyeglasses case, case for my glasses]
    'on': living_room_end_table_1
    offset_m: [-0.1, -0.05]
    object_height_m: 0.05
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': living_room_end_table_2
    offset_m: [-0.15, 0.0]
    object_height_m: 0.1
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': guest_room_bed
    offset_m: [-0.05, -0.1]
    object_height_m: 0.03
  - id: wallet
    object: wallet
    names: [wallet, purse, billfold]
    'on': hallway_console_table
    offset_m: [-0.05, 0.0]
    object_height_m: 0.03
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': guest_room_side_table
    offset_m: [0.05, 0.05]
    object_height_m: 0.04
distractors:
  - object: plant
    'on': guest_room_nightstand_2
    offset_m: [0.1, -0.05]
    object_height_m: 0.35
  - object: bowl
    'on': living_room_coffee_table
    offset_m: [0.05, 0.0]
    object_height_m: 0.08
  - object: tissue box
    'on': guest_room_nightstand_1
    offset_m: [0.1, 0.0]
    object_height_m: 0.12
