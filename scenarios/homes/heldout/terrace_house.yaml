# A long, narrow terraced house, 5.6 m wide. A hallway runs north along the east side from
# the front of the house (no staircase in it; a console table against its east wall), with
# the robot starting at its south end facing north. Off its west side open the front living
# room at the south (couch against the west wall, coffee table in front of it, tv stand
# facing the couch, an armchair with a side table and a footstool in the south-east, a
# bookshelf) and the dining room behind it (dining table with chairs, a sideboard against
# the west wall, a display cabinet). At its north end the hallway opens into the kitchen
# across the back of the house (a long counter along the north wall, fridge, sink, stove,
# an island); the dining room has its own door into the kitchen. A small study behind the
# kitchen (desk and chair, bookshelf, a side table like the living room's) opens south into
# it. The file adds no kinds of its own.
#
# Frame: x east, y north, metres, radians (yaw 0 faces east, pi/2 north). Living room 4.2 m
# by 4.5 m, dining room 4.2 m by 4 m, hallway 1.4 m by 8.5 m, kitchen 5.6 m by 4 m, study
# 2.6 m by 2.5 m; doors 0.9 m. Walls are derived from the rooms and doors. Furniture takes
# height_m, table_like and has_top from its kind (shared/data/furniture_kinds.yaml).
format: fetch-world/1
name: terrace_house

robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  start: {x_m: 4.9, y_m: 0.8, yaw_rad: 1.5707963}
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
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
    names: [living room, front room, lounge, sitting room]
    polygon_m: [[0.0, 0.0], [4.2, 0.0], [4.2, 4.5], [0.0, 4.5]]
  - id: dining_room
    names: [dining room]
    polygon_m: [[0.0, 4.5], [4.2, 4.5], [4.2, 8.5], [0.0, 8.5]]
  - id: hallway
    names: [hallway, hall, corridor]
    polygon_m: [[4.2, 0.0], [5.6, 0.0], [5.6, 8.5], [4.2, 8.5]]
  - id: kitchen
    names: [kitchen]
    polygon_m: [[0.0, 8.5], [5.6, 8.5], [5.6, 12.5], [0.0, 12.5]]
  - id: study
    names: [study, office, back room]
    polygon_m: [[3.0, 12.5], [5.6, 12.5], [5.6, 15.0], [3.0, 15.0]]

doors:
  - {id: living_door, between: [hallway, living_room], wall_x_m: 4.2, y_from_m: 3.4,
     y_to_m: 4.3}
  - {id: dining_door, between: [hallway, dining_room], wall_x_m: 4.2, y_from_m: 6.6,
     y_to_m: 7.5}
  - {id: kitchen_door, between: [hallway, kitchen], wall_y_m: 8.5, x_from_m: 4.45,
     x_to_m: 5.35}
  - {id: serving_door, between: [dining_room, kitchen], wall_y_m: 8.5, x_from_m: 0.7,
     x_to_m: 1.6}
  - {id: study_door, between: [kitchen, study], wall_y_m: 12.5, x_from_m: 4.2, x_to_m: 5.1}

