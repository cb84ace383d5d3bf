# A ground-floor garden flat. Its one large open-plan room runs east-west: the kitchen and
# dining end at the west (a counter along the west wall, fridge, stove and sink along the
# south wall, a small dining table with two chairs, a sideboard against the north wall) and
# the living end at the east (couch against the south wall, coffee table in front of it, a
# tv stand facing it across the room, a side table beside the couch). A 1.4 m opening in
# the east wall leads into a conservatory (an armchair with a side table like the living
# room's, a bistro table, a plant). North of the big room, each opening into it, are the
# bedroom (double bed with its head to the west wall between two nightstands, an ottoman at
# its foot, a wardrobe, a dressing table) and a box room used as an office (desk and chair,
# bookshelf, a filing cabinet). The robot starts in the bedroom facing east. The wardrobe
# (no top the robot can see) and the dressing table are kinds this file adds.
#
# Frame: x east, y north, metres, radians (yaw 0 faces east, pi/2 north). Open-plan room
# 7 m by 4.5 m, conservatory 3 m by 3.5 m, bedroom 4 m square, box room 3 m square; doors
# 0.9 m. Walls are derived from the rooms and doors. Furniture takes height_m, table_like
# and has_top from its kind (shared/data/furniture_kinds.yaml, or kinds: below).
format: fetch-world/1
name: garden_flat

robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  start: {x_m: 2.95, y_m: 5.6, yaw_rad: 0.0}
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
  # a tall closed cupboard for clothes; its top is far above the sensor
  wardrobe:
    {has_top: false, table_like: false, height_m: 2.0, size_m: [1.2, 0.6],
     front: "the door side", against_wall: true}
  dressing table:
    {has_top: true, table_like: true, height_m: 0.75, size_m: [1.0, 0.45],
     front: "the side where one sits, facing the mirror", against_wall: true}

rooms:
  - id: open_plan
    names: [kitchen, living room, lounge, open-plan room, kitchen-living room]
    polygon_m: [[0.0, 0.0], [7.0, 0.0], [7.0, 4.5], [0.0, 4.5]]
  - id: conservatory
    names: [conservatory, sun room, garden room]
    polygon_m: [[7.0, 0.5], [10.0, 0.5], [10.0, 4.0], [7.0, 4.0]]
  - id: bedroom
    names: [bedroom, master bedroom]
    polygon_m: [[0.0, 4.5], [4.0, 4.5], [4.0, 8.5], [0.0, 8.5]]
  - id: box_room
    names: [box room, office, study, spare room]
    polygon_m: [[4.0, 4.5], [7.0, 4.5], [7.0, 7.5], [4.0, 7.5]]

doors:
  - {id: conservatory_opening, between: [open_plan, conservatory], wall_x_m: 7.0,
     y_from_m: 1.6, y_to_m: 3.0}
  - {id: bedroom_door, between: [open_plan, bedroom], wall_y_m: 4.5, x_from_m: 3.0,
     x_to_m: 3.9}
  - {id: box_room_door, between: [open_plan, box_room], wall_y_m: 4.5, x_from_m: 6.0,
     x_to_m: 6.9}

