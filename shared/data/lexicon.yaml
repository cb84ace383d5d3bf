# The one lexicon of the language services: every word family the parser (services/parser)
# and the reasoner (services/reasoner) read, in one place, so that they cannot drift apart.
# Loaded by shared/lexicon.py; tests/unit/shared/test_shared_lexicon.py checks that both
# services read every word of the families below the same way.
#
# Words are lower case. A list may include another family by name: "@determiners" stands for
# every word of the family `determiners` (families of `words:` only). Multi-word entries
# ("chest of drawers", "you know") are split on spaces.
#
# A world file's own names extend this lexicon when it is loaded: a furniture item's names
# become words of its kind (its `category`), a room's names words of that room; a synonym
# below reaches the home through its kind ("the settee" is the home's couch even when the
# world file lists only [couch, sofa]).
format: fetch-lexicon/1

# --- furniture kinds and the words people use for them ------------------------------------
# kind -> names (the kind's own name first). A name here reaches an item of the home whose
# category or names belong to the same kind.
furniture:
  couch: [couch, sofa, settee, divan, loveseat, love seat, chesterfield, futon]
  armchair: [armchair, arm chair, recliner, easy chair, wing chair, wingback chair,
             reclining chair, lazy boy]
  chair: [chair]
  desk chair: [desk chair, office chair, computer chair, swivel chair]
  dining chair: [dining chair, kitchen chair]
  table: [table]
  coffee table: [coffee table, cocktail table, low table]
  side table: [side table, end table, lamp table, occasional table]
  console table: [console table, console, hall table, sofa table, sofa back table]
  dining table: [dining table, kitchen table, dinner table, dinner-table]
  desk: [desk, writing desk, computer desk, work desk]
  nightstand: [nightstand, night stand, bedside table, night table, bedside cabinet,
               nightstands, bedside tables, bedside locker, locker]
  dresser: [dresser, bureau, chest of drawers, tallboy, drawers, chest of drawer]
  bed: [bed, double bed, single bed, twin bed, king bed, queen bed]
  tv stand: [tv stand, telly stand, tv unit, telly unit, tv cabinet, tv table,
             entertainment center, entertainment centre, entertainment unit, media unit]
  television: [television, tv, telly, tv set, telly set]
  bookshelf: [bookshelf, bookcase, shelves, book shelf, book case, bookshelves, shelving,
              shelving unit]
  ottoman: [ottoman, footstool, foot stool, pouf, pouffe, footrest]
  counter: [counter, countertop, counter top, worktop, work top, work surface,
            kitchen counter]
  island: [island, kitchen island]
  sideboard: [sideboard, buffet, credenza]
  fridge: [fridge, refrigerator, fridge freezer]
  stove: [stove, cooker, range, hob]
  sink: [sink, basin]
  cabinet: [cabinet, cupboard]
  piano: [piano]

# Furniture words for any item, which name no kind: "on the table by the bed", "the stand".
generic_furniture: [table, furniture, surface, stand, shelf, cabinet, counter]
# Words for the object itself ("you'll find the target"): never a name of a kind.
generic_objects: [target, object, item]

# --- small objects and the words people use for them -----------------------------------------
# kind -> names, as for furniture: a name here reaches an object of the home (a scenario's
# target or another object lying about) whose name belongs to the same kind. People tell two
# items apart by what lies on them ("not the one with the tissues on it").
objects:
  tissue box: [tissue box, tissues, box of tissues, tissue, kleenex]
  picture frame: [picture frame, photo frame, photo, photograph, photos, photo in a frame]
  lamp: [lamp, table lamp, reading lamp, lampshade]
  vase: [vase, flowers, vase of flowers]
  bowl: [bowl]
  fruit bowl: [fruit bowl, bowl of fruit]
  candle: [candle, candles, candlestick]
  plant: [plant, pot plant, potted plant, houseplant, house plant]
  jewellery box: [jewellery box, jewelry box, jewel box, trinket box]
  remote: [remote, remote control, clicker, zapper, tv remote]
  pill box: [pill box, pillbox, pills, pill case, tablets]
  glasses case: [glasses case, specs case, spectacle case]

# --- rooms ----------------------------------------------------------------------------------
# room kind -> names. A name reaches the home's room of that kind (the one room whose names
# belong to the family; when several do, the one the family's first name names).
rooms:
  living room: [living room, lounge, sitting room, family room, den, front room, tv room,
                living area]
  study: [study, office, home office]
  kitchen: [kitchen, kitchenette]
  dining room: [dining room, dining area]
  bedroom: [bedroom, master bedroom, main bedroom, bed room]
  guest room: [guest room, spare room, box room, guest bedroom, spare bedroom, second bedroom]
  hallway: [hallway, hall, corridor, landing, passage, entryway, entrance hall, foyer]
  bathroom: [bathroom, toilet, loo, washroom, restroom, wc]
  garage: [garage]
  garden: [garden]
  basement: [basement, cellar]
  attic: [attic]
  laundry room: [laundry room, utility room, laundry]
  porch: [porch, veranda]
  conservatory: [conservatory, sunroom, sun room]

