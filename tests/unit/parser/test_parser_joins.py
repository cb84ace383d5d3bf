"""joins.py: a move's words in one phrase, a path and its side, an appositive restated."""

import pytest

from services.parser import joins
from tests.unit.parser.chunkutil import phrases_of


def texts(ps):
    return [" ".join(p.words()) for p in ps]


def moves(text):
    """(words, is a move) of each phrase after merge_motion."""
    return [(" ".join(p.words()), p.motion) for p in joins.merge_motion(phrases_of(text))]


@pytest.mark.parametrize(
    ("phrase", "side"),
    [
        ("on your right", True),
        ("to the left", True),
        ("on the left-hand side", True),
        ("in the back", False),
        ("on the right of the couch", False),  # names furniture
    ],
)
def test_is_side(phrase, side):
    (p,) = [q for q in phrases_of(f"it is {phrase}") if q.words()[0] in ("on", "to", "in")]
    assert joins.is_side(p) is side


def test_a_bare_verb_joins_the_room_after_it_and_is_no_move():
    assert texts(phrases_of("go into the bedroom")) == ["go", "into the bedroom"]
    assert moves("go into the bedroom") == [("go into the bedroom", False)]
    # the object's support joins too, and stays static
    assert moves("look on the table") == [("look on the table", False)]


def test_a_furniture_landmark_is_part_of_the_move():
    assert moves("turn left at the bed") == [("turn left at the bed", True)]
    assert moves("walk past the couch through the door") == [
        ("walk past the couch through the door", True)
    ]


def test_a_door_takes_its_side_and_a_path_after_and_is_a_move_of_its_own():
    assert moves("go in the door on your left") == [("go in the door on your left", True)]
    assert moves("go up the hall and in the door on the right") == [
        ("go up the hall", True),
        ("in the door on the right", True),
    ]


def test_a_restated_landmark_after_a_comma_stays_apart_from_the_move():
    assert moves("go past the chair, the desk chair") == [
        ("go past the chair", True),
        ("the desk chair", False),
    ]


def test_join_paths_gives_a_way_its_direction():
    ps = joins.join_paths(phrases_of("the living room through the door on the right"))
    assert texts(ps) == ["the living room", "through the door on the right"]
    assert ps[1].path and not ps[0].path
    # a way with a direction of its own, or a place, joins nothing
    ps = joins.join_paths(phrases_of("the living room by the door on the right"))
    assert texts(ps) == ["the living room", "by the door", "on the right"]


def test_nothing_joins_a_negated_phrase():
    joined = joins.join_paths(phrases_of("the living room through the door not on the right"))
    assert texts(joined) == ["the living room", "through the door", "not on the right"]
    assert not any(p.path for p in joined)
    joined = joins.join_appositives(phrases_of("the chair, not the desk chair"))
    assert texts(joined) == ["the chair", "not the desk chair"]


def test_join_appositives_joins_a_restated_furniture_name():
    ps = joins.join_appositives(phrases_of("on the table, the round table"))
    assert texts(ps) == ["on the table the round table"]
    assert [m[0] for m in ps[0].mentions] == ["furniture", "furniture"]
    # a relation after the comma is no restatement (a comparative opens its own phrase)
    ps = joins.join_appositives(phrases_of("on the table, the one closer to the desk"))
    assert texts(ps) == ["on the table", "the one", "closer to the desk"]
    # nor is a name without the comma
    ps = joins.join_appositives(phrases_of("on the table the round table"))
    assert texts(ps) == ["on the table", "the round table"]
