# A bungalow without a hallway: four rooms in a ring, each opening into the next. The robot
# starts in the living room (couch, coffee table, tv stand, an armchair with a side table, a
# bookshelf) facing north, towards the bedroom door. The living room opens east into the
# kitchen (counter, fridge, stove, a small kitchen table with a chair); the kitchen opens
# north into the guest room (desk, single bed, nightstand), which opens west into the
# bedroom (double bed between two nightstands, a dresser), which opens south back into the
# living room. Every room has two doors: one in an east-west wall, one in a north-south wall.
#
# Frame: x east, y north, metres, radians (yaw 0 faces east, pi/2 north). Rooms 3.5-5.5 m;
# doors 0.9-1.0 m; walls are derived from the rooms and doors. Furniture takes height_m,
# table_like and has_top from its kind (shared/data/furniture_kinds.yaml) unless it says.
format: fetch-world/1
name: bungalow

robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  start: {x_m: 4.0, y_m: 3.0, yaw_rad: 1.5707963}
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
    names: [living room, lounge, front room]
    polygon_m: [[0.0, 0.0], [5.5, 0.0], [5.5, 4.5], [0.0, 4.5]]
  - id: kitchen
    names: [kitchen]
    polygon_m: [[5.5, 0.0], [9.0, 0.0], [9.0, 4.5], [5.5, 4.5]]
  - id: bedroom
    names: [bedroom, master bedroom]
    polygon_m: [[0.0, 4.5], [4.0, 4.5], [4.0, 8.5], [0.0, 8.5]]
  - id: guest_room
    names: [guest room, spare room, second bedroom]
    polygon_m: [[4.0, 4.5], [9.0, 4.5], [9.0, 8.5], [4.0, 8.5]]

doors:
  - {id: bedroom_door, between: [living_room, bedroom], wall_y_m: 4.5, x_from_m: 2.8,
     x_to_m: 3.7}
  - {id: kitchen_door, between: [living_room, kitchen], wall_x_m: 5.5, y_from_m: 1.5,
     y_to_m: 2.5}
  - {id: guest_door, between: [kitchen, guest_room], wall_y_m: 4.5, x_from_m: 6.8, x_to_m: 7.7}
  - {id: connecting_door, between: [guest_room, bedroom], wall_x_m: 4.0, y_from_m: 7.0,
     y_to_m: 7.9}