# --- closed-class word families ---------------------------------------------------------
words:
  determiners: [the, a, an, your, my, that, this, our, his, her, their]
  # doors and openings between rooms (the way in; "by the door" is the room's near side)
  doors: [door, doorway, entrance, opening, archway, doors]
  # a room (or item) named after one of these is passed on the way, not the goal ("walk
  # past the bedroom", "walk by the bedroom and into the den")
  passing: [past, by, beyond]
  # verbs of passing: "after you pass the living room" passes it too
  passing_verbs: [pass, passing]
  # ... and a move round an item ("go around the dining table and through the door")
  going_round: [around, round]
  # ... and these too when they come before a counted door ("after the first door")
  passing_a_door: ["@passing", "@passing_verbs", after]
  # counted doors or items ("the second door", "the first one on the left"); their places
  # are in `ordinal_places` below
  ordinals: [first, second, third, fourth, fifth, next, last, 1st, 2nd, 3rd, 4th, 5th, final]
  door_counts: [first, second, third, fourth, fifth, 1st, 2nd, 3rd, 4th, 5th, one]  # "take the second one on your left"
  door_picks: ["@ordinals", only]  # "the only door on the left": a way in

  # Words that open a new spatial phrase.
  phrase_starters: [in, on, at, to, into, onto, inside, behind, beside, besides, next, near,
                    by, between, across, against, under, underneath, beneath, past, through,
                    toward, towards, before, around, along, beyond, opposite, facing, halfway, close,
                    nearby, over, up, down, from, off, all, above, below, via, out,
                    nearest, closest, nearer, closer,
                    # viewer-relative adverbs open a phrase too: "you'll see it straight ahead"
                    straight, ahead, directly]
  # Starters that are adverbs, not prepositions: a copula before them keeps its phrase
  # ("the mug is" + "straight ahead of you", not "the mug is straight").
  adverb_starters: [straight, ahead, directly]
  # Prepositions of a path: a path phrase without a direction word joins the direction
  # phrase after it ("through the door" + "on the right" is one room reference).
  path_prepositions: [through, past, via, down, up, along, out, across]
  copulas: [is, are, was, were, "'s", be, sits, sitting, lies, lying, located, placed, kept,
            stays, "'re", been, set]
  # Words that make a furniture phrase a relation ("at the foot of"), not a support ("at").
  relation_words: [front, behind, back, next, beside, near, left, right, side, foot, head,
                   end, between, across, by, close, against, under, past, opposite, corner,
                   far, edge, middle, nearest, closest, nearer, closer]
  support_prepositions: [on, upon, onto, atop, at, top]
  on_words: [on, upon, onto, atop]
  taken_from: ["off", from]  # "grab the vase off it"
  destinations: [to, towards, toward, onto]  # "... to the desk": where a move ends
  origin_words: [from]  # where an arrival comes from: "as you come in from the hall"
  # verbs of fetching: a room named after "from" in their sentence is where the object is
  # ("bring the mug back from the guest room"), not a room a place is told from
  brought_from: [bring, fetch, get, grab, collect, take, pick, retrieve, fetched, brought]
  # words that may come before a dismissal of the room just said ("..., so skip that one")
  dismissal_leads: [and, but, so, now, just, oh, well, no]

  # --- moves ---
  # A move naming left or right with one of these is a turn ("head right", "swing left").
  turning_verbs: [turn, take, make, hang, veer, bear, swing, cut, hook]
  # A turn around (besides the phrases of turn_around): a turn verb, words of how far, then
  # one of the ends, last or before no determiner ("turn yourself all the way round", "spin
  # yourself around"; not "turn all the way round the bed")
  turn_around_verbs: [turn, spin, swing]
  turn_around_fill: [yourself, all, the, way, completely, fully, clean]
  turn_around_ends: [round, around]
  turn_verbs: ["@turning_verbs", go, head, step, move, walk]
  # Verbs of moving the body: a step of the route.
  travel_verbs: [go, walk, move, head, continue, keep, proceed, drive, step, come, travel,
                 pass, cross, enter, roll, follow]
  # Verbs that start a move clause but take no step of their own (a view, a stop, leaving).
  other_motion_verbs: [exit, leave, get, stop, face, look, spin, rotate]
  motion_verbs: ["@turn_verbs", "@travel_verbs", "@other_motion_verbs"]
  find_verbs: [find, see, spot, notice, get, grab, fetch, bring, pick, locate, look,
               "there's", there]
  # Imperatives that start a clause without a conjunction ("go down the hall go through ...").
  imperative_openers: [find, grab, fetch, bring, pick, look, check, search]
  # A move goes toward the furniture it names with one of these ("walk towards the dresser",
  # "head over to the bed", "go round the couch").
  toward_words: [towards, toward, to, round, around, up, over, across, for]
  # Words of a move or clause that takes the addressee into a room.
  entering: ["@doors", through, enter, into, inside, room]
  # A move of only a verb and these words is the entering itself ("go in", "step inside",
  # "go through that door", "go in a step"): the robot has just done it.
  entering_only: [in, inside, just, then, and, now, on, right, through, into, that, it, the,
                  "@doors", there, room, a, step, little, bit]
  into_words: [in, inside, through, into]
  # going into a room, not being in it ("into the study", "thru to the kitchen")
  going_into: [into, through, thru]
  # going through a room on the way to another ("through the kitchen into the dining room",
  # "walk straight across the spare room to the door in the far wall", "cross the bedroom")
  through_words: [through, thru, across, cross, crossing]
  # a terse route leaves its verbs out: "Left, through the door": a side said alone, then
  # one of these, is a turn; a clause opening with "through" or "into" a door is a move
  elided_moves: [through, into]
  elided_turn_sides: [left, right]
  elided_turn_next: [through, into, go, walk, head, then, and, take, "on"]
  # walking along, which makes the next bare turn the turn in at a door ("walk down the
  # hall and take a right")
  forward_words: [straight, forward, forwards, ahead, down, along, up, continue, keep, end]
  # "out the door behind you": the door at the robot's back
  behind_words: [behind]
  # leaving a room is not going there ("exit the bedroom and ...", "out of the kitchen")
  leaving_words: [exit, exiting, leave, leaving, out]

  # --- directions ---
  # Words giving a direction (in region phrases and moves); `directions` below maps them.
  # (every word of `directions` below is one too)
  direction_words: [left, right, front, back, behind, ahead, forward, forwards, straight,
                    middle, center, centre, corner, side, far, end, rear, halfway, around,
                    north, south, east, west, near, inside, in, wall, across, lefthand,
                    righthand, farthest, furthest]
  sides: [left, right]
  # Words that end a direction phrase: "turn left" + "the mug is on ...".
  side_enders: [left, right, forward, forwards, ahead, straight]
  room_region_words: [room, wall, corner, side, middle, center, centre, end, back, halfway,
                      far, window, entrance, doorway, opening, archway]
  # Parts of an item the object may be on: "on the left side of it", "on the far end of that".
  support_parts: [top, side, end, corner, edge, middle, left, right, far, near, back, front,
                  hand, north, south, east, west]
  # parts only an item has (a room has sides and corners too): "the pills are on the left
  # end" is on the item named before
  item_parts: [end, edge, top, middle, half]
  part_qualifiers: [nearest, closest, nearer, closer, furthest, farthest, further, farther,
                    toward, towards, by, near, away, next]
  # Where on its support the object lies (services/parser/places.py): "the left end of it",
  # "the end by the cooker", "the cooker end", "the end away from the fridge", "the end
  # that's pushed against the wall", "up near the pillows". A part word, the words that say
  # which part, and what a part can be nearest.
  place_parts: [end, side, half, edge, corner]
  place_left: [left, lefthand]
  place_right: [right, righthand]
  place_near: [near, nearest, nearer, closest, closer]
  place_far: [far, farthest, furthest, farther, further]
  place_front: [front, foot, bottom]  # an item's own front (a bed's foot)
  place_back: [back, head, top, rear, pillow, pillows, headboard]  # ... and its back (a
  # bed's head: "the pillow end")
  place_back_nouns: [pillows, pillow, headboard, head]  # "near the pillows", "at the head"
  place_front_nouns: [foot]  # "at the foot of it"
  place_toward: [by, near, nearest, nearer, closest, closer, next, beside, towards, toward,
                 against, into, in, at, to, facing]
  place_away: [away, opposite]  # "away from the fridge", "opposite the door"
  # said before a cue, they deny it as "not" does: "up by the pillows, rather than down at
  # the foot"
  place_contrast: ["rather than", "instead of"]
  place_relative: [that, which, thats]  # "the end that's pushed up against the wall"
  place_relative_fill: [is, "'s", s, pushed, tucked, shoved, up, over, set, jammed, butted,
                        sits, sitting, goes, right, hard, flush]
  place_anchor_corner: [corner]
  place_anchor_wall: [wall]
  place_anchor_you: [you]  # "the end closest to you": the near end
  # words of a place that belong to a room, not the item: "the far end of the room"
  place_not_of: [room, house, flat, home, hall, hallway, passage, corridor, place]
  # before a room's name, where an item stands, not which end of it: "in the lounge"
  place_placed_in: [in, into, at]
  # Which item, by a door it stands near (besides place_near): "the bedside table nearest
  # the kitchen door", "the one by the door", "not the one next to the door, the other one";
  # "the one away from the door" takes place_away or place_far
  place_item_near: [by, next, beside]
  # an item named for the item-choosing cue above: "the one", "the ones"
  place_item_ones: [one, ones]
  # between a door and the room it leads to: "the door to the hall", "the door in from the
  # spare room", "the door that goes into the kitchen"
  place_door_to: [to, into, in, from, of, for, the, that, goes]
  # A side phrase of only these words, after any side lead: "on your left", "to the
  # right-hand side of you", "off to your left".
  bare_side_words: [on, to, your, the, left, right, hand, side, of, you]
  # after a room's name: the side or wall of the room the robot is in that faces that room
  # ("the kitchen side of the bed", "near the lounge wall", "the hall end of the room")
  room_side_words: [side, wall, end, half]
  # after a body part: a height ("waist high", "knee height"; `body_heights`)
  height_words: [high, height, level, tall, hight]

  # --- fillers, repairs and noise ---
  fillers: [yeah, yep, yup, huh, um, umm, uh, uhh, er, erm, ah, hmm, mm, like, okay, ok, so,
            well, oh, alright, just, basically, actually, please, now]
  # Markers only in context: "no" before a pause, another marker, a determiner or a side.
  repair_no_before: [the, a, an, your, my, left, right]
  # ("until"/"till" are not among them: "go forward until you hit the wall" is one move)
  clause_conjunctions: [and, then, but, after, once, when]
  # Subordinators of a clause about the addressee ("when you walk in", "if you go into ...").
  subordinators: [when, whenever, once, as, if, after, before, while]
  subjects: [you, i, we, it, they, there]
  addressee_subjects: [you, we, i]  # "when you", "if we"
  object_pronouns: [you, it, them, me, us]
  # What follows a subject that starts a clause ("you will", "you'll", "it's", "you see").
  auxiliaries: [will, "'ll", should, shall, can, could, would, "'d", might, may, must, need,
                needs, have, "'ve", want, are, "'re", is, "'s", was, do, does, gonna, wanna,
                got]
  # Words before the verb of a move: "then you'll go", "you want to walk".
  before_verb_extra: [then, you, just, and, now, first, next, finally, to, please, going]
  # Verbs of the addressee's arrival ("when you walk in", "once you get there") or viewpoint.
  arrival_verbs: [walk, go, come, get, enter, step, arrive, head, move, are, "'re", be,
                  walked, went, came, got, entered, stepped, arrived, face, facing, stand,
                  standing]
  # A viewpoint imagined in a seat or bed: "if you sat in the recliner".
  posture_before: [were, was, had, been, to, just]
  posture_verbs: [sat, sit, sitting, seated, lay, lie, lying, laid, lain]
  posture_particles: [down, up, back, there]
  # Who tells where they sat ("I was sitting at the dining table when ..."): a story of the
  # speaker's, not where the object is nor a viewpoint the robot takes.
  narrator_subjects: [i, we, he, she, they]
  seat_prepositions: [in, "on"]  # "in the recliner": where the imagined viewer sits
  # After "when you walk in" / "once you get there": the words of a perspective clause.
  perspective_particles: [in, inside, there, here, into, through, to, the, this, that, room,
                          "@doors", it, back, up, over]
  # Before one of these a motion verb does not start a new move: "you go", "to walk".
  no_move_before: [to, and, or, then, keep, continue, start, please, also, first, second,
                   third, last, next, few, couple, let, "'s", not, "'t", don, of, which, that,
                   who, where, what, how, when, if, once, as, until, till]
  # Adjectives of a turn noun: "make a left turn", "take a sharp right turn".
  turn_adjectives: [left, right, u, sharp, hard, slight, quick, full, quarter]
  # Prepositions that "right" intensifies ("right behind the sofa").
  intensified: [behind, in, next, beside, by, under, on, at, across, past, near, above,
                below, against, between, there, here, inside, opposite]
  intensified_after_up: ["@intensified", to, close]
  up_particles: [up, over, down, across, back]
  # A verb's own object in a motion idiom: "make your way over to", "get yourself to".
  way_words: [your, my, our, way, yourself, myself]
  way_possessives: [your, my, our]
  way_reflexives: [yourself, myself]
  # Words that negate the phrase after them ("not the big table", "isn't on the desk").
  negations: [not, never, nowhere, "'t"]
  # the same as the reasoner reads them: "isn't" is the words isn, t
  negation_stems: [not, never, nowhere, isn, aren, wasn, don, doesn, didn]
  negation_ends: [but, and, rather, instead]
  # "there is" + a furniture item introduces it ("there's a small table by the bed").
  existential_verbs: ["'s", is, are, was, were]
  # A furniture phrase ending in one of these states where the item is ("the sofa's").
  subject_verbs: [s, is, are, sits, stands]
  introducing_verbs: [see, notice, have]  # "you'll have the fridge on your right"
  # "you'll have the fridge and the cooker on your right": where those items are, not the
  # object
  describing_verbs: [have]
  anaphors: [it, that, this, them, one]
  pronouns_of_items: [it, that, them]
  demonstratives: [that, those]  # "not the one with the plant, that's the near one"
  item_possessives: [its]  # "the phone is on its right-hand end": a part of the item named
  anaphoric_places: [there, here]
  left_verb_subjects: [i, we, he, she, they, "'ve", have, had]  # "I left it": a verb
  # Words before a move's end: "until you reach the wall".
  until_words: [until, till, til]
  # A step to a wall the distance table does not list ("over to the opposite wall", "until
  # you reach the window wall"): one of these words a few words before a wall's name.
  step_to_wall: [to, until, till, til, reach, reaching, hit]
  walls: [wall]
  keeping_words: [keeping]
  # "keep the bed on your right": the item and the side it is kept on, one phrase
  keeping_verbs: [keep, keeping]
  # Words that tell one item of a kind from another by how it looks: size, shape, colour,
  # material, age ("the small round table", "the big white dresser"). A chunk's typed phrase
  # lists them (its `modifiers`); a word inside a name ("low table", "easy chair") is none.
  # Size and shape modifiers tell an item by its footprint among those of its kind ("the
  # little table": the smallest; "the long narrow table": the most elongated).
  size_small: [small, smaller, smallest, little, tiny]
  size_large: [big, bigger, biggest, large, larger, largest, huge]
  size_long: [long, longer, longest]
  size_narrow: [narrow, narrower, skinny, thin, slim]
  modifiers: [big, bigger, biggest, small, smaller, smallest, little, large, larger, tiny,
              huge, long, longer, short, tall, taller, low, high, wide, narrow, skinny,
              round, square, rectangular, oval, wooden, wood, glass, metal, plastic, marble,
              white, black, brown, grey, gray, red, blue, green, yellow, dark, pale, old,
              new, antique, main, other]
  # "the room with the tv": the furniture tells the room
  room_holding: [with, has, having]
  # "the little table with the fruit bowl on it": an object named after one of these tells
  # an item apart; it is not the object to fetch
  telling_apart: [with, without, w]
  # ... and what an item is said to have on it ("the other one has a photo frame on it",
  # services/parser/telling.py); "without" and "the other one" tell the target is not it
  telling_has: [has, got, holds]
  telling_without: [without]
  telling_other: [other]
  # Words that cannot stand between a determiner and a furniture name that restates it.
  not_adjective_extra: [one, ones, closer, nearer, further, farther]
  # A reference to an item by its sides: "at the back of the couch" is its own back.
  named_sides: [back, front]
  # after the object: "it's just there", "it's sitting over on top"
  after_copula: [just, still, over, up]
  resumptive: [it, that, they, there]
  thanks: [thank, put]
  intensifier_blockers: [hand]
  entering_perspective: ["@entering", in]  # "as you come in", "when you walk through"
  side_prepositions: ["on", to]  # "on your right", "to the left"
  side_leads: [over, "off", out, just, away]  # before a side: "over on the left", "off to the right"
  way_openers: ["@path_prepositions", in, inside]  # "and in the door", "and through it"
  ways_in: [in, inside]  # "in the door", "inside the doorway": the way in
  # a motion word that is a noun after an article and adjectives: "a sharp left turn"
  noun_verbs: [turn, look]
  pronoun_subjects: [it, they, there]  # "it's", "there's": a subject only before a verb
  thing_pronouns: [it, they]  # "the mug, it's on ...": resumptive after an object
  into_room_words: [to, into, through]  # "if you go into the den": a move naming a room
  coordinators: [and, or]  # "between the bed and the dresser"
  way_nouns: [door, hall, hallway]  # "down the hall" + "the mug is ...": a complete phrase
  u_turn_words: [turn]  # "u turn": "u" is no shorthand of "you" here
  # a place in the room by its door: "by the door", "near the doorway", "at the entrance"
  near_door_words: [by, near, beside, next, close, at, nearest, closest, nearer, closer]
  # "like a", "like an": "like" is no filler before an article
  articles: [a, an]
  # Real words one edit from a spatial word, which are not misspellings of it, and common
  # words that are never corrected.
  common_words: [black, alone, among, though, thorough, trough, tablet, tablets, remove,
                 status, statute, stature, cough, chain, choir, dressed, dresses, shell, self,
                 closet, closed, closes, closer, closest, movie, fellow, font, slide, widow,
                 lease, stands, standing, form, loft, lift, lent, rights, outside, atop,
                 today, tonight, together, another, anything, upstairs, downstairs, also,
                 this, that, then, than, them, they, there, their, these, those, with, what,
                 when, where, which, will, would, could, should, have, been, were, your,
                 yours, here, just, some, very, much, more, most, only, about, again, want,
                 need, sure, thanks, thank, please, think, know, mean, guess, believe, might,
                 still, steps, sitting, going, walking, heading, turning, coming, everything,
                 something, inches, feet, meters, metres, yards, little, bottom, upper,
                 lower, shelf, onto, into, within, without, while, whenever, before, after,
                 until, till, since, because, like, okay, from, near, next, tell, tells]
  # Spatial words a misspelling may be corrected to, besides the families above.
  spelling_targets: [hallway, steps, couple, through, toward, towards, "@doors"]
  # Run-together spatial words: "infront", "ontop", "nextto", "inbetween".
  compound_heads: [in, on, at, to, next, by, up]
  compound_tails: [front, top, between, the, to, back, side, left, right]
  your_sides: [left, right]
  # Words a side's "the"/"your" may follow for a slip ("turn write", "on your write").
  side_before: [turn, your, the, to, a, hang, bear, veer, "on"]
  # "the top of", "the end of": parts before "of".
  part_of: [top, front, side, end, middle, corner, edge, foot]
  # what a possessive ("their") cannot stand before: no noun follows
  not_a_noun_extra: ["", ",", ".", ";", "!", "?", just]