furniture:
  # --- hallway ---
  - {id: console_table, room: hallway, category: console table,
     names: [console table, hall table, table], center_m: [5.44, 2.0], size_m: [0.3, 1.0],
     front_yaw_rad: 3.1415927}
  # --- living room ---
  - {id: couch, room: living_room, category: couch, names: [couch, sofa, settee],
     center_m: [0.45, 2.0], size_m: [0.9, 2.1], front_yaw_rad: 0.0}
  - {id: coffee_table, room: living_room, category: coffee table,
     names: [coffee table, table, low table], center_m: [1.55, 2.0], size_m: [0.5, 1.0],
     front_yaw_rad: 0.0}
  - {id: tv_stand, room: living_room, category: tv stand, names: [tv stand, tv, television],
     center_m: [3.975, 2.0], size_m: [0.45, 1.4], front_yaw_rad: 3.1415927}
  - {id: armchair, room: living_room, category: armchair, names: [armchair, chair, easy chair],
     center_m: [2.8, 0.5], size_m: [0.8, 0.8], front_yaw_rad: 1.5707963}
  - {id: living_side_table, room: living_room, category: side table,
     names: [side table, small table, table], center_m: [3.55, 0.3], size_m: [0.5, 0.5],
     front_yaw_rad: 1.5707963}
  - {id: footstool, room: living_room, category: ottoman, names: [footstool, ottoman, pouffe],
     center_m: [2.8, 1.5], size_m: [0.6, 0.6], front_yaw_rad: 1.5707963}
  - {id: living_bookshelf, room: living_room, category: bookshelf,
     names: [bookshelf, bookcase, shelves], center_m: [0.8, 4.325], size_m: [1.0, 0.35],
     front_yaw_rad: -1.5707963}
  # --- dining room ---
  - {id: dining_table, room: dining_room, category: dining table, names: [dining table, table],
     center_m: [2.1, 6.3], size_m: [0.9, 1.6], front_yaw_rad: 0.0}
  - {id: dining_chair_south, room: dining_room, category: chair, names: [chair, dining chair],
     center_m: [2.1, 5.05], size_m: [0.45, 0.45], front_yaw_rad: 1.5707963}
  - {id: dining_chair_north, room: dining_room, category: chair, names: [chair, dining chair],
     center_m: [2.1, 7.55], size_m: [0.45, 0.45], front_yaw_rad: -1.5707963}
  - {id: dining_chair_east, room: dining_room, category: chair, names: [chair, dining chair],
     center_m: [2.9, 6.0], size_m: [0.45, 0.45], front_yaw_rad: 3.1415927}
  - {id: sideboard, room: dining_room, category: sideboard, names: [sideboard, buffet],
     center_m: [0.225, 6.3], size_m: [0.45, 1.8], front_yaw_rad: 0.0}
  - {id: display_cabinet, room: dining_room, category: cabinet,
     names: [cabinet, display cabinet, cupboard], center_m: [3.975, 5.4], size_m: [0.45, 0.8],
     front_yaw_rad: 3.1415927}
  # --- kitchen ---
  - {id: counter, room: kitchen, category: counter, names: [counter, worktop, kitchen counter],
     center_m: [2.1, 12.2], size_m: [2.8, 0.6], front_yaw_rad: -1.5707963}
  - {id: fridge, room: kitchen, category: fridge, names: [fridge, refrigerator],
     center_m: [0.35, 12.15], size_m: [0.7, 0.7], front_yaw_rad: -1.5707963}
  - {id: sink, room: kitchen, category: sink, names: [sink, kitchen sink],
     center_m: [0.3, 10.6], size_m: [0.6, 0.8], front_yaw_rad: 0.0}
  - {id: stove, room: kitchen, category: stove, names: [stove, cooker, oven],
     center_m: [5.3, 10.3], size_m: [0.6, 0.6], front_yaw_rad: 3.1415927}
  - {id: island, room: kitchen, category: island, names: [island, kitchen island],
     center_m: [2.4, 10.3], size_m: [1.6, 0.9], front_yaw_rad: -1.5707963}
  # --- study ---
  - {id: desk, room: study, category: desk, names: [desk, writing desk, table],
     center_m: [4.0, 14.7], size_m: [1.2, 0.6], front_yaw_rad: -1.5707963}
  - {id: desk_chair, room: study, category: chair, names: [chair, desk chair],
     center_m: [4.0, 14.0], size_m: [0.5, 0.5], front_yaw_rad: 1.5707963}
  - {id: study_bookshelf, room: study, category: bookshelf,
     names: [bookshelf, bookcase, shelves], center_m: [3.175, 13.5], size_m: [0.35, 1.0],
     front_yaw_rad: 0.0}
  - {id: study_side_table, room: study, category: side table,
     names: [side table, small table, table], center_m: [5.35, 14.75], size_m: [0.5, 0.5],
     front_yaw_rad: 3.1415927}

scenarios:
  - {id: keys, object: keys, names: [keys, house keys, door keys], 'on': console_table,
     offset_m: [0.0, 0.3], object_height_m: 0.03}
  - {id: phone, object: phone, names: [phone, mobile, cell phone], 'on': living_side_table,
     offset_m: [0.0, 0.05], object_height_m: 0.02}
  - {id: book, object: book, names: [book, novel, paperback], 'on': footstool,
     offset_m: [0.1, 0.0], object_height_m: 0.04}
  - {id: wallet, object: wallet, names: [wallet, purse], 'on': sideboard,
     offset_m: [0.0, -0.6], object_height_m: 0.03}
  - {id: mug, object: mug, names: [mug, cup, tea cup], 'on': counter,
     offset_m: [1.1, 0.0], object_height_m: 0.1}
  - {id: glasses, object: glasses, names: [glasses, reading glasses, spectacles], 'on': desk,
     offset_m: [-0.3, 0.0], object_height_m: 0.05}

distractors:
  - {object: fruit bowl, 'on': island, offset_m: [0.3, 0.0], object_height_m: 0.15}
  - {object: newspaper, 'on': dining_table, offset_m: [0.0, 0.4], object_height_m: 0.01}
  - {object: lamp, 'on': study_side_table, offset_m: [0.0, 0.0], object_height_m: 0.45}
  - {object: vase, 'on': tv_stand, offset_m: [0.0, -0.5], object_height_m: 0.3}
