"""Words the chunker knows: the word families of the shared lexicon, and the world's names.

Every word list is data (``shared/data/lexicon.yaml``, loaded by ``shared.lexicon``); this
module only names the families the parser's rules read, and combines a few of them. The
world file, extended by the lexicon's synonyms of its kinds (``shared.home_names``),
supplies every name of rooms, furniture and objects; the home's phrase reader
(``shared.phrase_reader``) reads each chunk's words into its typed phrase.
"""

from __future__ import annotations

from dataclasses import dataclass

from shared.home_names import home_names
from shared.lexicon import Name, load_lexicon
from shared.phrase_reader import PhraseReader
from shared.world import World

LEX = load_lexicon()
_family = LEX.family

DETERMINERS = _family("determiners")
PHRASE_STARTERS = _family("phrase_starters")  # words that open a new spatial phrase
ADVERB_STARTERS = _family("adverb_starters")
PATH_PREPOSITIONS = _family("path_prepositions")
CONTINUERS = LEX.continuers  # a starter that continues the phrase after these words
COPULAS = _family("copulas")
DEMONSTRATIVES = _family("demonstratives")
DESCRIBING_VERBS = _family(
    "describing_verbs"
)  # "you'll have the fridge on your right"  # "that's the near one"
RELATION_WORDS = _family("relation_words")
# furniture relations of several words ("on the other side of", "at the foot of")
RELATION_PHRASES = tuple(p for p, _ in LEX.furniture_relations if len(p) > 1)
SUPPORT_PREPOSITIONS = _family("support_prepositions")
MOTION_VERBS = _family("motion_verbs")
TURNING = _family("turning_verbs")
FIND_VERBS = _family("find_verbs")
DIRECTION_WORDS = _family("direction_words")
ROOM_REGION_WORDS = _family("room_region_words")
FILLERS = _family("fillers")
FILLER_PHRASES = LEX.phrase_family("filler_phrases")
REPAIR_MARKERS = LEX.phrase_family("repair_markers")
RIGHT_TO_THE_END = LEX.phrase_family("right_to_the_end")
SLIGHT = frozenset(LEX.phrase_family("slight"))  # "slightly", "a little": opens its phrase
BODY_HEIGHTS = frozenset(LEX.body_heights)  # "waist" (high)
HEIGHT_WORDS = _family("height_words")
ROOM_SIDE_WORDS = _family("room_side_words")  # "the kitchen side", "the lounge wall"
REPAIR_NO_BEFORE = _family("repair_no_before")
CLAUSE_CONJUNCTIONS = _family("clause_conjunctions")
SUBORDINATORS = _family("subordinators")
SUBORDINATOR_PHRASES = LEX.phrase_family("subordinator_phrases")
OVERSHOOT = LEX.phrase_family("overshoot")  # "you've gone too far"
SUBJECTS = _family("subjects")
ADDRESSEES = _family("addressee_subjects")
OBJECT_PRONOUNS = _family("object_pronouns")
AUXILIARIES = _family("auxiliaries")
NOT_A_REPAIR = COPULAS | AUXILIARIES | CLAUSE_CONJUNCTIONS
BEFORE_VERB = AUXILIARIES | _family("before_verb_extra")
SHORTHANDS = LEX.shorthands
CLIPPED = LEX.clipped
ARRIVAL_VERBS = _family("arrival_verbs")
POSTURE_BEFORE = _family("posture_before")
POSTURE_VERBS = _family("posture_verbs")
POSTURE_PARTICLES = _family("posture_particles")
NARRATORS = _family("narrator_subjects")
PERSPECTIVE_PARTICLES = _family("perspective_particles")
NO_MOVE_BEFORE = _family("no_move_before")
IMPERATIVE_OPENERS = _family("imperative_openers")
ENTERING = _family("entering")
DOORS = _family("doors")
PASSING = _family("passing")
PASSING_VERBS = _family("passing_verbs")
PASSED_READING = "past"  # the word a room listed after a verb of passing is read with
KEEPING_VERBS = _family("keeping_verbs")
INTO_WORDS = _family("into_words")  # "in", "through", "into": going in, not passing
ORDINALS = _family("ordinals")
SIDE_WORDS = _family("sides")  # left, right
SIDES = _family("side_enders")
TURN_ADJECTIVES = _family("turn_adjectives")
INTENSIFIED = _family("intensified")
INTENSIFIED_AFTER_UP = _family("intensified_after_up")
UP_PARTICLES = _family("up_particles")
WAY_WORDS = _family("way_words")
WAY_POSSESSIVES = _family("way_possessives")
WAY_REFLEXIVES = _family("way_reflexives")
NEGATIONS = _family("negations")
NEGATION_ENDS = _family("negation_ends")
EXISTENTIAL_VERBS = _family("existential_verbs")
ANAPHORS = _family("anaphors")
ITEM_PRONOUNS = _family("pronouns_of_items")
ANAPHORIC_PLACES = _family("anaphoric_places")
ON_WORDS = _family("on_words")
SUPPORT_PARTS = _family("support_parts")
TAKEN_FROM = _family("taken_from")
LEFT_VERB_SUBJECTS = _family("left_verb_subjects")
AFTER_COPULA = _family("after_copula")
RESUMPTIVE = _family("resumptive")
THANKS = _family("thanks")
INTENSIFIER_BLOCKERS = _family("intensifier_blockers")
NEAR_DOOR = _family("near_door_words")
ARTICLES = _family("articles")
ENTERING_PERSPECTIVE = _family("entering_perspective")
SIDE_PREPOSITIONS = _family("side_prepositions")
SIDE_LEADS = _family("side_leads")
ORIGIN_WORDS = _family("origin_words")
DESTINATIONS = _family("destinations")
CLOSE_PUNCT = ".;!?"  # marks that close a sentence
WAY_OPENERS = _family("way_openers")
WAYS_IN = _family("ways_in")
NOUN_VERBS = _family("noun_verbs")
PRONOUN_SUBJECTS = _family("pronoun_subjects")
THING_PRONOUNS = _family("thing_pronouns")
INTO_ROOM_WORDS = _family("into_room_words")
COORDINATORS = _family("coordinators")
WAY_NOUNS = _family("way_nouns")
U_TURN_WORDS = _family("u_turn_words")
NOT_ADJECTIVES = (
    PHRASE_STARTERS
    | set(CONTINUERS)
    | RELATION_WORDS
    | COPULAS
    | MOTION_VERBS
    | FIND_VERBS
    | _family("not_adjective_extra")
)
SPLIT_CONTRACTIONS = LEX.split_contractions
CONFUSIONS = LEX.confusions
SPLIT_BEFORE = LEX.split_before
YOUR_SIDES = _family("your_sides")
COMPOUND_HEADS = sorted(_family("compound_heads"))
COMPOUND_TAILS = _family("compound_tails")
COMMON_WORDS = _family("common_words")
SPELLING_TARGETS = _family("spelling_targets")
CONTRACTION_SPLITS = LEX.contraction_splits
GENERIC_FURNITURE = LEX.generic_furniture
GENERIC_OBJECT = LEX.generic_objects


@dataclass(frozen=True, kw_only=True)
class Names:
    """Multi-word names in the world, lower case, as token tuples -> canonical name."""

    rooms: dict[Name, str]  # name -> room id ("" for the start room: a path)
    furniture: dict[Name, str]  # name -> the world's name of the items it means
    objects: dict[Name, str]
    reader: PhraseReader  # each chunk's words to its typed phrase, in this home

    @classmethod
    def from_world(cls, world: World) -> Names:
        home = home_names(world, LEX)
        start = world.room_at(world.robot.start_x_m, world.robot.start_y_m)
        rooms = {k: ("" if start and r == start.id else r) for k, r in home.rooms.items()}
        furniture = dict(home.furniture)
        for g in GENERIC_FURNITURE:
            furniture.setdefault((g,), g)
        objects = dict(home.objects)
        for g in GENERIC_OBJECT:
            objects.setdefault((g,), "")
        reader = PhraseReader(world, LEX)
        return cls(rooms=rooms, furniture=furniture, objects=objects, reader=reader)