# Multi-word families, matched word by word (first match wins, so longer first).
phrases:
  filler_phrases: [i think, you know, i guess, let me see, kind of, sort of, i believe,
                   i suppose, "she 's right", "he 's right", "you 're right",  # right: correct
                   pretty much, more or less,
                   hang on, hold on]  # a pause ("hang on... yeah"), no turn
  # Self-repairs: the phrase after the marker replaces one before it ("I mean by the
  # armchair"). Markers chain ("no, sorry, I mean").
  repair_markers: [i mean, i meant, or rather, no wait, wait no, sorry, wrong way]
  subordinator_phrases: [as soon as, the moment]
  # An overshoot: "if you hit the wall, you've gone too far" bounds the walk; the place it
  # names is beyond the target, so neither clause says where the target is.
  overshoot: [too far, overshot, overshoot, gone past it, gone past them, missed it]
  # the robot faces back the way it came: later sides swap
  turn_around: [turn around, turn round, turn back, about turn, about face, u turn]
  # before these, "right" intensifies wherever it stands ("go past it, right to the end")
  right_to_the_end: [to the end, to the far end, to the very end, down to the end, at the end,
                     at the very end, at the far end, to the back, the way down, the way to]
  # a walk to the far end of the room the robot is in ("all the way down the hall", "the
  # door at the very end"): a door then taken is the farthest on its side
  to_the_end: [to the end, all the way, the whole length, the full length, till the end,
               until the end, to the far end, to the very end]
  # ... and a door there: "the door on the right at the end" (anywhere in the phrase, where
  # a walk to the end said after a door is a walk after taking it)
  at_the_end: [at the end, at the very end, at the far end, the far end, the very end,
               end of the hall, end of the hallway, end of the corridor, end of the passage]
  # A small offset toward a direction ("slightly to the right", "a little to your left"): it
  # opens the phrase of its direction.
  slight: [slightly, a little, a bit, a little bit, a tad, a touch, just a little, just a bit,
           somewhat, a wee bit, a smidge]
  # A room said and then waved off by the words right after it is passed, not the goal
  # ("the first door on your left is the spare room, skip that one, the next one along is
  # my bedroom"; "that's the study, not that one"). Matched on the words of the text
  # (``shared.lexicon.words``), after any of ``dismissal_leads``.
  dismissals: [leave that one, leave that, leave it, skip that one, skip that, skip it,
               ignore that one, ignore that, ignore it, forget that one, forget that,
               not that one, not that room, not that door, not in there, not there,
               never mind that one, never mind that, miss that one, pass that one, pass it,
               pass that, go past it, go past that one, walk past it, walk past that one,
               do not go in there, do not go in that one, that is not it, not the one]

