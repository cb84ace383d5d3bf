# What the procedural home generator (scenarios/homes/generate.py) draws from: the robot,
# room types with the names people call them, the furniture it places (names, footprint
# ranges, top height) and the small objects it hides. Metres throughout.
format: fetch-home-parts/1

# The robot every generated home is written for (the paper's Pioneer 3DX with a Kinect).
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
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

# Room types: the names a person uses for one (the first is the usual one), and the range
# of each side of its rectangle [shortest, longest]. A hallway's `side_m` is its width.
rooms:
  hallway: {names: [[hallway, hall, corridor], [hall, hallway, passage], [corridor, hallway, hall]],
            side_m: [1.5, 2.0]}
  living room: {names: [[living room, lounge, sitting room], [lounge, living room, sitting room],
                        [sitting room, living room, lounge], [family room, living room, den]],
                side_m: [3.6, 5.4]}
  bedroom: {names: [[bedroom, bed room], [bedroom, master bedroom], [bedroom, sleeping room]],
            side_m: [3.2, 4.6]}
  guest room: {names: [[guest room, spare bedroom, second bedroom], [spare bedroom, guest room],
                       [second bedroom, spare room, guest room]],
               side_m: [3.0, 4.0]}
  kitchen: {names: [[kitchen], [kitchen, cookhouse], [kitchen, galley]], side_m: [2.8, 4.8]}
  dining room: {names: [[dining room, dining area], [dining room, diner, eating area]],
                side_m: [3.2, 4.6]}
  study: {names: [[study, office, den], [office, study, home office], [study, library, den]],
          side_m: [2.8, 3.8]}

# Furniture the generator places, by kind: each must be a kind of
# shared/data/furniture_kinds.yaml, which gives its height, whether its top holds objects
# (has_top) and whether it counts as a table. names: what a person may call it (the first
# is the usual one). width_m: its extent along the wall it stands against (or its long
# side), depth_m: the other extent, each [min, max].
furniture:
  bed: {names: [bed], width_m: [1.4, 1.8], depth_m: [2.0, 2.1]}
  nightstand: {names: [nightstand, night stand, bedside table, night table, table],
               width_m: [0.4, 0.5], depth_m: [0.4, 0.45]}
  dresser: {names: [dresser, chest of drawers, drawers], width_m: [1.0, 1.4],
            depth_m: [0.45, 0.5]}
  couch: {names: [couch, sofa, settee], width_m: [1.8, 2.2], depth_m: [0.85, 0.95]}
  coffee table: {names: [coffee table, low table, table], width_m: [0.9, 1.2],
                 depth_m: [0.45, 0.6]}
  end table: {names: [end table, side table, little table, small table, table],
              width_m: [0.45, 0.55], depth_m: [0.45, 0.55]}
  armchair: {names: [armchair, chair, easy chair, recliner], width_m: [0.75, 0.85],
             depth_m: [0.75, 0.85]}
  side table: {names: [side table, small table, little table, table], width_m: [0.45, 0.5],
               depth_m: [0.45, 0.5]}
  tv stand: {names: [tv stand, tv, television, entertainment center], width_m: [1.2, 1.6],
             depth_m: [0.4, 0.45]}
  bookshelf: {names: [bookshelf, bookcase, shelves, shelf], width_m: [0.8, 1.2],
              depth_m: [0.3, 0.35]}
  console table: {names: [console table, hall table, narrow table, table], width_m: [0.9, 1.2],
                  depth_m: [0.3, 0.35]}
  sideboard: {names: [sideboard, buffet, credenza], width_m: [1.2, 1.6], depth_m: [0.45, 0.5]}
  desk: {names: [desk, writing desk, computer desk, table], width_m: [1.1, 1.4],
         depth_m: [0.55, 0.65]}
  chair: {names: [chair], width_m: [0.45, 0.5], depth_m: [0.45, 0.5]}
  dining table: {names: [dining table, table, kitchen table], width_m: [1.4, 1.8],
                 depth_m: [0.8, 0.9]}
  table: {names: [table, kitchen table, small table], width_m: [0.8, 1.0],
          depth_m: [0.7, 0.8]}
  counter: {names: [counter, countertop, worktop, kitchen counter], width_m: [0.8, 1.6],
            depth_m: [0.6, 0.6]}
  stove: {names: [stove, cooker, range, oven], width_m: [0.6, 0.6], depth_m: [0.6, 0.6]}
  sink: {names: [sink, kitchen sink], width_m: [0.8, 1.0], depth_m: [0.6, 0.6]}
  fridge: {names: [fridge, refrigerator], width_m: [0.7, 0.8], depth_m: [0.65, 0.7]}
  island: {names: [island, kitchen island, counter], width_m: [1.2, 1.8], depth_m: [0.8, 0.9]}

# Small objects a scenario asks the robot to find: names (the first is the usual one) and
# how tall the object stands on its top.
targets:
  keys: {names: [keys, key, keyring, car keys, house keys], height_m: 0.03}
  glasses case: {names: [glasses case, glasses, eyeglasses case, case for my glasses],
                 height_m: 0.05}
  mug: {names: [mug, cup, coffee mug], height_m: 0.1}
  phone: {names: [phone, cell phone, mobile, mobile phone, cellphone], height_m: 0.02}
  remote: {names: [remote, remote control, tv remote, clicker], height_m: 0.03}
  book: {names: [book, novel, paperback], height_m: 0.04}
  wallet: {names: [wallet, purse, billfold], height_m: 0.03}
  pill box: {names: [pill box, pillbox, pills, medicine box, pill case], height_m: 0.04}

# Objects that lie about in every scenario of a home and are never the target.
distractors:
  lamp: {height_m: 0.45}
  vase: {height_m: 0.3}
  plant: {height_m: 0.35}
  candle: {height_m: 0.12}
  bowl: {height_m: 0.08}
  picture frame: {height_m: 0.2}
  tissue box: {height_m: 0.12}
