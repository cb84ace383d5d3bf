# The template corpus of the paper (section II.A and IV), as data. `generate.py` assembles
# one description per scenario x instruction x landmark x age x addressee (plus the
# "alt" path descriptions below), dedupes identical texts, and writes the gold from the
# parts it assembles. Every choice among phrasings is a deterministic hash of the slot and
# of the conditions the slot depends on (an age-invariant slot reads the same for older and
# younger speakers, as in the paper's two How-Robot examples).
#
# Age (paper II.A): older adults say "door" and "take" more; younger ones "walk straight".
# Addressee: robot = fewer words, the speaker's own perspective ("on the right");
# human = more words, the addressee's perspective ("on your right").
# Structures: how = [Move] + [Direction] + [Move] + [Direction] + [Goal];
#             where = [Target] + [In] + [Room] + [Room Reference].
format: fetch-corpus-templates/1
seed: fetch-corpus/1

# {side} is left/right, {room} the room's name. Each move is one motion clause.
moves:
  # walking the hallway up to the door (the next move turns into the room)
  hall:
    older:
      robot: ["go down the hall", "go straight down the hall"]
      human: ["go down the hallway", "go straight down the hallway", "walk down the hallway"]
    younger:
      robot: ["walk straight", "walk straight down the hall"]
      human: ["walk straight down the hallway", "walk straight down the hall"]
  # turning to the door and passing it (an older speaker's move)
  turn_enter:
    older:
      robot: ["take a {side} through the door", "take the door on the {side}"]
      human: ["take the door on your {side}", "go through the door on your {side}"]
    younger:
      robot: ["go through the door on the {side}"]
      human: ["go through the door on your {side}"]
  # the same, past doors nearer on that side ({nth}: second, third, ...)
  turn_enter_nth:
    older:
      robot: ["take the {nth} door on the {side}"]
      human: ["take the {nth} door on your {side}", "go through the {nth} door on your {side}"]
    younger:
      robot: ["go through the {nth} door on the {side}"]
      human: ["go through the {nth} door on your {side}"]
  # turning toward the room without naming the door (the next move walks in)
  turn_hall:
    older:
      robot: ["take a {side}"]
      human: ["take a {side}"]
    younger:
      robot: ["take a {side}", "turn {side}"]
      human: ["turn to your {side}", "take a {side}"]
  # turning and naming the room entered: ORMRP "take a right" + ORMTP "into the living room"
  turn_into:
    older:
      robot: ["take a {side}|into the {room}"]
      human: ["take a {side}|into the {room}"]
    younger:
      robot: ["take a {side}|into the {room}", "turn {side}|into the {room}"]
      human: ["turn to your {side}|into the {room}", "take a {side}|into the {room}"]
  # walking up to a door in a room that is no hallway (the next move turns to it)
  straight:
    older:
      robot: ["go straight", "go straight ahead"]
      human: ["go straight ahead", "walk straight ahead"]
    younger:
      robot: ["walk straight", "go straight"]
      human: ["walk straight ahead", "keep walking straight"]
  # a door straight ahead, walked through
  through:
    older:
      robot: ["go through the door ahead", "go straight through the door"]
      human: ["go through the door in front of you", "go straight through the door"]
    younger:
      robot: ["walk straight through the door", "go through the door ahead"]
      human: ["walk straight through the door", "go through the door in front of you"]
  # facing the way first (a door behind the robot, or off its way)
  turn_around:
    robot: ["turn around"]
    human: ["turn around", "turn all the way around"]
  # inside the room: age-invariant (both of the paper's examples say "Go forward and turn right")
  forward:
    robot: ["go forward", "go straight", "keep going straight"]
    human: ["go forward all the way to the wall", "walk straight ahead to the far wall",
            "keep going forward to the wall"]
  halfway:
    robot: ["go halfway into the room", "walk to the middle of the room"]
    human: ["walk about halfway across the room", "go forward to the middle of the room"]
  few_steps:
    robot: ["go forward a few steps", "take a few steps forward"]
    human: ["walk forward a few steps", "take a couple of steps forward"]
  turn:
    robot: ["turn {side}", "take a {side}"]
    human: ["turn to your {side}", "make a {side} turn", "turn {side}"]

