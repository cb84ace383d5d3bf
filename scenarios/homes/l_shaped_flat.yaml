# A flat around an L-shaped open-plan great room. The L's long leg runs along the south
# side (a living area with couch, coffee table, tv stand, armchair and side table, and a
# dining table) and its short leg runs north up the west side (the kitchen: counter, fridge,
# stove, an island). The bedroom (bed between two nightstands, a dresser, a small desk)
# fills the corner inside the L and opens south into the great room; the robot starts in
# it facing south, towards its door. A small bathroom (a bathtub, a sink, a cabinet) opens
# south into the kitchen end of the great room. The bathtub is a kind this file adds.
#
# Frame: x east, y north, metres, radians (yaw 0 faces east, pi/2 north). The great room is
# 8 m by 3.5 m plus 4 m by 3.5 m; bedroom 4 m by 3.5 m; bathroom 2.5 m square; doors 0.9 m.
# Walls are derived from the rooms and doors. Furniture takes height_m, table_like and
# has_top from its kind (shared/data/furniture_kinds.yaml) unless it says.
format: fetch-world/1
name: l_shaped_flat

robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  start: {x_m: 5.65, y_m: 4.5, yaw_rad: -1.5707963}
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

kinds:
  bathtub:
    {has_top: false, table_like: false, height_m: 0.55, size_m: [1.7, 0.75],
     front: "the open side", against_wall: true}

rooms:
  - id: great_room
    names: [great room, living room, kitchen, lounge]
    polygon_m: [[0.0, 0.0], [8.0, 0.0], [8.0, 3.5], [4.0, 3.5], [4.0, 7.0], [0.0, 7.0]]
  - id: bedroom
    names: [bedroom]
    polygon_m: [[4.0, 3.5], [8.0, 3.5], [8.0, 7.0], [4.0, 7.0]]
  - id: bathroom
    names: [bathroom, washroom]
    polygon_m: [[0.0, 7.0], [2.5, 7.0], [2.5, 9.5], [0.0, 9.5]]

doors:
  - {id: bedroom_door, between: [bedroom, great_room], wall_y_m: 3.5, x_from_m: 5.2, x_to_m: 6.1}
  - {id: bathroom_door, between: [great_room, bathroom], wall_y_m: 7.0, x_from_m: 1.0,
     x_to_m: 1.9}

