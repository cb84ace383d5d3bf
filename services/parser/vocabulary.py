"""Words the chunker knows: function words of spatial English, and the world's names.

The world file supplies every name of rooms, furniture and objects; this module adds
the closed-class words (prepositions, determiners, motion verbs, fillers) that are the
same in any home.
"""

from __future__ import annotations

from dataclasses import dataclass

from shared.world import World

DETERMINERS = {"the", "a", "an", "your", "my", "that", "this", "our", "his", "her", "their"}
# Words that open a new spatial phrase.
PHRASE_STARTERS = {
    "in",
    "on",
    "at",
    "to",
    "into",
    "onto",
    "inside",
    "behind",
    "beside",
    "besides",
    "next",
    "near",
    "by",
    "between",
    "across",
    "against",
    "under",
    "underneath",
    "beneath",
    "past",
    "through",
    "toward",
    "towards",
    "around",
    "along",
    "beyond",
    "opposite",
    "facing",
    "halfway",
    "close",
    "nearby",
    "over",
    "up",
    "down",
    "from",
    "off",
    "all",
    "above",
    "below",
    "via",
    "out",
    # viewer-relative adverbs open a phrase too: "you'll see it straight ahead of you"
    "straight",
    "ahead",
    "directly",
}
# Starters that are adverbs, not prepositions: a copula before them keeps its phrase
# ("the mug is" + "straight ahead of you", not "the mug is straight").
ADVERB_STARTERS = {"straight", "ahead", "directly"}
# Prepositions of a path: a path phrase without a direction word joins the direction
# phrase after it ("through the door" + "on the right" is one room reference).
PATH_PREPOSITIONS = {"through", "past", "via", "down", "up", "along", "out", "across"}
# A starter that only continues the phrase before it when it follows one of these words
# ("in front of", "next to", "to the right of", "across from", "close to", "on top of").
CONTINUERS = {
    "of": None,
    "to": {
        "next",
        "close",
        "closest",
        "nearest",
        "up",
        "down",
        "way",
        "back",
        "over",
        "across",
        "beside",
        "closer",
        "nearer",
        "further",
        "farther",
    },
    "from": {"across", "opposite", "away"},
    "in": {"halfway", "all"},
    "on": {"halfway"},
    "front": None,
    "top": None,
    "down": {"all", "way", "hall"},
    "all": None,
    "up": {"way", "all"},
    "ahead": {"straight", "right", "directly", "just", "up", "dead"},
}
COPULAS = {
    "is",
    "are",
    "was",
    "were",
    "'s",
    "be",
    "sits",
    "sitting",
    "lies",
    "lying",
    "located",
    "placed",
    "kept",
    "stays",
    "'re",
    "been",
    "set",
}
# Words that make a furniture phrase a relation ("at the foot of"), not a support ("at")
RELATION_WORDS = {
    "front",
    "behind",
    "back",
    "next",
    "beside",
    "near",
    "left",
    "right",
    "side",
    "foot",
    "head",
    "end",
    "between",
    "across",
    "by",
    "close",
    "against",
    "under",
    "past",
    "opposite",
    "corner",
    "far",
    "edge",
    "middle",
}
SUPPORT_PREPOSITIONS = {"on", "upon", "onto", "atop", "at", "top"}
MOTION_VERBS = {
    "go",
    "walk",
    "turn",
    "take",
    "head",
    "move",
    "continue",
    "keep",
    "make",
    "enter",
    "come",
    "proceed",
    "step",
    "drive",
    "follow",
    "pass",
    "cross",
    "exit",
    "leave",
    "veer",
    "bear",
    "hang",
    "travel",
    "roll",
    "get",
    "stop",
    "face",
    "look",
    "spin",
    "rotate",
}
FIND_VERBS = {
    "find",
    "see",
    "spot",
    "notice",
    "get",
    "grab",
    "fetch",
    "bring",
    "pick",
    "locate",
    "look",
    "there's",
    "there",
}
DIRECTION_WORDS = {
    "left",
    "right",
    "front",
    "back",
    "behind",
    "ahead",
    "forward",
    "forwards",
    "straight",
    "middle",
    "center",
    "centre",
    "corner",
    "side",
    "far",
    "end",
    "rear",
    "halfway",
    "around",
    "north",
    "south",
    "east",
    "west",
    "near",
    "inside",
    "in",
    "wall",
    "across",
}
ROOM_REGION_WORDS = {
    "room",
    "wall",
    "corner",
    "side",
    "middle",
    "center",
    "centre",
    "end",
    "back",
    "halfway",
    "far",
    "window",
    "entrance",
    "doorway",
}
FILLERS = {
    "yeah",
    "yep",
    "yup",
    "huh",
    "um",
    "umm",
    "uh",
    "uhh",
    "er",
    "erm",
    "ah",
    "hmm",
    "mm",
    "like",
    "okay",
    "ok",
    "so",
    "well",
    "oh",
    "alright",
    "just",
    "basically",
    "actually",
    "please",
    "now",
}
FILLER_PHRASES = [
    ("i", "think"),
    ("you", "know"),
    ("i", "guess"),
    ("let", "me", "see"),
    ("kind", "of"),
    ("sort", "of"),
    ("i", "believe"),
]
# Self-repairs: the phrase after the marker replaces one before it ("on the table by the
# window, I mean by the armchair"; see ``repairs``). Markers chain ("no, sorry, I mean").
REPAIR_MARKERS = [
    ("i", "mean"),
    ("i", "meant"),
    ("or", "rather"),
    ("no", "wait"),
    ("wait", "no"),
    ("sorry",),
    ("wrong", "way"),
]
# Markers only in context (``tokens._repair_marker``): "no" before a pause, another marker,
# a determiner or a side ("no, the desk", "no your right"; not "the one with no lamp");
# "wait" before a pause; "actually" after a pause or another marker (elsewhere a filler:
# "it's actually on the desk").
REPAIR_NO_BEFORE = {"the", "a", "an", "your", "my", "left", "right"}
# ("until"/"till" are not among them: "go forward until you hit the wall" is one move)
CLAUSE_CONJUNCTIONS = {"and", "then", "but", "after", "once", "when"}


