# Furniture kinds: what a piece of furniture of each kind is like, as data.
#
# A world file's furniture names its kind in `category`; every property a world file leaves
# out of a furniture entry comes from its kind here. A world file may add kinds or override
# fields of these in its own `kinds:` section (see scenarios/homes/README.md).
#
# Fields of every kind:
#   has_top       its top can hold a small object the robot is sent to fetch (a table, a
#                 counter, a bed; not a couch's cushions, not a fridge whose top is above
#                 the 1 m sensor)
#   table_like    counts as "a table" when a description says only "the table"
#   height_m      typical height of its top surface, metres
#   size_m        typical footprint [along its width, along its depth], metres; generators
#                 place it with its width along the wall it stands against
#   front         what its intrinsic front is (front_yaw_rad points that way); for people
#   against_wall  usually stands with its back to a wall
#   sides         whose left and right its sides are called by: "own" (default), those of
#                 someone using it from its front (a couch's left as sat on); "facing", those
#                 of someone standing at its front and facing it (the left side of a bed as
#                 seen from its foot)
#
# A kind's name is what people call it, lower case, spaces between words.
format: fetch-furniture-kinds/1
kinds:
  # --- tables -------------------------------------------------------------------------
  table:
    {has_top: true, table_like: true, height_m: 0.75, size_m: [1.2, 0.8],
     front: "any long side", against_wall: false}
  dining table:
    {has_top: true, table_like: true, height_m: 0.75, size_m: [1.6, 0.9],
     front: "a long side", against_wall: false}
  coffee table:
    {has_top: true, table_like: true, height_m: 0.45, size_m: [1.0, 0.5],
     front: "the side facing away from the couch", against_wall: false}
  end table:
    {has_top: true, table_like: true, height_m: 0.6, size_m: [0.5, 0.5],
     front: "the side facing into the room", against_wall: false}
  side table:
    {has_top: true, table_like: true, height_m: 0.6, size_m: [0.5, 0.5],
     front: "the side facing into the room", against_wall: false}
  console table:
    {has_top: true, table_like: true, height_m: 0.8, size_m: [1.2, 0.35],
     front: "the side away from the wall", against_wall: true}
  nightstand:
    {has_top: true, table_like: true, height_m: 0.6, size_m: [0.45, 0.45],
     front: "the drawer side", against_wall: true}
  desk:
    {has_top: true, table_like: true, height_m: 0.75, size_m: [1.3, 0.6],
     front: "the side where one sits", against_wall: true}
  # --- storage with a top -------------------------------------------------------------
  dresser:
    {has_top: true, table_like: false, height_m: 0.9, size_m: [1.4, 0.5],
     front: "the drawer side", against_wall: true}
  sideboard:
    {has_top: true, table_like: false, height_m: 0.85, size_m: [1.6, 0.45],
     front: "the door side", against_wall: true}
  cabinet:
    {has_top: true, table_like: false, height_m: 0.9, size_m: [0.8, 0.45],
     front: "the door side", against_wall: true}
  tv stand:
    {has_top: true, table_like: false, height_m: 0.55, size_m: [1.4, 0.45],
     front: "the screen side", against_wall: true}
  # shelves hold objects at several heights; height_m is the reach of its top
  bookshelf:
    {has_top: true, table_like: false, height_m: 1.8, size_m: [1.0, 0.35],
     front: "the open side", against_wall: true}
  # --- kitchen ------------------------------------------------------------------------
  counter:
    {has_top: true, table_like: false, height_m: 0.9, size_m: [2.0, 0.6],
     front: "the side one works from", against_wall: true}
  island:
    {has_top: true, table_like: false, height_m: 0.9, size_m: [1.6, 0.9],
     front: "the side with the stools", against_wall: false}
  stove:
    {has_top: false, table_like: false, height_m: 0.9, size_m: [0.6, 0.6],
     front: "the oven door", against_wall: true}
  sink:
    {has_top: false, table_like: false, height_m: 0.9, size_m: [0.8, 0.6],
     front: "the side one washes from", against_wall: true}
  # its top is above the sensor: nothing on it can be seen, so nothing is placed there
  fridge:
    {has_top: false, table_like: false, height_m: 1.8, size_m: [0.7, 0.7],
     front: "the door side", against_wall: true}
  # --- beds ---------------------------------------------------------------------------
  bed:
    {has_top: true, table_like: false, height_m: 0.6, size_m: [2.0, 1.6],
     front: "the foot of the bed", against_wall: true, sides: facing}
  # --- seats (a cushion is not where a small object is kept) ---------------------------
  couch:
    {has_top: false, table_like: false, height_m: 0.85, size_m: [2.1, 0.9],
     front: "the seat side", against_wall: true}
  armchair:
    {has_top: false, table_like: false, height_m: 0.9, size_m: [0.8, 0.8],
     front: "the seat side", against_wall: false}
  chair:
    {has_top: false, table_like: false, height_m: 0.9, size_m: [0.5, 0.5],
     front: "the seat side", against_wall: false}
  # an upholstered footstool with a flat top people put trays and books on
  ottoman:
    {has_top: true, table_like: false, height_m: 0.45, size_m: [0.6, 0.6],
     front: "any side", against_wall: false}
  # --- other --------------------------------------------------------------------------
  piano:
    {has_top: true, table_like: false, height_m: 1.1, size_m: [1.5, 0.6],
     front: "the keyboard side", against_wall: true}
  washing machine:
    {has_top: true, table_like: false, height_m: 0.85, size_m: [0.6, 0.6],
     front: "the door side", against_wall: true}
  plant:
    {has_top: false, table_like: false, height_m: 1.2, size_m: [0.5, 0.5],
     front: "any side", against_wall: false}