furniture:
  # --- great room: living area (south-east) ---
  - {id: couch, room: great_room, category: couch, names: [couch, sofa],
     center_m: [5.5, 0.45], size_m: [2.1, 0.9], front_yaw_rad: 1.5707963}
  - {id: coffee_table, room: great_room, category: coffee table,
     names: [coffee table, table, low table], center_m: [5.5, 1.55], size_m: [1.0, 0.5],
     front_yaw_rad: 1.5707963}
  - {id: tv_stand, room: great_room, category: tv stand, names: [tv stand, tv, television],
     center_m: [7.2, 3.275], size_m: [1.4, 0.45], front_yaw_rad: -1.5707963}
  - {id: armchair, room: great_room, category: armchair, names: [armchair, chair],
     center_m: [7.5, 1.2], size_m: [0.8, 0.8], front_yaw_rad: 3.1415927}
  - {id: side_table, room: great_room, category: side table,
     names: [side table, small table, table], center_m: [7.65, 2.0], size_m: [0.5, 0.5],
     front_yaw_rad: 3.1415927}
  # --- great room: dining (south-west) ---
  - {id: dining_table, room: great_room, category: dining table, names: [dining table, table],
     center_m: [2.2, 1.7], size_m: [1.6, 0.9], front_yaw_rad: -1.5707963}
  - {id: dining_chair_west, room: great_room, category: chair, names: [chair, dining chair],
     center_m: [1.8, 0.8], size_m: [0.45, 0.45], front_yaw_rad: 1.5707963}
  - {id: dining_chair_east, room: great_room, category: chair, names: [chair, dining chair],
     center_m: [2.6, 0.8], size_m: [0.45, 0.45], front_yaw_rad: 1.5707963}
  # --- great room: kitchen (the L's north leg) ---
  - {id: counter, room: great_room, category: counter, names: [counter, worktop, kitchen counter],
     center_m: [0.3, 5.05], size_m: [0.6, 2.3], front_yaw_rad: 0.0}
  - {id: fridge, room: great_room, category: fridge, names: [fridge, refrigerator],
     center_m: [0.35, 6.65], size_m: [0.7, 0.7], front_yaw_rad: 0.0}
  - {id: island, room: great_room, category: island, names: [island, kitchen island],
     center_m: [2.4, 5.2], size_m: [0.9, 1.6], front_yaw_rad: 0.0}
  - {id: stove, room: great_room, category: stove, names: [stove, cooker, oven],
     center_m: [3.0, 6.7], size_m: [0.6, 0.6], front_yaw_rad: -1.5707963}
  # --- bedroom ---
  - {id: bed, room: bedroom, category: bed, names: [bed, double bed],
     center_m: [6.0, 6.0], size_m: [1.6, 2.0], front_yaw_rad: -1.5707963}
  - {id: nightstand_west, room: bedroom, category: nightstand,
     names: [nightstand, night stand, bedside table, table], center_m: [4.9, 6.7],
     size_m: [0.45, 0.45], front_yaw_rad: -1.5707963}
  - {id: nightstand_east, room: bedroom, category: nightstand,
     names: [nightstand, night stand, bedside table, table], center_m: [7.1, 6.7],
     size_m: [0.45, 0.45], front_yaw_rad: -1.5707963}
  - {id: dresser, room: bedroom, category: dresser, names: [dresser, chest of drawers, drawers],
     center_m: [7.75, 4.5], size_m: [0.5, 1.2], front_yaw_rad: 3.1415927}
  - {id: bedroom_desk, room: bedroom, category: desk, names: [desk, dressing table, table],
     center_m: [4.3, 4.5], size_m: [0.6, 1.0], front_yaw_rad: 0.0}
  # --- bathroom ---
  - {id: bathtub, room: bathroom, category: bathtub, names: [bathtub, bath, tub],
     center_m: [0.375, 8.5], size_m: [0.75, 1.7], front_yaw_rad: 0.0}
  - {id: sink, room: bathroom, category: sink, names: [sink, basin, washbasin],
     center_m: [1.25, 9.2], size_m: [0.8, 0.6], front_yaw_rad: -1.5707963}
  - {id: bathroom_cabinet, room: bathroom, category: cabinet,
     names: [cabinet, bathroom cabinet, cupboard], center_m: [2.275, 8.0], size_m: [0.45, 0.8],
     front_yaw_rad: 3.1415927}

scenarios:
  - {id: glasses, object: glasses, names: [glasses, reading glasses, spectacles],
     'on': nightstand_west, offset_m: [0.0, 0.05], object_height_m: 0.05}
  - {id: phone, object: phone, names: [phone, mobile, cell phone], 'on': dresser,
     offset_m: [0.0, -0.3], object_height_m: 0.02}
  - {id: keys, object: keys, names: [keys, house keys], 'on': dining_table,
     offset_m: [-0.5, 0.2], object_height_m: 0.03}
  - {id: mug, object: mug, names: [mug, cup, coffee mug], 'on': island,
     offset_m: [0.1, -0.4], object_height_m: 0.1}
  - {id: remote, object: remote control, names: [remote, remote control, clicker],
     'on': coffee_table, offset_m: [0.3, 0.0], object_height_m: 0.03}
  - {id: pills, object: pill bottle, names: [pill bottle, pills, medicine, tablets],
     'on': bathroom_cabinet, offset_m: [0.0, 0.2], object_height_m: 0.08}
  - {id: book, object: book, names: [book, novel, paperback], 'on': bedroom_desk,
     offset_m: [0.0, 0.25], object_height_m: 0.04}
  - {id: wallet, object: wallet, names: [wallet, purse], 'on': side_table,
     offset_m: [0.0, 0.0], object_height_m: 0.03}

distractors:
  - {object: lamp, 'on': nightstand_east, offset_m: [0.0, 0.0], object_height_m: 0.45}
  - {object: fruit bowl, 'on': counter, offset_m: [0.0, 0.5], object_height_m: 0.15}
  - {object: vase, 'on': tv_stand, offset_m: [0.5, 0.0], object_height_m: 0.3}
  - {object: newspaper, 'on': dining_table, offset_m: [0.45, 0.25], object_height_m: 0.01}
