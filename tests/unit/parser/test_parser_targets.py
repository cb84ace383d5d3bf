"""Which furniture phrase is the target (FURTP), on sentences of our own (in no corpus).

An item introduced by "there is" is the target when the object is then said to be on it
(or when nothing else is); a pronoun of support ("on it", "on that", "on top", "off it")
refers back to the last item introduced or moved to; a move to a furniture item is a move,
not the target; a furniture name restated after a comma joins the phrase before it.
"""

import pytest

from services.parser import joins
from services.parser import targets as T
from services.parser import vocabulary as V
from tests.unit.parser.chunkutil import chunks, marked, phrases_of, tree


def targets(text):
    return [x for t, x in chunks(text) if t == "FURTP"]


def moves(text):
    """Motion chunks the reasoner would walk: ORMRP/IRMRP opening with a motion verb."""
    return [
        x
        for t, x in chunks(text)
        if t in ("ORMRP", "IRMRP") and x.split()[0].lower() in V.MOTION_VERBS
    ]


# 1. "there is" introduces the target ----------------------------------------------------------


@pytest.mark.parametrize(
    "text,expect",
    [
        (
            "there's a little table beside the armchair, my glasses are on it",
            [
                (0, "FURTP", "there's a little table"),
                (1, "FURRP", "beside the armchair"),
                (0, "OBTP", "my glasses are on"),
            ],
        ),
        (
            "theres a round table near the bed and the vase is on that",
            [
                (0, "FURTP", "theres a round table"),
                (1, "FURRP", "near the bed"),
                (0, "OBTP", "the vase is on"),
            ],
        ),
        (
            "there are shelves behind the sofa and the vase is there",
            [
                (0, "FURTP", "there are shelves"),
                (1, "FURRP", "behind the sofa"),
                (0, "OBTP", "the vase is there"),
            ],
        ),
    ],
)
def test_an_item_introduced_by_there_is_is_what_the_object_is_on(text, expect):
    assert tree(text) == expect


@pytest.mark.parametrize(
    "text,target",
    [
        # after a perspective clause ending in "there": the second "there" is existential
        ("when you get there there is a bookcase, the statue is on it", "there is a bookcase"),
        ("once you're inside there's a desk, the laptop's sitting on top", "there's a desk"),
        # a landmark before it ("reach the dresser") stays a reference
        (
            "before you reach the bed there's a small table, the cup's on it",
            "there's a small table",
        ),
    ],
)
def test_the_item_introduced_after_a_clause_about_the_addressee(text, target):
    assert targets(text) == [target]


def test_an_item_introduced_is_the_target_when_nothing_else_is():
    assert chunks("in the den there's a bookcase by the tv") == [
        ("ORMTP", "in the den"),
        ("FURTP", "there's a bookcase"),
        ("FURRP", "by the tv"),
    ]


def test_an_item_introduced_stays_a_reference_beside_a_named_support():
    got = tree("there's a couch by the window and the fork is on the table in front of it")
    assert (0, "FURTP", "the table") in got
    assert (1, "FURRP", "there's a couch") in got


# 2. a move to a furniture item is a move, not the target --------------------------------------


@pytest.mark.parametrize(
    "text,move,target",
    [
        (
            "head towards the bookcase and the mug is on the coffee table",
            "head towards the bookcase",
            "the coffee table",
        ),
        (
            "go into the living room, walk round the back of the couch and the remote control "
            "is on the side table",
            "walk round the back of the couch",
            "the side table",
        ),
        (
            "walk past the dresser and the monitor's on the round table",
            "walk past the dresser",
            "the round table",
        ),
        (
            "turn left at the bed, the cup's on the nightstand",
            "turn left at the bed",
            "the nightstand",
        ),
        (
            "keep walking over to the armchair, the book is on the end table",
            "keep walking over to the armchair",
            "the end table",
        ),
    ],
)
def test_a_move_to_a_furniture_item_is_a_move(text, move, target):
    assert move in moves(text)
    assert targets(text) == [target]
    # a move is top level, never nested under the target
    assert all(d == 0 for d, t, x in tree(text) if x == move)


def test_a_move_inside_the_room_is_an_inside_reference():
    assert ("IRMRP", "walk round the back of the couch") in chunks(
        "go into the living room and walk round the back of the couch, the fork's on the table"
    )
    assert ("ORMRP", "head towards the bookcase") in chunks(
        "head towards the bookcase and the mug is on the coffee table"
    )