def _words(text: str) -> set[str]:
    return set(text.split())


# Subordinators of a clause about the addressee ("when you walk in", "if you go into ...").
SUBORDINATORS = _words("when whenever once as if after before while")
SUBORDINATOR_PHRASES = [("as", "soon", "as"), ("the", "moment")]
SUBJECTS = _words("you i we it they there")
OBJECT_PRONOUNS = _words("you it them me us")
# What follows a subject that starts a clause ("you will", "you'll", "it's", "you see").
AUXILIARIES = _words(
    "will 'll should shall can could would 'd might may must need needs have 've want are "
    "'re is 's was do does gonna wanna got"
)
# A marker flags the word after it only if that word can open a replacement: not a copula,
# an auxiliary or a conjunction ("the mug, actually, is on the desk": no repair).
NOT_A_REPAIR = COPULAS | AUXILIARIES | CLAUSE_CONJUNCTIONS
# Words before the verb of a move: "then you'll go", "you want to walk", "you're gonna go".
BEFORE_VERB = AUXILIARIES | _words("then you just and now first next finally to please going")
# Texting forms of function words.
SHORTHANDS = {"u": "you", "ur": "your", "thru": "through", "nxt": "next", "abt": "about"}
# Verbs of the addressee's arrival ("when you walk in", "once you get there", "as you
# enter") or viewpoint ("as you face it", "when you're standing at the door").
ARRIVAL_VERBS = _words(
    "walk go come get enter step arrive head move are 're be walked went came got entered "
    "stepped arrived face facing stand standing"
)
# A viewpoint imagined in a seat or bed: "if you sat in the recliner", "if you were lying in
# bed", "when you sit down on the couch" (the words before the verb, the verb, the particles
# after it).
POSTURE_BEFORE = _words("were was had been to just")
POSTURE_VERBS = _words("sat sit sitting seated lay lie lying laid lain")
POSTURE_PARTICLES = _words("down up back there")
# After "when you walk in" / "once you get there": the words of a perspective clause.
PERSPECTIVE_PARTICLES = _words(
    "in inside there here into through to the this that room door doorway entrance it back up over"
)
# Before one of these a motion verb does not start a new move: "you go", "to walk",
# "keep going", "the second left" (nouns: see phrases._is_noun).
NO_MOVE_BEFORE = _words(
    "to and or then keep continue start please also first second third last next few couple "
    "let 's not 't don of which that who where what how when if once as until till"
)
# Imperatives that start a clause without a conjunction ("go down the hall go through ...").
IMPERATIVE_OPENERS = _words("find grab fetch bring pick look check search")
# Words of a move or clause that takes the addressee into a room.
ENTERING = _words("door doorway through enter into inside room")
DOORS = _words("door doorway entrance")
# A room named after these is passed on the way, not the goal ("go past the kitchen").
PASSING = _words("past by beyond")
# Ordinals of a door or item ("the second door", "the first one on the left").
ORDINALS = _words("first second third fourth fifth last")
# Words that end a direction phrase: "turn left" + "the mug is on ...".
SIDES = _words("left right forward forwards ahead straight")
# Adjectives of a turn noun: "make a left turn", "take a sharp right turn".
TURN_ADJECTIVES = _words("left right u sharp hard slight quick full quarter")
# Prepositions that "right" intensifies ("right behind the sofa", "right in front of you").
INTENSIFIED = _words(
    "behind in next beside by under on at across past near above below against between there "
    "here inside opposite"
)
# "right up against the wall", "walk right up to the bed": before "up" and one of these,
# "right" intensifies too, unless it is the side a verb of turning takes ("turn right up the
# hall" has no preposition after "up").
INTENSIFIED_AFTER_UP = INTENSIFIED | _words("to close")
UP_PARTICLES = _words("up over down across back")
# A verb's own object in a motion idiom: "make your way over to", "get yourself to".
WAY_WORDS = _words("your my our way yourself myself")
TURNING = _words("turn hang bear veer take make")
# Words that negate the phrase after them ("not the big table", "isn't on the desk"): the
# phrase, up to a comma or one of NEGATION_ENDS, is a reference that states no constraint.
NEGATIONS = _words("not never nowhere 't")
NEGATION_ENDS = _words("but and rather instead")
# "there is" + a furniture item introduces it ("there's a small table by the bed").
EXISTENTIAL_VERBS = _words("'s is are was were")
# The object is placed on a furniture item named before: "the cup's on it", "the mug is on
# that", "it's sitting on top", "the vase is there".
ANAPHORS = _words("it that this them one")
ANAPHORIC_PLACES = _words("there here")
ON_WORDS = _words("on upon onto atop")
# Parts of an item the object may be on: "on the left side of it", "on the far end of that".
SUPPORT_PARTS = _words("top side end corner edge middle left right far near back front hand")
TAKEN_FROM = _words("off from")  # "grab the vase off it"
# Words that cannot stand between a determiner and a furniture name that restates the item
# before it ("the chair, the desk chair"): "the one closer to the desk" is a relation.
NOT_ADJECTIVES = (
    PHRASE_STARTERS
    | set(CONTINUERS)
    | RELATION_WORDS
    | COPULAS
    | MOTION_VERBS
    | FIND_VERBS
    | _words("one ones closer nearer further farther")
)
SPLIT_CONTRACTIONS = {  # typed without the apostrophe
    "youll": ("you", "'ll"),
    "youre": ("you", "'re"),
    "theres": ("there", "'s"),
    "itll": ("it", "'ll"),
    "youve": ("you", "'ve"),
    "youd": ("you", "'d"),
    "thats": ("that", "'s"),
    "heres": ("here", "'s"),
}
# Real words that are slips for a spatial word where they cannot stand (typed or heard):
# (word, meant, words it may follow or None, words it may precede or None).
_DET = DETERMINERS
_SIDE_BEFORE = {"turn", "your", "the", "to", "a", "hang", "bear", "veer", "on"}
_PART_OF = _words("top front side end middle corner edge foot")  # "the top of", "the end of"
_NOT_A_NOUN = (
    {"", ",", ".", ";", "!", "?", "just"}
    | COPULAS
    | AUXILIARIES
    | PHRASE_STARTERS
    | CLAUSE_CONJUNCTIONS
)
CONFUSIONS = [
    ("though", "through", None, _DET),  # "the living room though the door"
    ("trough", "through", None, _DET),
    ("thorough", "through", None, _DET),
    ("threw", "through", None, _DET),
    ("form", "from", None, _DET),  # "across form the couch"
    ("font", "front", {"in", "the"}, {"of"}),  # "in font of the sofa"
    ("write", "right", _SIDE_BEFORE, None),  # "turn write", "on your write"
    ("rite", "right", _SIDE_BEFORE, None),
    ("lift", "left", _SIDE_BEFORE - {"a", "the"}, None),  # "turn lift", not "take the lift"
    # "to" before a determiner (or a side), never "too"/"two": "go too the den", "turn too
    # left", "walk two the bed" (but "two left turns")
    ("too", "to", None, _DET | {"left", "right"}),
    ("two", "to", None, _DET),
    ("off", "of", _PART_OF, None),  # "on top off it", "in front off the sofa"
    # a possessive takes a noun: "the case is their, on top", "their's a table by the bed"
    ("their", "there", None, _NOT_A_NOUN),
]
_ING = {v[:-1] + "ing" if v.endswith("e") else v + "ing" for v in MOTION_VERBS}
# Possessives heard for a contraction, split where no noun can follow them (``tokens``):
# "its on the desk" (it's), "theirs a table" (there's), "your going to see it" (you're).
SPLIT_BEFORE = {
    "its": (("it", "'s"), PHRASE_STARTERS | DETERMINERS | {"right", "there"}),
    "theirs": (("there", "'s"), DETERMINERS | {"right"}),
    "your": (
        ("you", "'re"),
        _ING - {"heading"} | _words("gonna standing sitting lying in at there"),
    ),
}
# ... and the contraction heard for the possessive: "on you're left" (your).
YOUR_SIDES = _words("left right")
# Run-together spatial words: "infront", "ontop", "nextto", "inbetween".
COMPOUND_HEADS = _words("in on at to next by up")
COMPOUND_TAILS = _words("front top between the to back side left right")
# Real words one edit from a spatial word, which are not misspellings of it, and common
# words that are never corrected.
COMMON_WORDS = _words(
    "black alone among though thorough trough tablet tablets remove status statute stature "
    "cough chain choir dressed dresses shell self closet closed closes closer closest movie "
    "fellow font slide widow lease stands standing form loft lift lent rights outside atop "
    "today tonight together another anything upstairs downstairs also this that then than "
    "them they there their these those with what when where which will would could should "
    "have been were your yours here just some very much more most only about again want need "
    "sure thanks thank please think know mean guess believe might still steps sitting going "
    "walking heading turning coming everything something inches feet meters metres yards "
    "little bottom upper lower shelf onto into within without while whenever before after "
    "until till since because like okay from near next"
)
CONTRACTION_SPLITS = {"'s": "is", "'ll": "will", "'re": "are", "'d": "would", "'ve": "have"}
GENERIC_FURNITURE = {"table", "furniture", "surface", "stand", "shelf", "cabinet", "counter"}
GENERIC_OBJECT = {"target", "object", "item", "thing", "it"}