# How the clauses are joined, by number of moves; {0}.. are moves, {goal} the goal clause;
# "any": for other numbers, {moves} is "{0}, {1}, ..., then {n-1}".
how_patterns:
  1: ["{0} and {goal}.", "{0}, and {goal}."]
  2: ["{0} and {1}, and {goal}.", "{0}, then {1}, and {goal}."]
  any: ["{moves}, and {goal}.", "{moves} and {goal}."]
  3: ["{0}. {1} and {2} and {goal}.", "{0}, {1}, then {2}, and {goal}.",
      "{0}. {1}, then {2} and {goal}."]
  4: ["{0} and {1}. {2} and {3} and {goal}.", "{0}, {1}. {2}, {3}, and {goal}.",
      "{0} and {1}, then {2} and {3}, and {goal}."]

# The goal clause of a how description; the landmark variants add to it (paper II.A:
# "...you'll find the glasses case" / "...on the table" / "...on the table next to the couch").
how_goal:
  robot: ["you'll find {obj}", "you will find {obj}", "you'll see {obj}"]
  human: ["you will see {obj}", "you will find {obj}", "you should see {obj}"]

# Where descriptions. Parts: {obtp} object target, {room} ORMTP, {side} ORMRP, {rest} the
# room reference (regions, furniture). Patterns are chosen by age and addressee.
where_patterns:
  older:
    robot: [obtp_first]
    human: [look, obtp_first]
  younger:
    robot: [obtp_first, room_first]
    human: [find, if_go, look]
# the room's side seen from the hallway (ORMRP under the ORMTP)
room_side:
  older:
    robot: ["on the {side}", "through the door on the {side}"]
    human: ["on your {side}", "through the door on your {side}"]
  younger:
    robot: ["on the {side}", "to the {side}"]
    human: ["on your {side}", "to your {side}"]

# the room seen from the start when it is neither left nor right (ahead, behind, or the
# robot is in it already)
room_side_other:
  ahead:
    robot: ["straight ahead", "ahead"]
    human: ["straight ahead of you", "in front of you"]
  behind:
    robot: ["behind", "behind the robot"]
    human: ["behind you", "at your back"]
  here:
    robot: ["where you are", "where the robot is"]
    human: ["where you are", "right where you are"]
# names that make a room a hallway ("go down the hall"); other rooms are crossed "straight"
hall_names: [hallway, hall, corridor, passage, landing]

# Room references that name no furniture. kind viewer = the paper's ROBOT reference, judged
# from the pose the description takes; kind region = a part of the room seen from there.
regions:
  right_side: {kind: viewer, relation: right,
               robot: ["to the right side", "on the right side"],
               human: ["on your right", "to your right"]}
  left_side: {kind: viewer, relation: left,
              robot: ["to the left side", "on the left side"],
              human: ["on your left", "to your left"]}
  ahead: {kind: viewer, relation: front,
          robot: ["straight ahead"],
          human: ["straight ahead of you", "in front of you"]}
  middle: {kind: region, region: middle,
           phrases: ["in the middle of the room", "in the center of the room"]}
  far: {kind: region, region: far,
        phrases: ["at the far end of the room", "at the back of the room"]}
  near: {kind: region, region: near,
         phrases: ["at the near end of the room", "on the near side of the room"]}
  far_wall: {kind: region, region: far_wall,
             phrases: ["against the back wall", "by the far wall", "along the back wall"]}
  right_wall: {kind: region, region: right_wall,
               phrases: ["against the right wall", "along the right wall"]}
  far_left_corner: {kind: region, region: far_left_corner,
                    phrases: ["in the far left corner", "in the back left corner"]}

