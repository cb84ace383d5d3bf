# A generated home: python -m scenarios.homes.generate --seed 7
# home 5, sub-seed '7:5:0'; layout: open.
# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.
format: fetch-world/1
name: home_7_5
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  start: {x_m: 2.3, y_m: 4.2, yaw_rad: -1.0592}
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
    polygon_m: [[0.0, 0.0], [4.15, 0.0], [4.15, 5.0], [0.0, 5.0]]
  - id: study
    names: [study, library, den]
    polygon_m: [[4.15, 0.0], [8.100000000000001, 0.0], [8.100000000000001, 5.0], [4.15, 5.0]]
doors:
  - id: bedroom_study_door
    between: [bedroom, study]
    wall_x_m: 4.15
    y_from_m: 3.85
    y_to_m: 4.75
furniture:
  - id: bedroom_bed
    room: bedroom
    category: bed
    names: [bed]
    center_m: [1.07, 2.34]
    size_m: [2.1, 1.5]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand_1
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [0.245, 3.365]
    size_m: [0.45, 0.45]
    front_yaw_rad: 0.0
  - id: bedroom_nightstand_2
    room: bedroom
    category: nightstand
    names: [nightstand, night stand, bedside table, night table, table]
    center_m: [0.245, 1.315]
    size_m: [0.45, 0.45]
    front_yaw_rad: 0.0
  - id: bedroom_dresser
    room: bedroom
    category: dresser
    names: [dresser, chest of drawers, drawers]
    center_m: [3.88, 0.88]
    size_m: [0.5, 1.3]
    front_yaw_rad: 3.1416
  - id: bedroom_armchair
    room: bedroom
    category: armchair
    names: [armchair, chair, easy chair, recliner]
    center_m: [1.53, 0.395]
    size_m: [0.75, 0.75]
    front_yaw_rad: 1.5708
  - id: bedroom_side_table
    room: bedroom
    category: side table
    names: [side table, small table, little table, table]
    center_m: [2.205, 0.27]
    size_m: [0.5, 0.5]
    front_yaw_rad: 1.5708
  - id: study_desk
    room: study
    category: desk
    names: [desk, writing desk, computer desk, table]
    center_m: [4.445, 2.0]
    size_m: [0.55, 1.1]
    front_yaw_rad: 0.0
  - id: study_chair
    room: study
    category: chair
    names: [chair]
    center_m: [5.045, 2.0]
    size_m: [0.45, 0.5]
    front_yaw_rad: 3.1416
scenarios:
  - id: phone
    object: phone
    names: [phone, cell phone, mobile, mobile phone, cellphone]
    'on': study_desk
    offset_m: [-0.05, 0.4]
    object_height_m: 0.02
  - id: book
    object: book
    names: [book, novel, paperback]
    'on': bedroom_dresser
    offset_m: [-0.15, 0.25]
    object_height_m: 0.04
  - id: remote
    object: remote
    names: [remote, remote control, tv remote, clicker]
    'on': bedroom_nightstand_2
    offset_m: [-0.05, -0.1]
    object_height_m: 0.03
  - id: pill_box
    object: pill box
    names: [pill box, pillbox, pills, medicine box, pill case]
    'on': bedroom_bed
    offset_m: [0.5, -0.25]
    object_height_m: 0.04
  - id: mug
    object: mug
    names: [mug, cup, coffee mug]
    'on': bedroom_side_table
    offset_m: [0.0, -0.15]
    object_height_m: 0.1
distractors:
  - object: vase
    'on': bedroom_nightstand_1
    offset_m: [0.0, -0.05]
    object_height_m: 0.3
