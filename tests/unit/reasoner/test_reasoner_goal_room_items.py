"""Items the goal room lacks, read as people mean them: a reference said on the way, before
the description enters its last room, is a landmark of the way (it does not refuse the
description); an item introduced later is the support rather than one only passed; and a
described name no item of the room has ("the small table" for a kitchen table) is the
room's item of that kind, with the description as a size."""

from __future__ import annotations

from pathlib import Path

from services.parser.chunker import chunk_text
from services.parser.vocabulary import Names
from services.reasoner.translator import Translator
from shared.schema import Status
from shared.world import load_world

# flat_hallway: the kitchen (fridge, island, counter) opens into the dining room (sideboard)
FLAT = load_world(Path(__file__).resolve().parents[3] / "scenarios" / "homes" / "flat_hallway.yaml")
T = Translator(FLAT)


def _translate(text: str):
    return T.translate(chunk_text(text, Names.from_world(FLAT)).chunks, text)


def test_a_reference_on_the_way_into_another_room_is_dropped_with_a_note():
    t = _translate(
        "go into the kitchen, with the fridge on your left go through the opening into the "
        "dining room, the wallet is on the sideboard"
    )
    assert (t.status, t.room, t.target) == (Status.RUNNING, "dining_room", "sideboard")
    assert not any(n.reference_object == "fridge" for n in t.nodes)
    assert any("a landmark on the way" in note for note in t.notes)


def test_a_reference_said_before_the_going_in_is_a_landmark_of_the_way():
    t = _translate(
        "the wallet is in the dining room, the doorway on your left just before the fridge. "
        "Inside, it's on the sideboard"
    )
    assert (t.status, t.room, t.target) == (Status.RUNNING, "dining_room", "sideboard")
    assert any("a landmark on the way" in note for note in t.notes)


def test_a_reference_the_goal_room_lacks_said_of_the_goal_still_refuses():
    t = _translate("the wallet is on the sideboard next to the island")
    assert t.status == Status.UNGROUNDED
    assert "no island in the dining_room" in t.message


def test_an_item_introduced_is_the_support_not_one_passed():
    t = _translate(
        "go through the study door, past the bookcase on that wall. The desk's straight "
        "ahead in front of the chair, and it's on there."
    )
    assert (t.room, t.target) == ("study", "desk")


def test_a_described_name_the_room_lacks_is_its_kind_with_the_description():
    # bungalow: "small table" names the living room's side table; the kitchen has a table
    bungalow = load_world(
        Path(__file__).resolve().parents[3] / "scenarios" / "homes" / "bungalow.yaml"
    )
    text = "the mug is on the small table in the kitchen"
    t = Translator(bungalow).translate(chunk_text(text, Names.from_world(bungalow)).chunks, text)
    assert (t.status, t.room, t.target) == (Status.RUNNING, "kitchen", "table")
    assert [(n.reference, n.direction) for n in t.nodes] == [("SIZE", "small")]