furniture:
  # --- open-plan room: kitchen and dining (west end) ---
  - {id: counter, room: open_plan, category: counter, names: [counter, worktop, kitchen counter],
     center_m: [0.3, 1.9], size_m: [0.6, 2.6], front_yaw_rad: 0.0}
  - {id: fridge, room: open_plan, category: fridge, names: [fridge, refrigerator],
     center_m: [0.35, 4.15], size_m: [0.7, 0.7], front_yaw_rad: 0.0}
  - {id: stove, room: open_plan, category: stove, names: [stove, cooker, hob],
     center_m: [1.3, 0.3], size_m: [0.6, 0.6], front_yaw_rad: 1.5707963}
  - {id: sink, room: open_plan, category: sink, names: [sink, kitchen sink],
     center_m: [2.1, 0.3], size_m: [0.8, 0.6], front_yaw_rad: 1.5707963}
  - {id: dining_table, room: open_plan, category: dining table,
     names: [dining table, kitchen table, table], center_m: [2.2, 2.4], size_m: [1.2, 0.8],
     front_yaw_rad: -1.5707963}
  - {id: dining_chair_west, room: open_plan, category: chair, names: [chair, dining chair],
     center_m: [1.9, 1.55], size_m: [0.45, 0.45], front_yaw_rad: 1.5707963}
  - {id: dining_chair_east, room: open_plan, category: chair, names: [chair, dining chair],
     center_m: [2.5, 1.55], size_m: [0.45, 0.45], front_yaw_rad: 1.5707963}
  - {id: sideboard, room: open_plan, category: sideboard, names: [sideboard, buffet],
     center_m: [1.7, 4.275], size_m: [1.4, 0.45], front_yaw_rad: -1.5707963}
  # --- open-plan room: living (east end) ---
  - {id: couch, room: open_plan, category: couch, names: [couch, sofa, settee],
     center_m: [4.95, 0.45], size_m: [2.1, 0.9], front_yaw_rad: 1.5707963}
  - {id: coffee_table, room: open_plan, category: coffee table,
     names: [coffee table, table, low table], center_m: [4.95, 1.55], size_m: [1.0, 0.5],
     front_yaw_rad: 1.5707963}
  - {id: tv_stand, room: open_plan, category: tv stand, names: [tv stand, tv, television],
     center_m: [4.95, 4.3], size_m: [0.9, 0.4], front_yaw_rad: -1.5707963}
  - {id: living_side_table, room: open_plan, category: side table,
     names: [side table, small table, table], center_m: [6.35, 0.3], size_m: [0.5, 0.5],
     front_yaw_rad: 1.5707963}
  # --- conservatory ---
  - {id: armchair, room: conservatory, category: armchair, names: [armchair, chair, easy chair],
     center_m: [9.5, 2.9], size_m: [0.8, 0.8], front_yaw_rad: 3.1415927}
  - {id: sunroom_side_table, room: conservatory, category: side table,
     names: [side table, small table, table], center_m: [9.65, 3.65], size_m: [0.5, 0.5],
     front_yaw_rad: 3.1415927}
  - {id: bistro_table, room: conservatory, category: table,
     names: [table, bistro table, garden table], center_m: [9.3, 1.2], size_m: [0.8, 0.8],
     front_yaw_rad: 3.1415927}
  - {id: plant, room: conservatory, category: plant, names: [plant, pot plant],
     center_m: [7.4, 0.9], size_m: [0.5, 0.5], front_yaw_rad: 0.0}
  # --- bedroom ---
  - {id: bed, room: bedroom, category: bed, names: [bed, double bed],
     center_m: [1.0, 6.5], size_m: [2.0, 1.6], front_yaw_rad: 0.0}
  - {id: nightstand_north, room: bedroom, category: nightstand,
     names: [nightstand, night stand, bedside table, table], center_m: [0.225, 7.55],
     size_m: [0.45, 0.45], front_yaw_rad: 0.0}
  - {id: nightstand_south, room: bedroom, category: nightstand,
     names: [nightstand, night stand, bedside table, table], center_m: [0.225, 5.45],
     size_m: [0.45, 0.45], front_yaw_rad: 0.0}
  - {id: ottoman, room: bedroom, category: ottoman, names: [ottoman, bench, footstool],
     center_m: [2.35, 6.5], size_m: [0.5, 1.0], front_yaw_rad: 0.0}
  - {id: wardrobe, room: bedroom, category: wardrobe, names: [wardrobe, closet],
     center_m: [1.6, 4.8], size_m: [1.2, 0.6], front_yaw_rad: 1.5707963}
  - {id: dressing_table, room: bedroom, category: dressing table,
     names: [dressing table, vanity, table], center_m: [3.75, 7.6], size_m: [0.5, 1.0],
     front_yaw_rad: 3.1415927}
  # --- box room ---
  - {id: desk, room: box_room, category: desk, names: [desk, table],
     center_m: [5.2, 7.2], size_m: [1.3, 0.6], front_yaw_rad: -1.5707963}
  - {id: desk_chair, room: box_room, category: chair, names: [chair, desk chair],
     center_m: [5.2, 6.45], size_m: [0.5, 0.5], front_yaw_rad: 1.5707963}
  - {id: bookshelf, room: box_room, category: bookshelf, names: [bookshelf, bookcase, shelves],
     center_m: [4.175, 5.9], size_m: [0.35, 1.0], front_yaw_rad: 0.0}
  - {id: filing_cabinet, room: box_room, category: cabinet,
     names: [cabinet, filing cabinet, drawers], center_m: [6.775, 6.9], size_m: [0.45, 0.8],
     front_yaw_rad: 3.1415927}

scenarios:
  - {id: phone, object: phone, names: [phone, mobile, cell phone], 'on': ottoman,
     offset_m: [0.0, -0.25], object_height_m: 0.02}
  - {id: keys, object: keys, names: [keys, house keys, car keys], 'on': sideboard,
     offset_m: [-0.5, 0.0], object_height_m: 0.03}
  - {id: glasses_case, object: glasses case, names: [glasses case, spectacle case],
     'on': sunroom_side_table, offset_m: [0.0, 0.0], object_height_m: 0.04}
  - {id: pills, object: pill box, names: [pill box, pills, medicine, tablets],
     'on': nightstand_south, offset_m: [0.05, 0.0], object_height_m: 0.04}
  - {id: wallet, object: wallet, names: [wallet, purse], 'on': dressing_table,
     offset_m: [0.0, -0.25], object_height_m: 0.03}
  - {id: mug, object: mug, names: [mug, cup, coffee mug], 'on': desk,
     offset_m: [-0.4, 0.0], object_height_m: 0.1}

distractors:
  - {object: lamp, 'on': nightstand_north, offset_m: [0.0, 0.0], object_height_m: 0.45}
  - {object: fruit bowl, 'on': dining_table, offset_m: [0.0, 0.0], object_height_m: 0.15}
  - {object: book, 'on': living_side_table, offset_m: [0.0, 0.0], object_height_m: 0.04}
  - {object: vase, 'on': tv_stand, offset_m: [0.3, 0.0], object_height_m: 0.3}
