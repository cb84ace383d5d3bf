"""Self-repairs (``services/parser/repairs.py``), on sentences of our own: the markers
("no, sorry,", "no wait", "actually", "or rather", "well no", "wrong way"), a bare noun
phrase, side or ordinal filling the slot of the phrase before, a move replacing a move (its
pronoun read as the old move's landmark), and words that are no markers in context."""

import pytest

from tests.unit.parser.chunkutil import cleaned, read


def words(text):
    return [("*" if t.repair else "") + t.norm for t in cleaned(text)]


# the markers ---------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "text,flagged",
    [
        ("walk to the desk, no, sorry, the dresser", "*the"),
        ("walk to the desk, no wait, the dresser", "*the"),
        ("walk to the desk, sorry, I mean the dresser", "*the"),
        ("walk to the desk, no the dresser", "*the"),
        ("walk to the desk, actually the dresser", "*the"),
        ("walk to the desk, or rather the dresser", "*the"),
        ("walk to the desk, well no, the dresser", "*the"),
        ("walk to the desk, wait, no, the dresser", "*the"),
        ("turn left, no, wrong way, right", "*right"),
    ],
)
def test_repair_markers_go_and_flag_the_word_after_them(text, flagged):
    got = words(text)
    assert flagged in got
    assert not {"no", "sorry", "wait", "actually", "rather", "wrong"} & set(got)


@pytest.mark.parametrize(
    "text",
    [
        "the night table with no lamp on it",  # "no" before a noun: a determiner
        "the cup is actually on the desk",  # "actually" inside a clause: a filler
        "the cup, actually, is on the desk",  # before a copula: nothing to replace
        "the mug is on the table by the bed, I mean.",  # before a sentence mark
    ],
)
def test_no_repair_where_the_marker_words_mean_something_else(text):
    assert not any(w.startswith("*") for w in words(text))


# a bare noun phrase, side or ordinal fills the slot of the phrase before ----------------------


def test_a_furniture_name_replaces_the_landmark_of_a_move():
    got = read("walk over to the couch, no, sorry, the recliner, and the vase is on the shelf")
    assert got[0] == ("ORMRP", "the recliner", "walk over to the recliner")
    assert ("FURTP", "the shelf", "the shelf") in got
    assert not any("couch" in n for _, _, n in got)


def test_the_repaired_landmark_is_what_a_pronoun_refers_back_to():
    got = read("head over to the desk, no, the dresser, and the book's on top of it")
    assert got[0] == ("FURTP", "the dresser", "head over to the dresser")


def test_a_side_replaces_the_side_of_a_move():
    got = read("go in the door on your right, no, your left, and the mug's on the desk")
    assert got[0] == ("ORMRP", "your left", "go in the door on your left")


def test_a_side_alone_replaces_the_direction_of_a_turn():
    got = read("turn right, no, wrong way, left, and the cup's on the table")
    assert got[0] == ("ORMRP", "left", "turn left")


def test_an_ordinal_replaces_the_ordinal_of_a_door():
    got = read("walk past the first door, sorry, the second, and go in")
    assert got[0] == ("ORMRP", "the second", "walk past the second door")


def test_a_name_replaces_the_item_the_object_is_on():
    assert read("the book is on the dresser, no, the desk") == [
        ("OBTP", "the book is on", "the book is on"),
        ("FURTP", "the desk", "the desk"),
    ]
    assert read("the cup's on the nightstand, or rather the dresser")[-1] == (
        "FURTP",
        "the dresser",
        "the dresser",
    )


def test_a_room_replaces_the_room():
    got = read("go into the bedroom, no wait, the den, and the vase is on the shelf")
    assert got[0] == ("ORMTP", "the den", "go into the den")


def test_an_answer_replaces_the_room_asked_about():
    assert read("Is it in the bedroom? No, the den.") == [("ORMTP", "the den", "in the den")]


# a move replaces the move before it ---------------------------------------------------------


def test_a_move_replaces_a_move_and_its_pronoun_is_the_old_landmark():
    got = read(
        "walk past the second door on the left, no wait, go through it. the mug's on the desk"
    )
    assert got[0] == ("ORMRP", "go through it", "go through the second door on the left")
    assert [t for t, _, _ in got] == ["ORMRP", "OBTP", "FURTP"]


def test_a_move_after_the_repair_is_inside_the_room():
    got = read("go past the door on the right, no wait, go through it, then turn left")
    assert got[0][0] == "ORMRP" and got[0][2] == "go through the door on the right"
    assert got[1] == ("IRMRP", "turn left", "turn left")


def test_a_move_without_a_pronoun_replaces_the_move_as_said():
    got = read("go down the hall, sorry, go up the hall and into the den")
    assert got[:2] == [
        ("ORMRP", "go up the hall", "go up the hall"),
        ("ORMTP", "into the den", "into the den"),
    ]


def test_a_way_replaces_a_way_of_the_same_move():
    got = read("take the second door, sorry, the third door on the left")
    assert got == [("ORMRP", "the third door on the left", "the third door on the left")]


def test_a_repaired_relation_replaces_the_relation_of_the_same_type():
    got = read("the fork's on the table by the couch, actually by the armchair")
    assert ("FURRP", "by the armchair", "by the armchair") in got
    assert not any("couch" in x for _, x, _ in got)