@dataclass(frozen=True)
class Names:
    """Multi-word names from the world, lower case, as token tuples -> canonical id."""

    rooms: dict[tuple[str, ...], str]  # name -> room id ("" for the start room: a path)
    furniture: dict[tuple[str, ...], str]  # name -> category-ish canonical name
    objects: dict[tuple[str, ...], str]

    @classmethod
    def from_world(cls, world: World) -> Names:
        start = world.room_at(world.robot.start_x_m, world.robot.start_y_m)
        rooms = {
            tuple(n.lower().split()): ("" if start and r.id == start.id else r.id)
            for r in world.rooms
            for n in r.names
        }
        furniture: dict[tuple[str, ...], str] = {}
        for f in world.furniture:
            for n in (*f.names, f.category):
                furniture.setdefault(tuple(n.lower().split()), n.lower())
        for g in GENERIC_FURNITURE:
            furniture.setdefault((g,), g)
        objects: dict[tuple[str, ...], str] = {}
        for s in world.scenarios:
            for n in (*s.target.names, s.target.object):
                objects[tuple(n.lower().split())] = s.target.object
        for d in world.distractors:
            objects.setdefault(tuple(d.object.lower().split()), d.object)
        for g in ("target", "object", "item"):
            objects.setdefault((g,), "")
        return cls(rooms=rooms, furniture=furniture, objects=objects)
