"""Words the chunker knows: the word families of the shared lexicon, and the world's names.

Every word list is data (``shared/data/lexicon.yaml``, loaded by ``shared.lexicon``); this
module only names the families the parser's rules read, and combines a few of them. The
world file, extended by the lexicon's synonyms of its kinds (``shared.lexicon.home_names``),
supplies every name of rooms, furniture and objects.
"""

from __future__ import annotations

from dataclasses import dataclass

from shared.lexicon import Name, home_names, load_lexicon
from shared.world import World

LEX = load_lexicon()
_ = LEX.family

DETERMINERS = _("determiners")
PHRASE_STARTERS = _("phrase_starters")  # words that open a new spatial phrase
ADVERB_STARTERS = _("adverb_starters")
PATH_PREPOSITIONS = _("path_prepositions")
CONTINUERS = LEX.continuers  # a starter that continues the phrase after these words
COPULAS = _("copulas")
RELATION_WORDS = _("relation_words")
SUPPORT_PREPOSITIONS = _("support_prepositions")
MOTION_VERBS = _("motion_verbs")
TURNING = _("turning_verbs")
FIND_VERBS = _("find_verbs")
DIRECTION_WORDS = _("direction_words")
ROOM_REGION_WORDS = _("room_region_words")
FILLERS = _("fillers")
FILLER_PHRASES = LEX.phrase_family("filler_phrases")
REPAIR_MARKERS = LEX.phrase_family("repair_markers")
REPAIR_NO_BEFORE = _("repair_no_before")
CLAUSE_CONJUNCTIONS = _("clause_conjunctions")
SUBORDINATORS = _("subordinators")
SUBORDINATOR_PHRASES = LEX.phrase_family("subordinator_phrases")
SUBJECTS = _("subjects")
ADDRESSEES = _("addressee_subjects")
OBJECT_PRONOUNS = _("object_pronouns")
AUXILIARIES = _("auxiliaries")
NOT_A_REPAIR = COPULAS | AUXILIARIES | CLAUSE_CONJUNCTIONS
BEFORE_VERB = AUXILIARIES | _("before_verb_extra")
SHORTHANDS = LEX.shorthands
ARRIVAL_VERBS = _("arrival_verbs")
POSTURE_BEFORE = _("posture_before")
POSTURE_VERBS = _("posture_verbs")
POSTURE_PARTICLES = _("posture_particles")
PERSPECTIVE_PARTICLES = _("perspective_particles")
NO_MOVE_BEFORE = _("no_move_before")
IMPERATIVE_OPENERS = _("imperative_openers")
ENTERING = _("entering")
DOORS = _("doors")
PASSING = _("passing")
ORDINALS = _("ordinals")
SIDE_WORDS = _("sides")  # left, right
SIDES = _("side_enders")
TURN_ADJECTIVES = _("turn_adjectives")
INTENSIFIED = _("intensified")
INTENSIFIED_AFTER_UP = _("intensified_after_up")
UP_PARTICLES = _("up_particles")
WAY_WORDS = _("way_words")
WAY_POSSESSIVES = _("way_possessives")
WAY_REFLEXIVES = _("way_reflexives")
NEGATIONS = _("negations")
NEGATION_ENDS = _("negation_ends")
EXISTENTIAL_VERBS = _("existential_verbs")
ANAPHORS = _("anaphors")
ITEM_PRONOUNS = _("pronouns_of_items")
ANAPHORIC_PLACES = _("anaphoric_places")
ON_WORDS = _("on_words")
SUPPORT_PARTS = _("support_parts")
TAKEN_FROM = _("taken_from")
LEFT_VERB_SUBJECTS = _("left_verb_subjects")
AFTER_COPULA = _("after_copula")
RESUMPTIVE = _("resumptive")
THANKS = _("thanks")
INTENSIFIER_BLOCKERS = _("intensifier_blockers")
NEAR_DOOR = _("near_door_words")
ARTICLES = _("articles")
ENTERING_PERSPECTIVE = _("entering_perspective")
SIDE_PREPOSITIONS = _("side_prepositions")
WAY_OPENERS = _("way_openers")
WAYS_IN = _("ways_in")
NOUN_VERBS = _("noun_verbs")
PRONOUN_SUBJECTS = _("pronoun_subjects")
THING_PRONOUNS = _("thing_pronouns")
INTO_ROOM_WORDS = _("into_room_words")
COORDINATORS = _("coordinators")
WAY_NOUNS = _("way_nouns")
U_TURN_WORDS = _("u_turn_words")
NOT_ADJECTIVES = (
    PHRASE_STARTERS
    | set(CONTINUERS)
    | RELATION_WORDS
    | COPULAS
    | MOTION_VERBS
    | FIND_VERBS
    | _("not_adjective_extra")
)
SPLIT_CONTRACTIONS = LEX.split_contractions
CONFUSIONS = LEX.confusions
SPLIT_BEFORE = LEX.split_before
YOUR_SIDES = _("your_sides")
COMPOUND_HEADS = sorted(_("compound_heads"))
COMPOUND_TAILS = _("compound_tails")
COMMON_WORDS = _("common_words")
SPELLING_TARGETS = _("spelling_targets")
CONTRACTION_SPLITS = LEX.contraction_splits
GENERIC_FURNITURE = LEX.generic_furniture
GENERIC_OBJECT = LEX.generic_objects


@dataclass(frozen=True, kw_only=True)
class Names:
    """Multi-word names in the world, lower case, as token tuples -> canonical name."""

    rooms: dict[Name, str]  # name -> room id ("" for the start room: a path)
    furniture: dict[Name, str]  # name -> the world's name of the items it means
    objects: dict[Name, str]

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
        return cls(rooms=rooms, furniture=furniture, objects=objects)
