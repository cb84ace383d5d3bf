# A flat off an east-west hallway. The front door is at the hallway's west end, where the
# robot starts facing east along it. South of the hallway: the kitchen (counter, stove,
# fridge, an island) opening wide into the dining room (dining table, two chairs, a
# sideboard). North of it: the study (desk, a low bookcase, an armchair) and the living
# room (couch, coffee table, tv stand, an armchair with its ottoman, an end table). Keys are
# left on the console table at the hallway's east end.
#
# Frame: x east, y north, metres, radians (yaw 0 faces east, pi/2 north). Rooms 3.5-5.5 m;
# doors 0.9-1.2 m; walls are derived from the rooms and doors. Furniture takes height_m,
# table_like and has_top from its kind (shared/data/furniture_kinds.yaml) unless it says.
format: fetch-world/1
name: flat_hallway

robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  start: {x_m: 0.8, y_m: 4.25, yaw_rad: 0.0}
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
  - id: hallway
    names: [hallway, hall, corridor]
    polygon_m: [[0.0, 3.5], [9.0, 3.5], [9.0, 5.0], [0.0, 5.0]]
  - id: kitchen
    names: [kitchen]
    polygon_m: [[0.0, 0.0], [4.5, 0.0], [4.5, 3.5], [0.0, 3.5]]
  - id: dining_room
    names: [dining room, dining area]
    polygon_m: [[4.5, 0.0], [9.0, 0.0], [9.0, 3.5], [4.5, 3.5]]
  - id: study
    names: [study, office]
    polygon_m: [[0.0, 5.0], [4.0, 5.0], [4.0, 8.5], [0.0, 8.5]]
  - id: living_room
    names: [living room, lounge, sitting room]
    polygon_m: [[4.0, 5.0], [9.0, 5.0], [9.0, 9.5], [4.0, 9.5]]

doors:
  # from the hallway: gaps in its east-west walls
  - {id: kitchen_door, between: [hallway, kitchen], wall_y_m: 3.5, x_from_m: 1.5, x_to_m: 2.4}
  - {id: dining_door, between: [hallway, dining_room], wall_y_m: 3.5, x_from_m: 7.5, x_to_m: 8.5}
  - {id: study_door, between: [hallway, study], wall_y_m: 5.0, x_from_m: 2.8, x_to_m: 3.7}
  - {id: living_door, between: [hallway, living_room], wall_y_m: 5.0, x_from_m: 5.0, x_to_m: 6.0}
  # a wide opening in the north-south wall between kitchen and dining room
  - {id: kitchen_dining_opening, between: [kitchen, dining_room], wall_x_m: 4.5, y_from_m: 1.0,
     y_to_m: 2.2}

