"""Room sides, the view on arrival, "right up" and negation, on sentences of our own.

A door phrase takes its side ("in the doorway on your left"), also after "and" with the verb
left out; a side followed by an arrival clause is the view inside the room (IRMRP), not the
room's side; "right" before "up" and a preposition intensifies it; a negated phrase is kept
with its negation word as a reference only, never a target, room side or move.
"""

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from services.parser import vocabulary as V
from services.parser.chunker import chunk_text
from tests.unit.parser.chunkutil import NAMES, chunks, cleaned, tree


def every_chunk(text):
    stack = list(chunk_text(text, NAMES).chunks)
    while stack:
        c = stack.pop()
        yield c
        stack.extend(c.children)


# 3. a door phrase and its side are one room reference ---------------------------------------


@pytest.mark.parametrize(
    "text,expect",
    [
        (
            "walk down the corridor and in the doorway on your left, the mug is on the desk",
            [
                ("ORMRP", "walk down the corridor"),
                ("ORMRP", "in the doorway on your left"),
                ("OBTP", "the mug is on"),
                ("FURTP", "the desk"),
            ],
        ),
        ("go in the door on the right", [("ORMRP", "go in the door on the right")]),
        (
            "go down the hall and through the second door on the left",
            [("ORMRP", "go down the hall"), ("ORMRP", "through the second door on the left")],
        ),
    ],
)
def test_a_door_phrase_takes_its_side(text, expect):
    assert chunks(text) == expect


def test_a_way_in_through_a_door_after_the_room_is_the_rooms_side():
    assert tree("it's in the den, in through the door on your right") == [
        (0, "ORMTP", "in the den"),
        (1, "ORMRP", "in through the door on your right"),
    ]


# 4. a side followed by an arrival clause is the view inside ---------------------------------


@pytest.mark.parametrize(
    "text,side",
    [
        ("the vase is in the living room, on your right as you walk in", "on your right"),
        ("my book's in the den on the left when you come in.", "on the left"),
        ("the cup's in the bedroom, to the right, as you enter.", "to the right"),
    ],
)
def test_a_side_seen_on_arrival_is_inside_the_room(text, side):
    got = tree(text)
    assert (0, "IRMRP", side) in got
    assert not [t for _, t, _ in got if t == "ORMRP"]


@pytest.mark.parametrize(
    "text",
    [
        "the book's in the den on the left",
        # the arrival clause opens the next sentence, or runs on into what follows
        "the book's in the den on the left. when you walk in it's on the shelf",
        "the book's in the den on the left when you walk in look on the shelf",
    ],
)
def test_a_side_without_an_arrival_clause_is_the_rooms_side(text):
    assert (1, "ORMRP", "on the left") in tree(text)


# 5. "right up" + a preposition: "right" intensifies -----------------------------------------


@pytest.mark.parametrize(
    "text,expect",
    [
        (
            "the lamp's on the desk right up against the back wall",
            [
                ("OBTP", "the lamp's on"),
                ("FURTP", "the desk"),
                ("IRMRP", "up against the back wall"),
            ],
        ),
        (  # after a comma the intensifier is at the chunk's edge: outside it
            "the cup's on the nightstand, right up next to the bed",
            [
                ("OBTP", "the cup's on"),
                ("FURTP", "the nightstand"),
                ("FURRP", "up next to the bed"),
            ],
        ),
    ],
)
def test_right_before_up_and_a_preposition_is_no_direction(text, expect):
    assert chunks(text) == expect
    assert not any("right" in c.norm.split() for c in every_chunk(text))


@pytest.mark.parametrize(
    "text,kept",
    [
        ("walk right up to the bookcase", False),
        ("it's not right up against a wall", False),
        ("turn right up the hall", True),  # a turn, and no preposition after "up"
        ("it's on your right up against the wall", True),  # the side noun
        ("take a right up next to the door", True),
    ],
)
def test_which_right_before_up_is_an_intensifier(text, kept):
    words = [t.norm for t in cleaned(text)]
    assert ("right" in words) == kept


# 6. negated phrases state no constraint ------------------------------------------------------


@pytest.mark.parametrize(
    "text,expect",
    [
        (
            "the cup is on the dresser, not on the nightstand",
            [
                (0, "OBTP", "the cup is on"),
                (0, "FURTP", "the dresser"),
                (1, "FURRP", "not on the nightstand"),
            ],
        ),
        (
            "it's on the round table, not the little table",
            [(0, "FURTP", "on the round table"), (1, "FURRP", "not the little table")],
        ),
        (
            "it's not on the couch but on the armchair",
            [(0, "FURTP", "on the armchair"), (1, "FURRP", "not on the couch")],
        ),
        (
            "the mug isn't on the desk, it's on the dresser",
            [
                (0, "OBTP", "the mug"),
                (0, "FURTP", "on the dresser"),
                (1, "FURRP", "isn't on the desk"),
            ],
        ),
        (
            "the statue's in the living room, in the middle, not right up against a wall",
            [
                (0, "OBTP", "the statue's in"),
                (0, "ORMTP", "the living room"),
                (0, "IRMRP", "in the middle"),
                (0, "IRMRP", "not right up against a wall"),
            ],
        ),
    ],
)
def test_a_negated_phrase_is_kept_as_a_reference_with_its_negation(text, expect):
    assert tree(text) == expect


def test_a_negated_support_is_never_the_target():
    assert chunks("the book is not on the shelf") == [
        ("OBTP", "the book is"),
        ("FURRP", "not on the shelf"),
    ]


def test_a_negated_room_or_move_is_dropped():
    assert chunks("it's not in the bedroom, it's in the den") == [("ORMTP", "in the den")]
    assert chunks("don't turn left, go straight") == [("ORMRP", "go straight")]


def test_a_negated_object_is_an_object_reference():
    got = tree("the mug is on the table by the bed, not the one with the lamp")
    assert (1, "OBRP", "not the one with the lamp") in got
    assert (0, "OBTP", "the mug is on") in got


_NEGATED = {"not", "never", "nowhere", "'t"}
_WORDS = sorted(
    {",", ".", "not", "never", "isn't", "don't", "but", "and", "there's", "theres", "it", "that"}
    | {"right", "up", "against", "next", "to", "on", "top", "the", "a", "is", "walk", "go", "in"}
    | {"past", "towards", "door", "left", "when", "you", "come", "as", "wall", "of", "through"}
    | {w for tab in (NAMES.rooms, NAMES.furniture, NAMES.objects) for k in tab for w in k}
)


@settings(max_examples=300, deadline=None)
@given(st.lists(st.sampled_from(_WORDS), max_size=30))
def test_no_chunk_takes_a_negation_as_a_target_side_or_move(words):
    text = " ".join(words)
    r = chunk_text(text, NAMES)
    assert "fault" not in r.message
    for c in every_chunk(text):
        assert text[c.start : c.end] == c.text
        ws = c.norm.split()
        if any(w in _NEGATED for w in ws[:-1]):  # a negation over words of the chunk
            assert c.type in ("FURRP", "IRMRP", "OBRP"), c
            assert ws[0] not in V.MOTION_VERBS, c