# Furniture relations of path landmarks ({g} = the ground's name).
relations:
  behind: ["behind the {g}", "in back of the {g}"]
  front: ["in front of the {g}"]
  left: ["to the left of the {g}", "on the left side of the {g}"]
  right: ["to the right of the {g}", "on the right side of the {g}"]
  next_to: ["next to the {g}", "beside the {g}", "by the {g}"]
  foot_of: ["at the foot of the {g}"]   # a named intrinsic part: never frame-ambiguous

# Only a bed has a foot ("at the foot of the bed": its intrinsic front).
foot_of_kinds: [bed]

# In-room moves tried, for a home without hand-written scenarios (each walked before use).
inside_candidates:
  - [forward, turn left]
  - [forward, turn right]
  - [halfway, turn left]
  - [halfway, turn right]
  - [few_steps, turn left]
  - [few_steps, turn right]
  - [turn left, forward]
  - [turn right, forward]
  - [turn left, few_steps]
  - [turn right, few_steps]
  - [forward]
  - [few_steps]
  - [halfway]
  - [turn left]
  - [turn right]
  - []   # the goal is in view on walking in
# Phrasings tried after a slot's own pool for a home without hand-written scenarios (every
# human "forward" of the pool says "to the wall", which furniture in the way makes false).
fallback_moves:
  forward:
    human: ["keep walking forward", "walk straight ahead"]

# The hand-written scenarios below are this home's; any other home's are derived from its
# world file (scenarios/corpus/spec.py).
home: two_room_home

