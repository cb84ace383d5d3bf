"""Natural speech, on sentences of our own: words heard for others ("their" for "there",
"off" for "of", "too"/"two" for "to", "your"/"you're"), a viewpoint imagined in a seat or a
bed, the object's own support over an item named before it, terse route speech ("Hall,
second door left"), and "head for"/"make for" as moves."""

import pytest

from services.parser.tokens import tokenize
from tests.unit.parser.chunkutil import chunks, cleaned, tree


def norms(text):
    return " ".join(t.norm for t in cleaned(text))


# words heard for others ----------------------------------------------------------------------


@pytest.mark.parametrize(
    "text,meant",
    [
        ("the vase is their, next to the lamp", "the vase is there , next to the lamp"),
        ("their's a shelf by the window", "there 's a shelf by the window"),
        ("theirs a shelf by the window", "there 's a shelf by the window"),
        ("the remote is on the couch over their", "the remote is on the couch over there"),
        ("the book is on top off the dresser", "the book is on top of the dresser"),
        ("it's in front off the tv", "it 's in front of the tv"),
        ("walk too the bed", "walk to the bed"),
        ("turn two your left", "turn to your left"),
        ("your going to see a desk", "you 're going to see a desk"),
        ("it's on you're right", "it 's on your right"),
    ],
)
def test_words_heard_for_others_are_read_as_meant(text, meant):
    assert norms(text) == meant


@pytest.mark.parametrize(
    "text",
    [
        "the lamp is on their desk",  # a possessive before its noun
        "the cup is on your left",
        "put the two of them on the desk",
        "take the mug off the table",
        "you're too close to the wall",
        "my wife used to tell me off about it",  # "tell", one letter from "telly"
    ],
)
def test_real_uses_of_those_words_are_kept(text):
    assert norms(text) == " ".join(clean_words(text))


def clean_words(text):
    return [t.norm for t in tokenize(text)]


def test_there_on_top_of_it_refers_back_to_the_item_moved_to():
    got = chunks("walk over to the dresser, the book is their, on top off it")
    assert got[0] == ("FURTP", "walk over to the dresser")
    assert ("OBTP", "the book is their") in got


# a viewpoint imagined in a seat or a bed ----------------------------------------------------


def test_the_seat_of_an_imagined_viewpoint_is_a_reference_not_the_target():
    assert tree(
        "If you were sitting in the armchair, the vase would be on the shelf to your left"
    ) == [
        (0, "OBTP", "the vase would be on"),
        (0, "FURTP", "the shelf"),
        (1, "FURRP", "in the armchair"),
        (1, "IRMRP", "to your left"),
    ]


@pytest.mark.parametrize(
    "text,seat",
    [
        ("if you lay on the bed, the cup would be on the night table at your right", "on the bed"),
        (
            "the book's on the desk on your left if you sat down in the desk chair",
            "in the desk chair",
        ),
        (
            "when you sit on the sofa, the remote control is on the table at your left",
            "on the sofa",
        ),
    ],
)
def test_an_imagined_viewpoint_anywhere_in_the_description(text, seat):
    got = chunks(text)
    assert ("FURRP", seat) in got
    furtp = [x for t, x in got if t == "FURTP"]
    assert len(furtp) == 1 and seat not in furtp[0]


def test_a_modal_copula_makes_the_object_phrase():
    assert ("OBTP", "the mug'd be on") in chunks("the mug'd be on the desk")
    assert ("OBTP", "the statue should be on") in chunks("the statue should be on the shelf")


def test_an_arrival_is_still_a_perspective_clause():
    assert chunks("when you're standing at the door, the mug is on the desk") == [
        ("OBTP", "the mug is on"),
        ("FURTP", "the desk"),
    ]


# the object's own support beats an item named before it -------------------------------------


@pytest.mark.parametrize(
    "text,target",
    [
        ("the recliner, and the vase is on the small table beside it", "the small table"),
        (
            "look for the couch, the remote control is on the low table in front of it",
            "the low table",
        ),
        ("the bed. you'll find the mug on the nightstand next to it", "on the nightstand"),
    ],
)
def test_the_objects_support_is_the_target(text, target):
    got = chunks(text)
    assert [x for t, x in got if t == "FURTP"] == [target]


# terse route speech -------------------------------------------------------------------------


@pytest.mark.parametrize(
    "text,side",
    [
        ("Corridor, second door left. In about two metres, stop.", "second door left"),
        ("hallway, first door right, then turn left", "first door right"),
        ("down the hall, third door on the right", "third door on the right"),
    ],
)
def test_naming_the_hall_is_no_entering_so_the_door_is_the_rooms_side(text, side):
    got = chunks(text)
    assert got[0] == ("ORMRP", side)
    assert all(t == "IRMRP" for t, _ in got[1:])  # what follows is through that door


# "head for", "make for": moves ----------------------------------------------------------------


@pytest.mark.parametrize(
    "text,move",
    [
        ("go into the den and head for the bookcase", ("IRMRP", "head for the bookcase")),
        ("make for the dresser", ("ORMRP", "make for the dresser")),
    ],
)
def test_head_for_is_a_move_to_a_landmark(text, move):
    assert chunks(text)[-1] == move


def test_head_for_is_the_target_when_the_object_is_said_to_be_on_it():
    got = chunks("go into the bedroom and make for the desk, the laptop is on the left side of it")
    assert ("FURTP", "make for the desk") in got
    got = chunks("head for the desk, and the monitor's there, on top of it")
    assert got[0] == ("FURTP", "head for the desk")