furniture:
  # --- hallway ---
  - {id: console_table, room: hallway, category: console table,
     names: [console table, hall table, table], center_m: [8.825, 4.25], size_m: [0.35, 1.0],
     front_yaw_rad: 3.1415927}
  # --- kitchen ---
  - {id: counter, room: kitchen, category: counter, names: [counter, worktop, kitchen counter],
     center_m: [2.0, 0.3], size_m: [2.8, 0.6], front_yaw_rad: 1.5707963}
  - {id: stove, room: kitchen, category: stove, names: [stove, cooker, oven],
     center_m: [0.3, 1.2], size_m: [0.6, 0.6], front_yaw_rad: 0.0}
  - {id: fridge, room: kitchen, category: fridge, names: [fridge, refrigerator],
     center_m: [0.35, 2.9], size_m: [0.7, 0.7], front_yaw_rad: 0.0}
  - {id: island, room: kitchen, category: island, names: [island, kitchen island],
     center_m: [2.3, 1.9], size_m: [1.6, 0.9], front_yaw_rad: 1.5707963}
  # --- dining room ---
  - {id: dining_table, room: dining_room, category: dining table,
     names: [dining table, table], center_m: [6.75, 1.75], size_m: [1.6, 0.9],
     front_yaw_rad: -1.5707963}
  - {id: dining_chair_west, room: dining_room, category: chair, names: [chair, dining chair],
     center_m: [6.35, 2.55], size_m: [0.45, 0.45], front_yaw_rad: -1.5707963}
  - {id: dining_chair_east, room: dining_room, category: chair, names: [chair, dining chair],
     center_m: [7.15, 2.55], size_m: [0.45, 0.45], front_yaw_rad: -1.5707963}
  - {id: sideboard, room: dining_room, category: sideboard, names: [sideboard, buffet],
     center_m: [6.75, 0.225], size_m: [1.6, 0.45], front_yaw_rad: 1.5707963}
  # --- study ---
  - {id: desk, room: study, category: desk, names: [desk, writing desk, table],
     center_m: [1.6, 8.2], size_m: [1.4, 0.6], front_yaw_rad: -1.5707963}
  - {id: desk_chair, room: study, category: chair, names: [chair, desk chair],
     center_m: [1.6, 7.45], size_m: [0.5, 0.5], front_yaw_rad: 1.5707963}
  # a low bookcase: its top is within the sensor's sight
  - {id: bookcase, room: study, category: bookshelf, names: [bookcase, bookshelf, shelves],
     center_m: [0.175, 6.0], size_m: [0.35, 1.0], front_yaw_rad: 0.0, height_m: 0.9}
  - {id: study_armchair, room: study, category: armchair, names: [armchair, reading chair, chair],
     center_m: [3.3, 7.8], size_m: [0.8, 0.8], front_yaw_rad: -1.5707963}
  # --- living room ---
  - {id: couch, room: living_room, category: couch, names: [couch, sofa],
     center_m: [4.45, 7.25], size_m: [0.9, 2.1], front_yaw_rad: 0.0}
  - {id: coffee_table, room: living_room, category: coffee table,
     names: [coffee table, table, low table], center_m: [5.5, 7.25], size_m: [0.5, 1.0],
     front_yaw_rad: 0.0}
  - {id: end_table, room: living_room, category: end table,
     names: [end table, side table, little table, table], center_m: [4.25, 5.9],
     size_m: [0.5, 0.5], front_yaw_rad: 0.0}
  - {id: tv_stand, room: living_room, category: tv stand, names: [tv stand, tv, television],
     center_m: [8.775, 7.25], size_m: [0.45, 1.4], front_yaw_rad: 3.1415927}
  - {id: living_armchair, room: living_room, category: armchair, names: [armchair, chair],
     center_m: [7.5, 9.0], size_m: [0.8, 0.8], front_yaw_rad: -1.5707963}
  - {id: ottoman, room: living_room, category: ottoman, names: [ottoman, footstool, pouffe],
     center_m: [7.5, 7.95], size_m: [0.6, 0.6], front_yaw_rad: 1.5707963}

scenarios:
  - {id: keys, object: keys, names: [keys, house keys, key ring], 'on': console_table,
     offset_m: [0.0, 0.2], object_height_m: 0.03}
  - {id: glasses, object: glasses, names: [glasses, reading glasses, spectacles],
     'on': end_table, offset_m: [0.0, 0.0], object_height_m: 0.05}
  - {id: mug, object: mug, names: [mug, cup, coffee mug], 'on': island,
     offset_m: [0.4, 0.1], object_height_m: 0.1}
  - {id: phone, object: phone, names: [phone, mobile, cell phone], 'on': desk,
     offset_m: [-0.3, 0.0], object_height_m: 0.02}
  - {id: remote, object: remote control, names: [remote, remote control, clicker],
     'on': ottoman, offset_m: [0.0, 0.0], object_height_m: 0.03}
  - {id: wallet, object: wallet, names: [wallet, purse], 'on': sideboard,
     offset_m: [0.5, 0.0], object_height_m: 0.03}

distractors:
  - {object: fruit bowl, 'on': dining_table, offset_m: [0.0, 0.0], object_height_m: 0.15}
  - {object: kettle, 'on': counter, offset_m: [-0.8, 0.0], object_height_m: 0.25}
  - {object: magazine, 'on': coffee_table, offset_m: [0.0, -0.35], object_height_m: 0.01}
  - {object: book, 'on': bookcase, offset_m: [0.0, 0.0], object_height_m: 0.25}