def test_an_untyped_apostrophe_after_a_move_still_gives_the_object_and_its_support():
    assert chunks("walk past the dresser and the monitors on the round table") == [
        ("ORMRP", "walk past the dresser"),
        ("OBTP", "the monitors on"),
        ("FURTP", "the round table"),
    ]


def test_looking_on_an_item_is_still_the_support():
    assert targets("go into the bedroom and look on the little table") == [
        "look on the little table"
    ]


def test_path_words_after_the_landmark_stay_in_the_move():
    assert moves("walk past the couch through the door") == ["walk past the couch through the door"]


@pytest.mark.parametrize(
    "text,target",
    [
        ("go over to the dresser, the book is on top of it", "go over to the dresser"),
        ("walk up to the desk and grab the laptop off it", "walk up to the desk"),
        ("head to the bookcase and you'll find the vase on it", "head to the bookcase"),
    ],
)
def test_a_pronoun_of_support_makes_the_item_moved_to_the_target(text, target):
    assert targets(text) == [target]
    assert not moves(text)


def test_there_does_not_refer_back_to_an_item_moved_past():
    # "there" may point at a region ("the far corner"): the couch stays a landmark
    text = "walk past the couch to the far corner, the statue is there"
    assert targets(text) == []
    assert "walk past the couch" in moves(text)


# a furniture name restated after a comma -----------------------------------------------------


def test_a_furniture_name_restated_after_a_comma_joins_the_phrase_before():
    assert chunks("head past the couch, the big sofa, and the figurine is on the end table") == [
        ("ORMRP", "head past the couch, the big sofa"),
        ("OBTP", "the figurine is on"),
        ("FURTP", "the end table"),
    ]
    assert targets("the mug is on the table, the round table") == ["the table, the round table"]
    # a relation after a comma is no restatement
    assert ("FURRP", "closer to the desk") in chunks(
        "the cup's on the nightstand by the bed, the one closer to the desk"
    )


def test_a_furniture_item_described_is_a_landmark_not_the_support():
    # "the couch is over there by the window, the cup's on the table behind it": the couch is
    # the subject of its own clause; where it is does not say where the cup is
    from services.parser.chunker import chunk_text
    from services.parser.vocabulary import Names
    from shared.world import load_world

    r = chunk_text(
        "go in the living room, the couch is on the left, and the cup is on the table behind it",
        Names.from_world(load_world()),
    )
    kinds = [(c.type, c.text) for c in r.chunks for c in [c, *c.children]]
    assert ("FURTP", "the table") in kinds
    assert not any(t == "IRMRP" and "left" in x for t, x in kinds)


# the module's functions, directly -------------------------------------------------------------


@pytest.mark.parametrize(
    ("words", "head"),
    [
        ("next to the bed", ["next", "to"]),
        ("make your way over to the desk", ["make", "over", "to"]),
        ("get yourself to the bed", ["get", "to"]),
        ("the bed", []),
    ],
)
def test_head_is_the_words_before_the_noun_phrase(words, head):
    assert T.head(words.split()) == head


@pytest.mark.parametrize(
    ("words", "support"),
    [
        ("on the table", True),
        ("on top of the desk", True),
        ("look on the round table", True),
        ("in the drawer", True),
        ("the table", True),
        ("next to the bed", False),
        ("by the bed", False),
        ("in front of the couch", False),
    ],
)
def test_is_support(words, support):
    assert T.is_support(words.split()) is support


@pytest.mark.parametrize(
    "words",
    ["at the foot of the bed", "on the other side of the bed", "look on the far side of the desk"],
)
def test_a_relation_of_several_words_is_no_support(words):
    assert not T.is_support(words.split())


def test_introduced_and_existential():
    there, by = phrases_of("there's a small table by the bed")
    assert T.existential(there) and T.introduced(there)
    assert not T.existential(by) and not T.introduced(by)
    (seen,) = phrases_of("you'll see a table")
    assert T.introduced(seen) and not T.existential(seen)
    (shelves,) = phrases_of("there are shelves")
    assert T.existential(shelves)