# A starter that only continues the phrase before it when it follows one of these words
# ("in front of", "next to", "to the right of", "across from"); [] = after any word.
continuers:
  of: []
  to: [next, close, closest, nearest, up, down, way, back, over, across, beside, closer,
       nearer, further, farther]
  from: [across, opposite, away]
  in: [halfway, all]
  "on": [halfway]
  front: []
  top: []
  down: [all, way, hall]
  all: []
  up: [way, all]
  ahead: [straight, right, directly, just, up, dead]

# Words typed or heard for others, as they are meant.
shorthands: {u: you, ur: your, thru: through, nxt: next, abt: about, approx: about, rm: room,
             bdrm: bedroom, bedrm: bedroom, rt: right, tbl: table, twds: towards,
             str: straight, frae: from, fra: from, doon: down, oot: out, roon: round,
             reet: right, ye: you}
# Words said clipped, written with an apostrophe for the letters dropped ("in front o' the
# settee", "the table wi' the vase", "t' hall"); a word ending "in'" is the "ing" word
# ("livin' room").
clipped: {o: of, wi: with, an: and, t: the, th: the, ter: to, ta: to, fer: for, no: not}
split_contractions:  # typed without the apostrophe
  youll: [you, "'ll"]
  youre: [you, "'re"]
  theres: [there, "'s"]
  itll: [it, "'ll"]
  youve: [you, "'ve"]
  youd: [you, "'d"]
  thats: [that, "'s"]
  heres: [here, "'s"]