# Per scenario: object phrases, names of the target furniture, the in-room route options
# (after the room is entered), and the references. `path` lists, per instruction, the
# relation of the four path descriptions in the order older-robot, older-human,
# younger-robot, younger-human; `frame` is the frame the speaker meant. `alt` adds path
# descriptions with a second relation (id suffix -alt), mostly the frame-ambiguous wording
# the paper's design calls for ("in front of the couch" seen from the door).
scenarios:
  fork:
    object: {robot: ["the fork"], human: ["the fork"]}
    furniture: {robot: ["table"], human: ["long table", "table", "sofa table"]}
    inside: [[halfway, turn right], [few_steps, turn right]]
    how_view: [front, left]
    where_regions: {robot: [[right_side], [middle]], human: [[middle, right_side], [ahead]]}
    grounds: {couch: ["couch", "sofa"]}
    path:
      where: [{relation: behind, ground: couch, frame: intrinsic},
              {relation: next_to, ground: couch},
              {relation: front, ground: couch, frame: relative},
              {relation: behind, ground: couch, frame: intrinsic}]
      how: [{relation: next_to, ground: couch},
            {relation: front, ground: couch, frame: relative},
            {relation: behind, ground: couch, frame: intrinsic},
            {relation: next_to, ground: couch}]
    alt: [{instruction: where, age: older, addressee: robot,
           path: {relation: front, ground: couch, frame: relative}},
          {instruction: how, age: older, addressee: robot,
           path: {relation: front, ground: couch, frame: relative}}]
  glasses_case:
    object: {robot: ["the glasses case"], human: ["the glasses case", "my glasses case"]}
    furniture: {robot: ["table"], human: ["small table", "end table", "little table"]}
    inside: [[forward, turn right]]
    how_view: [front, right]
    where_regions: {robot: [[far], [right_side], [far_wall]], human: [[far, right_side], [far_wall, ahead]]}
    grounds: {couch: ["couch", "sofa"]}
    path:
      where: [{relation: next_to, ground: couch},
              {relation: behind, ground: couch, frame: relative},
              {relation: left, ground: couch, frame: intrinsic},
              {relation: next_to, ground: couch}]
      how: [{relation: next_to, ground: couch},
            {relation: left, ground: couch, frame: intrinsic},
            {relation: next_to, ground: couch},
            {relation: left, ground: couch, frame: relative}]
    alt: [{instruction: where, age: older, addressee: robot,
          path: {relation: behind, ground: couch, frame: relative}}]
  statue:
    object: {robot: ["the statue"], human: ["the statue", "the little statue"]}
    furniture: {robot: ["table"], human: ["small table", "side table", "little table"]}
    inside: [[forward, turn left]]
    how_view: [front]
    where_regions: {robot: [[far_left_corner], [far], [left_side]], human: [[far_left_corner, left_side], [far, left_side]]}
    grounds: {armchair: ["armchair", "chair", "recliner"]}
    path:
      where: [{relation: next_to, ground: armchair},
              {relation: left, ground: armchair, frame: relative},
              {relation: right, ground: armchair, frame: intrinsic},
              {relation: next_to, ground: armchair}]
      how: [{relation: behind, ground: armchair, frame: relative},
            {relation: next_to, ground: armchair},
            {relation: behind, ground: armchair, frame: relative},
            {relation: next_to, ground: armchair}]
    alt: [{instruction: where, age: younger, addressee: robot,
          path: {relation: left, ground: armchair, frame: relative}}]
  laptop:
    object: {robot: ["the laptop"], human: ["the laptop", "my laptop"]}
    furniture: {robot: ["desk", "table"], human: ["desk", "computer desk"]}
    inside: [[few_steps, turn right], [halfway, turn right]]
    how_view: [front, left]
    where_regions: {robot: [[right_side], [right_wall]], human: [[right_wall, right_side], [right_side]]}
    grounds: {desk_chair: ["chair", "desk chair"]}
    path:
      where: [{relation: behind, ground: desk_chair, frame: relative},
              {relation: next_to, ground: desk_chair},
              {relation: front, ground: desk_chair, frame: intrinsic},
              {relation: next_to, ground: desk_chair}]
      how: [{relation: next_to, ground: desk_chair},
            {relation: next_to, ground: desk_chair},
            {relation: front, ground: desk_chair, frame: intrinsic},
            {relation: next_to, ground: desk_chair}]
    alt: [{instruction: where, age: younger, addressee: robot,
          path: {relation: behind, ground: desk_chair, frame: relative}}]
  monitor:
    object: {robot: ["the monitor"], human: ["the monitor", "the computer monitor"]}
    furniture: {robot: ["table"], human: ["round table", "small table", "little table"]}
    inside: [[few_steps, turn left], [turn left, forward]]
    how_view: [front]
    where_regions: {robot: [[left_side], [near]], human: [[left_side], [near, left_side]]}
    grounds: {bed: ["bed"], dresser: ["dresser", "chest of drawers"]}
    path:
      where: [{relation: foot_of, ground: bed},
              {relation: left, ground: bed, frame: relative},
              {relation: front, ground: dresser, frame: intrinsic},
              {relation: foot_of, ground: bed}]
      how: [{relation: foot_of, ground: bed},
            {relation: front, ground: dresser, frame: intrinsic},
            {relation: foot_of, ground: bed},
            {relation: foot_of, ground: bed}]
    alt: [{instruction: where, age: younger, addressee: human,
          path: {relation: left, ground: bed, frame: relative}}]
  mug:
    object: {robot: ["the mug"], human: ["the mug", "my coffee mug"]}
    furniture: {robot: ["nightstand", "table"], human: ["nightstand", "night stand", "bedside table"]}
    inside: [[forward, turn left]]
    how_view: [front]
    where_regions: {robot: [[far_wall], [ahead], [far]], human: [[far, ahead], [far_wall]]}
    grounds: {bed: ["bed"]}
    path:
      where: [{relation: next_to, ground: bed},
              {relation: left, ground: bed, frame: intrinsic},
              {relation: right, ground: bed, frame: relative},
              {relation: next_to, ground: bed}]
      how: [{relation: next_to, ground: bed},
            {relation: next_to, ground: bed},
            {relation: next_to, ground: bed},
            {relation: next_to, ground: bed}]
    alt: [{instruction: where, age: younger, addressee: human,
          path: {relation: right, ground: bed, frame: relative}}]

# The paper's own wording, reproduced exactly: slot choices pinned to index 0 for matching
# record ids (the glasses case How-Robot examples of section II.A), and Figure 1's text.
pinned_first_choice: ["glasses_case-how-*-robot"]
figure_1: {id: fork-where-path-older-robot, region: right_side}