@pytest.mark.parametrize(
    ("text", "back"),
    [
        ("the cup's on it", "it"),
        ("the monitor's on that", "it"),
        ("it's sitting on top", "it"),
        ("grab the vase off it", "it"),
        ("the case is there, on top of it", "it"),
        ("the laptop's on the left side of it", "it"),
        ("the vase is there", "there"),
        ("the cup is on the table", ""),
        ("the cup is next to it", ""),
        ("the cup is on the one by the window", "it"),  # the kind named before
        ("not the nightstand with the statue on it", ""),  # what tells that item apart
        ("the one that has the laptop on it", ""),
    ],
)
def test_refers_back(text, back):
    assert T.refers_back(marked(text)) == back


@pytest.mark.parametrize(
    "text,target",
    [
        # "the one" after the object: the kind introduced before, not an item named after
        (
            "there's a nightstand on each side of the bed. the mug is on the one in the far "
            "corner, on the side of the bed nearest the desk",
            "there's a nightstand",
        ),
        # "it's the ..." points out the item that "on top" then refers to, not the one passed
        (
            "walk past the foot of the bed to the back wall, then it's the nightstand in the "
            "corner. the mug is on top",
            "it's the nightstand",
        ),
        # an object that tells another item apart is not the fetched object's "on it"
        (
            "the mug is on the nightstand by the window, on the desk side of the bed. not the "
            "nightstand with the statue on it",
            "the nightstand",
        ),
    ],
)
def test_a_pronoun_of_support_refers_to_an_item_named_before_it(text, target):
    assert targets(text) == [target]


def test_after_a_self_repair_the_object_is_on_the_support_said_then():
    text = (
        "the mug is on the nightstand by the bed. hang on, no, that's the statue. the mug is "
        "on the little table next to the armchair"
    )
    assert targets(text) == ["the little table"]
    # with no repair, the first support said stays the target
    assert targets("the mug is on the nightstand by the bed. the statue is on the desk") == [
        "the nightstand"
    ]


def test_landmark_and_antecedent():
    (walk,) = joins.merge_motion(phrases_of("walk towards the dresser"))
    assert T.landmark(walk) and T.antecedent(walk)
    there, by = phrases_of("there's a small table by the bed")
    assert T.antecedent(there) and not T.antecedent(by)  # "by the bed" qualifies the table
    (negated,) = phrases_of("not the bed")
    assert not T.antecedent(negated)


def labelled(*spec):
    """Phrases of one-phrase texts with the kinds given: (kind, text)."""
    out = []
    for kind, text in spec:
        (p,) = phrases_of(text)
        p.kind = kind
        out.append(p)
    return out


def test_choose_prefers_a_pronouns_referent_then_the_objects_support_then_the_first():
    ps = labelled(("FURRP", "by the window"), ("OBTP", "the statue"), ("FURTP", "on the desk"))
    T.choose(ps, None)
    assert [p.kind for p in ps] == ["FURRP", "OBTP", "FURTP"]  # the object's own support
    ps = labelled(("FURTP", "on the desk"), ("FURRP", "by the window"))
    T.choose(ps, ps[1])
    assert [p.kind for p in ps] == ["FURRP", "FURTP"]  # the item "on it" refers back to
    ps = labelled(("FURRP", "there's a table"), ("FURRP", "by the window"))
    T.choose(ps, None)
    assert [p.kind for p in ps] == ["FURTP", "FURRP"]  # an item introduced by "there is"
    ps = labelled(("FURRP", "not the desk"), ("FURRP", "by the window"))
    ps[0].negated = True
    T.choose(ps, None)
    assert [p.kind for p in ps] == ["FURRP", "FURTP"]  # never a negated one


# A support stated with its preposition or verb is the target before a bare noun phrase ------


@pytest.mark.parametrize(
    ("text", "target"),
    [
        ("oh the mug, the bed's unmade, sorry, it's on the nightstand", "on the nightstand"),
        ("the fork, the settee's a mess, anyway it's on the long table", "on the long table"),
        (
            "the glasses case, the armchair's new by the way, it is on the little table",
            "on the little table",
        ),
        ("the laptop, the desk", "the desk"),  # a bare noun phrase alone is still the target
    ],
)
def test_a_stated_support_wins_over_a_bare_noun_phrase(text, target):
    assert targets(text) == [target]