contraction_splits: {"'s": is, "'ll": will, "'re": are, "'d": would, "'ve": have}
# Real words that are slips for a spatial word where they cannot stand (typed or heard):
# the word, what is meant, the words it may follow and the words it may precede (absent: any).
confusions:
  - {word: though, meant: through, after: ["@determiners"]}  # "the living room though the door"
  - {word: trough, meant: through, after: ["@determiners"]}
  - {word: thorough, meant: through, after: ["@determiners"]}
  - {word: threw, meant: through, after: ["@determiners"]}
  - {word: form, meant: from, after: ["@determiners"]}  # "across form the couch"
  - {word: draws, meant: drawers, before: [of]}  # "the chest of draws"
  - {word: font, meant: front, before: [in, the], after: [of]}  # "in font of the sofa"
  - {word: write, meant: right, before: ["@side_before"]}  # "turn write", "on your write"
  - {word: rite, meant: right, before: ["@side_before"]}
  # a note's letters for the sides: "last door on R", "the table at L end of the settee"
  - {word: r, meant: right, before: [turn, your, to, hang, bear, veer, "on", at, far, back,
                                    front, near]}
  - {word: l, meant: left, before: [turn, your, to, hang, bear, veer, "on", at, far, back,
                                    front, near]}
  # ... and "the R one", "the L end"
  - {word: r, meant: right, before: [the], after: [one, ones, end, side, corner, hand]}
  - {word: l, meant: left, before: [the], after: [one, ones, end, side, corner, hand]}
  - {word: waste, meant: waist, after: ["@height_words"]}  # "about waste high"
  # "turn lift", not "take the lift"
  - {word: lift, meant: left, before: [turn, your, to, hang, bear, veer, "on"]}
  # "to" before a determiner (or a side), never "too"/"two": "go too the den" (not "two left
  # turns")
  - {word: too, meant: to, after: ["@determiners", left, right]}
  - {word: two, meant: to, after: ["@determiners"]}
  - {word: "off", meant: of, before: ["@part_of"]}  # "on top off it", "in front off the sofa"
  # a possessive takes a noun: "the case is their, on top", "their's a table by the bed"
  - {word: their, meant: there, after: ["@not_a_noun_extra", "@copulas", "@auxiliaries",
                                          "@phrase_starters", "@clause_conjunctions"]}
