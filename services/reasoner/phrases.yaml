# The dictionary of spatial phrases (paper section III.D, Table II): phrases and their
# variants mapped to RDT parts. Matching is on lower-case words, longest phrase first.
# The word families it reads (directions, verbs of moving and turning, distance units and
# counts, ordinals, negations, the words of a move toward an item, the kinds of room) are
# the shared lexicon's, shared/data/lexicon.yaml; "@doors" in a list stands for the
# lexicon's family `doors`.
format: fetch-phrases/1

# FURRP: relation to a reference furniture item -> direction in its intrinsic frame
# (front = the item's front_yaw: seating side of a couch, foot of a bed, drawer side...).
furniture_relations:
  front: ["in front of", "in the front of", "at the front of", "facing", "across from",
          "opposite", "opposite of", "on the near side of", "on this side of",
          "the near side of"]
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
         "not far from", "not too far from", "no distance from",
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
              "its left", "its right"]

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