furniture:
  # --- living room ---
  - {id: couch, room: living_room, category: couch, names: [couch, sofa],
     center_m: [2.5, 0.45], size_m: [2.1, 0.9], front_yaw_rad: 1.5707963}
  - {id: coffee_table, room: living_room, category: coffee table,
     names: [coffee table, table, low table], center_m: [2.5, 1.6], size_m: [1.0, 0.5],
     front_yaw_rad: 1.5707963}
  - {id: tv_stand, room: living_room, category: tv stand, names: [tv stand, tv, television],
     center_m: [1.2, 4.275], size_m: [1.4, 0.45], front_yaw_rad: -1.5707963}
  - {id: armchair, room: living_room, category: armchair, names: [armchair, chair, recliner],
     center_m: [0.6, 2.4], size_m: [0.8, 0.8], front_yaw_rad: 0.0}
  - {id: side_table, room: living_room, category: side table,
     names: [side table, small table, table], center_m: [0.45, 3.3], size_m: [0.5, 0.5],
     front_yaw_rad: 0.0}
  - {id: bookshelf, room: living_room, category: bookshelf, names: [bookshelf, bookcase, shelves],
     center_m: [5.325, 0.7], size_m: [0.35, 1.2], front_yaw_rad: 3.1415927}
  # --- kitchen ---
  - {id: counter, room: kitchen, category: counter, names: [counter, worktop, kitchen counter],
     center_m: [8.7, 1.6], size_m: [0.6, 2.8], front_yaw_rad: 3.1415927}
  - {id: fridge, room: kitchen, category: fridge, names: [fridge, refrigerator],
     center_m: [8.65, 3.65], size_m: [0.7, 0.7], front_yaw_rad: 3.1415927}
  - {id: stove, room: kitchen, category: stove, names: [stove, cooker, oven],
     center_m: [7.0, 0.3], size_m: [0.6, 0.6], front_yaw_rad: 1.5707963}
  - {id: kitchen_table, room: kitchen, category: dining table,
     names: [kitchen table, table], center_m: [7.2, 2.2], size_m: [0.9, 0.9],
     front_yaw_rad: -1.5707963}
  - {id: kitchen_chair, room: kitchen, category: chair, names: [chair, kitchen chair],
     center_m: [7.2, 1.3], size_m: [0.45, 0.45], front_yaw_rad: 1.5707963}
  # --- bedroom ---
  - {id: bed, room: bedroom, category: bed, names: [bed, double bed],
     center_m: [1.0, 6.5], size_m: [2.0, 1.6], front_yaw_rad: 0.0}
  - {id: nightstand_north, room: bedroom, category: nightstand,
     names: [nightstand, night stand, bedside table, table], center_m: [0.225, 7.55],
     size_m: [0.45, 0.45], front_yaw_rad: 0.0}
  - {id: nightstand_south, room: bedroom, category: nightstand,
     names: [nightstand, night stand, bedside table, table], center_m: [0.225, 5.45],
     size_m: [0.45, 0.45], front_yaw_rad: 0.0}
  - {id: dresser, room: bedroom, category: dresser, names: [dresser, chest of drawers, drawers],
     center_m: [2.6, 8.25], size_m: [1.2, 0.5], front_yaw_rad: -1.5707963}
  # --- guest room ---
  - {id: desk, room: guest_room, category: desk, names: [desk, table],
     center_m: [6.5, 8.2], size_m: [1.3, 0.6], front_yaw_rad: -1.5707963}
  - {id: desk_chair, room: guest_room, category: chair, names: [chair, desk chair],
     center_m: [6.5, 7.45], size_m: [0.5, 0.5], front_yaw_rad: 1.5707963}
  - {id: guest_bed, room: guest_room, category: bed, names: [bed, single bed, guest bed],
     center_m: [8.0, 6.6], size_m: [2.0, 0.9], front_yaw_rad: 3.1415927}
  - {id: guest_nightstand, room: guest_room, category: nightstand,
     names: [nightstand, night stand, bedside table, table], center_m: [8.775, 7.5],
     size_m: [0.45, 0.45], front_yaw_rad: 3.1415927}

scenarios:
  - {id: glasses, object: glasses, names: [glasses, reading glasses, spectacles],
     'on': nightstand_north, offset_m: [0.05, 0.0], object_height_m: 0.05}
  - {id: keys, object: keys, names: [keys, house keys, car keys], 'on': counter,
     offset_m: [0.0, -0.8], object_height_m: 0.03}
  - {id: phone, object: phone, names: [phone, mobile, cell phone], 'on': coffee_table,
     offset_m: [-0.3, 0.1], object_height_m: 0.02}
  - {id: remote, object: remote control, names: [remote, remote control, clicker],
     'on': side_table, offset_m: [0.1, 0.1], object_height_m: 0.03}
  - {id: mug, object: mug, names: [mug, cup, tea cup], 'on': desk,
     offset_m: [0.4, 0.0], object_height_m: 0.1}
  - {id: book, object: book, names: [book, novel, paperback], 'on': bed,
     offset_m: [0.5, -0.3], object_height_m: 0.04}
  - {id: pills, object: pill bottle, names: [pill bottle, pills, medicine, tablets],
     'on': guest_nightstand, offset_m: [0.0, 0.0], object_height_m: 0.08}

distractors:
  - {object: vase, 'on': tv_stand, offset_m: [-0.5, 0.0], object_height_m: 0.3}
  - {object: fruit bowl, 'on': kitchen_table, offset_m: [0.0, 0.0], object_height_m: 0.15}
  - {object: lamp, 'on': nightstand_south, offset_m: [0.0, 0.0], object_height_m: 0.45}
  - {object: jewellery box, 'on': dresser, offset_m: [0.3, 0.0], object_height_m: 0.1}