# Possessives heard for a contraction, split where no noun can follow them: "its on the
# desk" (it's), "theirs a table" (there's), "your going to see it" (you're). `ing_of_motion`
# adds the -ing forms of the motion verbs, `except` takes words out.
split_before:
  its: {parts: [it, "'s"], after: ["@phrase_starters", "@determiners", right, there]}
  theirs: {parts: [there, "'s"], after: ["@determiners", right]}
  your: {parts: [you, "'re"], ing_of_motion: true, except: [heading],
         after: [gonna, standing, sitting, lying, in, at, there]}

# --- readings of these words (a chunk's typed phrase, shared/phrase_reader.py) -----------------
# Direction of each direction word of a region phrase or a move.
directions:
  left: [left, lefthand, left-hand]
  right: [right, righthand, right-hand]
  front: [front, forward, forwards, ahead, straight, near]
  back: [back, far, rear, end, farthest, furthest, behind]
  middle: [middle, center, centre, halfway]
# The place of each ordinal among the doors counted from the nearest (1 = the first; -1 =
# the farthest: "the last door").
ordinal_places: {first: 1, second: 2, third: 3, fourth: 4, fifth: 5, next: 1, last: -1,
                 1st: 1, 2nd: 2, 3rd: 3, 4th: 4, 5th: 5, final: -1}
