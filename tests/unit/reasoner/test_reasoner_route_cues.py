"""Route words read as a person means them: "four and a half metres" is 4.5 m, and a turn
right before the entering ("turn right and go through it") is the turn in at the door, not
a turn inside the room."""

from __future__ import annotations

import pytest

from services.parser.chunker import chunk_text
from services.parser.vocabulary import Names
from services.reasoner.translator import Translator
from shared.world import load_world

WORLD = load_world()
NAMES = Names.from_world(WORLD)
T = Translator(WORLD)


def _translate(text: str):
    return T.translate(chunk_text(text, NAMES).chunks, text)


@pytest.mark.parametrize(
    ("said", "metres"),
    [("four and a half metres", 4.5), ("2 and a half meters", 2.5), ("three metres", 3.0)],
)
def test_and_a_half_adds_half_a_unit(said, metres):
    (c,) = chunk_text(f"walk about {said}", NAMES).chunks
    assert c.phrase.distance_m == pytest.approx(metres)


def test_and_a_half_keeps_one_phrase_but_and_still_splits_moves():
    result = chunk_text("walk about four and a half metres and turn left", NAMES)
    assert [c.text for c in result.chunks] == ["walk about four and a half metres", "turn left"]


def test_a_turn_before_the_entering_is_the_turn_in_at_the_door():
    text = (
        "Go up the hallway until there's a door on your right. Turn right and go through it, "
        "then walk about three metres, turn right, and the fork is right in front of you."
    )
    t = _translate(text)
    moves = [(n.direction, n.distance_m) for n in t.nodes if n.reference == "NONE"]
    assert moves == [("front", pytest.approx(3.0 - 0.5, abs=0.6)), ("right", -1.0)]
    assert any("the turn in at the door" in n for n in t.notes)


def test_a_turn_after_entering_is_still_a_move_inside():
    t = _translate("go into the living room, then turn right and the fork is in front of you")
    assert [n.direction for n in t.nodes if n.reference == "NONE"] == ["right"]
