"""Which item the object is on when the words say it another way than "on the X", on
sentences of our own (in no corpus): an item said to have an object on it, an item said
where it stands and then restated by "on top" or a part of it, the item a move ends at, and
words said clipped or in a regional form.
"""

import pytest

from services.parser import targets as T
from services.parser.tokens import tokenize
from tests.unit.parser.chunkutil import chunks, cleaned, marked


def targets(text):
    return [x for t, x in chunks(text) if t == "FURTP"]


# an item said to have an object on it ---------------------------------------------------------


@pytest.mark.parametrize(
    "text,target",
    [
        (
            "go to the couch; the little table at the end of the sofa has the mug on it",
            "the little table",
        ),
        (
            "the bed's ahead; up by the headboard is a nightstand with the mug on it",
            "nightstand with",
        ),
        (
            "go to the far wall. The bedside table there has my glasses case on it.",
            "The bedside table there has",
        ),
        (
            "go in, the desk chair on your left, the round table at the back with my cup on it",
            "the round table",
        ),
    ],
)
def test_an_item_said_to_have_an_object_on_it_is_the_support(text, target):
    assert target in " | ".join(targets(text)), chunks(text)


@pytest.mark.parametrize(
    "text,not_target",
    [
        # the object is by it, not on it
        ("the mug is on the bed, next to the little table with the lamp on it", "little table"),
        # denied
        ("the mug is on the dresser, not the desk with the lamp on it", "desk"),
    ],
)
def test_an_item_the_object_is_by_or_one_denied_is_no_holder(text, not_target):
    assert not any(not_target in t for t in targets(text)), chunks(text)


# an item said where it stands, then "on top" or a part of it ----------------------------------


@pytest.mark.parametrize(
    "text,target",
    [
        (
            "go in; the bed's straight ahead, and the chest of drawers is against the left"
            " wall. The mug's on top, on the end nearest the chair.",
            "the chest of drawers is",
        ),
        (
            "the bed is ahead with its foot towards you; the mug is on the north side of it",
            "the bed is",
        ),
    ],
)
def test_an_item_said_where_it_stands_is_what_on_top_refers_back_to(text, target):
    assert targets(text) == [target], chunks(text)


def test_a_part_said_without_its_item_is_the_part_of_the_item_moved_to():
    text = "turn right. Go two metres, around the armchair, to the desk. The mug's on the left end."
    assert targets(text) == ["to the desk"], chunks(text)


@pytest.mark.parametrize(
    "text,back",
    [
        ("the mug is on the left end.", "it"),
        ("the mug is on the end closest to you.", "it"),
        ("the mug is on the top, in the middle.", "it"),
        # "on the left side" may be a room's: only an item's own parts (end, top, edge)
        ("the mug is on the left side.", ""),
        ("the mug is on the far side.", ""),
    ],
)
def test_only_an_items_own_part_said_alone_refers_back_to_an_item(text, back):
    assert T.refers_back(marked(text)) == back


def test_the_item_a_move_ends_at_is_what_on_that_one_refers_back_to():
    text = (
        "go straight over, with the bed on your right, to the nearer of the two bedside"
        " tables. The mug is on that one."
    )
    assert targets(text) == ["to the nearer of the two bedside tables"], chunks(text)


# words said clipped or in a regional form -----------------------------------------------------


@pytest.mark.parametrize(
    "text,words",
    [
        ("in front o' the couch", ["in", "front", "of", "the", "couch"]),
        ("the table wi' the lamp", ["the", "table", "with", "the", "lamp"]),
        ("the livin' room", ["the", "living", "room"]),
        ("no' that one", ["not", "that", "one"]),
        ("the kids' room", ["the", "kids", "'", "room"]),  # a plural's possessive is kept
        ("five o'clock", ["five", "o", "'clock"]),
    ],
)
def test_a_word_said_clipped_is_the_word_meant(text, words):
    assert [t.norm for t in tokenize(text)] == words


def test_regional_words_are_read_as_meant():
    words = [t.norm for t in cleaned("the mug's doon the hall, on the reet, frae the door")]
    assert words[3:] == [
        "down",
        "the",
        "hall",
        ",",
        "on",
        "the",
        "right",
        ",",
        "from",
        "the",
        "door",
    ]


def test_a_side_with_a_lead_word_as_you_come_in_from_a_room_is_the_view_inside():
    text = "The mug's on the bed in the bedroom. Over on the left as you come in from the hall."
    got = chunks(text)
    assert ("IRMRP", "Over on the left") in got, got
    assert ("ORMRP", "Over on the left") not in got