# Counted distances ("about three meters", "2 m", "five steps"): metres per unit.
distance_units: {meter: 1.0, meters: 1.0, metre: 1.0, metres: 1.0, m: 1.0, foot: 0.3,
                 feet: 0.3, ft: 0.3, yard: 0.9, yards: 0.9, step: 0.6, steps: 0.6,
                 pace: 0.6, paces: 0.6}
# Counts of a counted distance.
numbers: {a: 1.0, an: 1.0, one: 1.0, two: 2.0, three: 3.0, four: 4.0, five: 5.0, six: 6.0,
          seven: 7.0, eight: 8.0, nine: 9.0, ten: 10.0, half: 0.5}
# Vague counts of metres or yards only ("a few meters"; "a few steps" is a phrase of
# `distances` below).
vague_counts: {few: 2.5, couple: 2.0, several: 3.0}
# Heights the body gives a top ("about waist high", "knee height", "at chest level"):
# metres above the floor, followed by a word of `height_words`.
body_heights: {ankle: 0.1, shin: 0.3, knee: 0.5, thigh: 0.65, hip: 0.8, waist: 0.85,
               belly: 0.95, stomach: 0.95, chest: 1.2, shoulder: 1.4, eye: 1.55, head: 1.7}

# --- phrases read whole: the dictionary of spatial phrases (paper section III.D, Table II) ---
# Phrases and their variants mapped to RDT parts, matched on lower-case words, longest phrase
# first. The parser reads every chunk's words with them once (shared/phrase_reader.py: the
# chunk's typed phrase, shared.schema.Phrase); the reasoner reads the typed fields.
# "@doors" in a list stands for the family `doors` of `words:` above.

