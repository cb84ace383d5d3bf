"""The parser emits every chunk with its typed phrase: the chunk's words read once by the
lexicon in the home (``shared.phrase_reader``), names normalised to the home's."""

from __future__ import annotations

from pathlib import Path

import pytest

from services.parser.vocabulary import Names
from shared.schema import Chunk, Phrase
from shared.world import DEFAULT_WORLD, World, load_world
from tests.unit.parser.chunkutil import chunk_objects

NAMES = Names.from_world(load_world())


def _chunks(text: str, names: Names = NAMES) -> list[Chunk]:
    return chunk_objects(text, names)


def _phrase(text: str, kind: str, names: Names = NAMES) -> Phrase:
    """The typed phrase of the one chunk of ``kind`` in ``text``."""
    found = [c for c in _chunks(text, names) if c.type == kind]
    assert len(found) == 1, [(c.type, c.text) for c in _chunks(text, names)]
    assert found[0].phrase is not None
    return found[0].phrase


def test_every_chunk_carries_a_typed_phrase():
    text = "go into the living room, the fork is on the table behind the couch"
    assert all(isinstance(c.phrase, Phrase) for c in _chunks(text))


def test_a_furniture_reference_with_a_modifier_and_a_side():
    # "settee" is a lexicon synonym of the home's couch; "big" tells which
    p = _phrase("the fork is on the table to the left of the big settee", "FURRP")
    assert (p.head_kind, p.head, p.furniture) == ("furniture", "couch", ["couch"])
    assert p.relation == "left" and p.side == "left" and p.directions == ["left"]
    assert p.modifiers == ["big"]
    assert not p.negated and not p.motion


def test_a_word_inside_a_name_is_no_modifier():
    # "small table" and "low table" are names the world file gives its tables
    p = _phrase("the fork is on the small table", "FURTP")
    assert p.head == "small table" and p.modifiers == []


def test_an_ordinal_door_and_its_side():
    p = _phrase("take the second door on the right, the fork is on the table", "ORMRP")
    assert (p.ordinal, p.counted, p.side) == (2, "door", "right")
    assert p.door and p.way_in and p.motion
    # a door passed on the way counts the one after it
    passed = _phrase("walk past the first door, the fork is on the table", "ORMRP")
    assert (passed.ordinal, passed.counted) == (2, "door")


def test_an_ordinal_item():
    p = _phrase("the fork is on the first table", "FURTP")
    assert (p.ordinal, p.counted, p.head) == (1, "table", "table")


@pytest.mark.parametrize(
    ("text", "metres", "counted"),
    [
        (
            "go into the living room, walk forward about three metres, the fork is on the table",
            3.0,
            True,
        ),
        ("go into the living room, go forward a few steps, the fork is on the table", 1.0, False),
    ],
)
def test_a_distance_in_metres(text, metres, counted):
    p = _phrase(text, "IRMRP")
    assert p.distance_m == pytest.approx(metres) and p.counted_distance is counted
    assert p.motion and not p.turn


def test_a_move_to_the_wall_has_no_length_but_an_end():
    text = "go into the living room, walk to the far wall, the fork is on the table"
    p = _phrase(text, "IRMRP")
    assert p.distance_m is None and p.until == "wall"


def test_a_room_synonym_of_the_lexicon_is_the_homes_room():
    # the world file names its living room [living room, family room, den]; "lounge" is the
    # lexicon's word for that kind of room
    p = _phrase("the fork is in the lounge on the table", "ORMTP")
    assert (p.head_kind, p.head, p.rooms) == ("room", "living_room", ["living_room"])


def _home(tmp_path: Path, old: str, new: str) -> World:
    text = DEFAULT_WORLD.read_text(encoding="utf-8")
    assert old in text
    path = tmp_path / "home.yaml"
    path.write_text(text.replace(old, new, 1), encoding="utf-8")
    return load_world(path)


def test_a_room_name_of_the_world_file_is_the_homes_room(tmp_path):
    # "the snug" is no word of the lexicon: only this home's world file gives it
    world = _home(tmp_path, "names: [living room, family room, den]", "names: [living room, snug]")
    names = Names.from_world(world)
    p = _phrase("the fork is in the snug on the table", "ORMTP", names)
    assert (p.head_kind, p.head) == ("room", "living_room")
    # and in the paper home, whose file does not name it, it names no room
    assert not any(c.phrase.rooms for c in _chunks("the fork is in the snug on the table"))


def test_a_negated_reference_is_typed_negated():
    p = _phrase("the fork is on the table, not behind the couch", "FURRP")
    assert p.negated and p.relation_negated and p.relation == "back"
    # "not far from" is a relation of its own, not a negation of one
    near = _phrase("the fork is on the table not far from the couch", "FURRP")
    assert near.relation == "side" and not near.relation_negated
    # ... also with "in" or "away" inside it ("not far in from the door")
    for text in (
        "the fork is on the table not far in from the couch",
        "the fork is on the table not far away from the couch",
    ):
        near = _phrase(text, "FURRP")
        assert near.relation == "side" and not near.relation_negated, text