# FURRP: relation to a reference furniture item -> direction in its intrinsic frame
# (front = the item's front_yaw: seating side of a couch, foot of a bed, drawer side...).
furniture_relations:
  front: ["in front of", "in the front of", "at the front of", "facing", "across from",
          "opposite", "opposite of", "on the near side of", "on this side of",
          "the near side of", "before", "just before"]
  back: ["behind", "in back of", "at the back of", "back of", "in the back of",
         "on the other side of", "on the far side of", "the far side of", "far side of",
         "beyond"]
  # the ends of an item with a front (a bed's foot is its front): beside that end
  foot: ["at the foot of", "by the foot of", "foot of", "near the foot of",
         "at the end of the bed"]
  head: ["by the head of", "at the head of", "head of", "near the head of", "by the headboard",
         "next to the headboard", "beside the headboard"]
  left: ["to the left of", "left of", "on the left of", "on the left side of",
         "at the left of", "left side of", "left-hand side of", "left hand side of",
         "left end of"]
  right: ["to the right of", "right of", "on the right of", "on the right side of",
          "at the right of", "right side of", "right-hand side of", "right hand side of",
          "right end of"]
  side: ["next to", "beside", "besides", "by", "near", "close to", "nearby", "alongside",
         "not far from", "not too far from", "no distance from", "not far in from",
         "not too far in from", "not far away from", "not far off",
         "at the side of", "at the end of", "at either end of", "against", "right by",
         "right next to", "by the side of", "adjacent to", "with", "closer to", "closest to",
         "nearer to", "nearer", "nearest to", "nearest", "up against", "up next to"]
  between: ["between", "in between"]
  # the end of a long item farther from / nearer to the viewer ("at the far end of the couch")
  far_end: ["at the far end of", "the far end of", "far end of", "the other end of",
            "at the other end of"]
  near_end: ["at the near end of", "the near end of", "near end of", "this end of",
             "the closest end of", "the nearest end of"]

# IRMRP: which reference a region phrase uses (first rule whose words appear wins).
region_references:
  - {reference: WALL, words: ["wall"]}
  - {reference: ROBOT, words: ["you", "your", "yourself"]}
  - {reference: ROOM, words: ["room", "corner", "halfway", "middle", "center", "centre",
                              "back", "far", "end", "@doors"]}
  - {reference: ROBOT, words: []}   # "to the right side", "on the left": the speaker's view

# Region phrases read as a whole before their words (the door is the room's near side, so
# what is across from it is at the back).
region_phrases:
  back: ["across from the door", "opposite the door", "facing the door", "far from the door",
         "across the room from the door", "away from the door"]
  front: ["not far from the door", "not too far from the door", "no distance from the door",
          "not far in from the door", "not too far in from the door", "just in from the door",
          "a little way in from the door", "a bit in from the door",
          "door end", "doorway end", "door side", "doorway side"]

# A region phrase naming no direction: the word that stands for one ("against the side
# wall": either side wall; "in the corner": any of the room's corners; "against the wall":
# any wall; "by the door": the room's near side, where one comes in).
undirected_regions: {side: side, corner: corner, corners: corner, wall: any, walls: any,
                     "@doors": front}

# Words anywhere in a description that state the frame of its furniture relations: the
# viewer's ("the right-hand side of it as you're facing it") or the item's own ("on its left
# if you were sitting on it").
frame_cues:
  relative: ["as you face it", "as you're facing it", "as you are facing it", "when you face it",
             "facing it from", "as you look at it", "when you look at it", "looking at it",
             "from where you stand", "from where you're standing", "from where you are",
             "from the door", "from the doorway", "from your side", "from your point of view",
             "as you see it", "the way you're facing"]
  intrinsic: ["if you were sitting on it", "if you were sat on it", "if you sat on it",
              "if you were sitting in it", "if you were lying in it", "if you were lying on it",
              "if you were in it", "if you were in bed", "lying in bed", "sitting on the couch",
              "sitting on the sofa", "its own left", "its own right", "from its point of view",
              "its left", "its right", "lying in it", "lying on it", "sitting in it",
              "sitting on it", "sat in it", "sat on it", "lie in it", "lie on it",
              "as you sit on it", "as you sit in it", "when you sit on it", "when you sit in it",
              "as you lie in it", "as you lie on it", "when you're sitting on it"]

# Distance cues for a dynamic step: metres (negative = until the next cue or an obstacle),
# or `until`: middle (of the room), wall (the structure, not furniture, stops you).
distances:
  - {words: ["a little", "a bit", "a few steps", "a couple of steps", "a step", "slightly",
             "a few feet", "a couple of feet", "step in", "step inside", "step through",
             "just inside", "just in"], metres: 1.0}
  - {words: ["halfway", "to the middle", "to the center", "to the centre", "into the middle",
             "into the center", "middle of the room", "center of the room"],
     metres: -1.0, until: middle}
  - {words: ["to the wall", "to the far wall", "to the back wall", "until the wall",
             "till the wall", "until you reach the wall", "as far as the wall",
             "to the far side", "to the other side", "across the room", "to the far end"],
     metres: -1.0, until: wall}
  - {words: ["all the way", "to the end", "until you can't", "as far as you can",
             "to the back"], metres: -1.0}
