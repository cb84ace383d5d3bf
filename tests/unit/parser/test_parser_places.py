"""Where on its support the object lies, as the parser reads it: a part phrase after the
support is named ("the left end", "the cooker end", "the end away from the fridge", "up near
the pillows"), never a part of a room or of another item, nor the robot's own side."""

from __future__ import annotations

from pathlib import Path

import pytest

from services.parser.chunker import chunk_text
from services.parser.node import ParserNode
from services.parser.vocabulary import Names
from shared import keys
from shared.schema import Instruction
from shared.world import load_world
from shared.worlds import Worlds

# bungalow: a kitchen counter (worktop) with a fridge at one end and the cooker by the other;
# a bed, two nightstands and a dresser in the bedroom
BUNGALOW = load_world(Path(__file__).resolve().parents[3] / "scenarios" / "homes" / "bungalow.yaml")
NAMES = Names.from_world(BUNGALOW)


def cues(text: str) -> list[tuple[str, str, bool]]:
    return [(c.toward, c.anchor, c.away) for c in chunk_text(text, NAMES).place]


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("the keys are on the counter at the left-hand end", [("left", "", False)]),
        ("keys on the worktop, right end of it", [("right", "", False)]),
        ("the keys are on the counter, at the far end of it", [("far", "", False)]),
        ("the keys are on the counter, the end closest to you", [("near", "", False)]),
        ("the book is on the bed, up near the top end", [("back", "", False)]),
        ("the book is on the bed, near the pillows", [("back", "", False)]),
        ("the book is on the bed, at the foot of it", [("front", "", False)]),
        ("the keys are on the counter, down the cooker end", [("", "cooker", False)]),
        ("the keys are on the worktop, the end by the fridge", [("", "fridge", False)]),
        ("the keys are on the counter, the end away from the fridge", [("", "fridge", True)]),
        ("the keys are on the counter, the end furthest from the door", [("", "door", True)]),
        ("the keys are on the counter at the end nearest the back door", [("", "door", False)]),
        (
            "the keys are on the counter, on the end that's pushed against the wall",
            [("", "wall", False)],
        ),
        ("the mug is on the desk, at the end of it, over in the corner", [("", "corner", False)]),
        ("the keys are on the counter, not the end by the fridge", [("", "fridge", True)]),
        ("the book is on the bed, not the left side, the right side", [("right", "", False)] * 2),
        ("the book is on the bed, up the pillow end", [("back", "", False)]),
        # a contrast denies the cue after it, as "not" does
        (
            "the book is on the bed, near the pillows rather than down at the foot",
            [("back", "", False)] * 2,
        ),
        ("the book is on the bed, at the head instead of the foot", [("back", "", False)]),
        # a bare far, no "from": a cue of its own, not the end away from the room's corner
        (
            "the book is on the bed, at the foot end of it, far corner",
            [("front", "", False), ("far", "", False)],
        ),
        ("the keys are on the counter, the end farthest from the door", [("", "door", True)]),
    ],
)
def test_a_part_of_the_support_is_read_as_a_cue(text, expected):
    assert cues(text) == expected


@pytest.mark.parametrize(
    "text",
    [
        "the keys are on the counter",  # no part named
        "the glasses are on the nightstand on the left side of the bed",  # a part of another item
        "the keys are on the counter at the far end of the kitchen",  # a part of a room
        "the keys are on the counter at the far end of the room",
        "the mug is on the desk in the far corner",  # where the desk stands
        "the keys are on the counter on your left side",  # the robot's side
        "at the far end, the keys are on the counter",  # said before the support
    ],
)
def test_no_cue_where_the_part_is_not_the_supports(text):
    assert cues(text) == []


def test_the_cues_reach_the_chain_through_the_parser_node():
    node = ParserNode(Worlds.of(BUNGALOW), default_scenario="keys")
    out = node.on_instruction(
        Instruction(robot="r", trial="t1", text="the keys are on the worktop, the cooker end")
    )
    tree = dict(out)[keys.CHUNKS]
    assert [c.anchor for c in tree.place] == ["cooker"]


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        # an end of another item, and a bare end said next goes on naming it
        ("the remote is on the side table at the end of the sofa nearest the kitchen",
         [("", "kitchen", False, "sofa")]),
        ("the remote is on the little table at the end of the couch, the end by the door",
         [("", "door", False, "couch")]),
        ("it's on the side table at the end of the couch, not the end by the bookcase",
         [("", "bookcase", True, "couch")]),
        # where the couch stands is not which end: "in the lounge"
        ("it's on the side table at the end of the couch in the lounge", []),
    ],
)  # fmt: skip
def test_an_end_of_another_item_is_read_as_that_items(text, expected):
    got = [(c.toward, c.anchor, c.away, c.item) for c in chunk_text(text, NAMES).place]
    assert got == expected


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        # which item: a door (or a room's door) it stands by, right after its name
        ("the glasses are on the bedside table nearest the spare room door",
         [("guest_room", False)]),
        ("the glasses are on the nightstand closest to the door", [("door", False)]),
        ("the glasses are in the bedroom on the nightstand. It's the one right by the door",
         [("door", False)]),
        ("they're on the bedside table nearest the door in from the spare room",
         [("guest_room", False)]),
        ("on the nightstand, not the one next to the door, the other one", [("door", True)]),
        ("it's on the nightstand farthest from the door", [("door", True)]),
        # by the bed's side nearest the door: by the door too
        ("it's on the bedside table on the side of the bed nearest the spare room door",
         [("guest_room", False)]),
    ],
)  # fmt: skip
def test_a_door_the_item_stands_by_tells_which_item(text, expected):
    got = [(c.anchor, c.away) for c in chunk_text(text, NAMES).place if c.part == "item"]
    assert got == expected


@pytest.mark.parametrize(
    "text",
    [
        "the keys are on the worktop, at the end nearest the door",  # where on it
        "the glasses are on the nightstand by the bed",  # another item: a relation
        "the glasses are on the nightstand in the bedroom",  # where it stands
        "the glasses are on the nightstand closest to you",
    ],
)
def test_no_item_cue_without_a_door_right_after_the_items_name(text):
    assert [c for c in chunk_text(text, NAMES).place if c.part == "item"] == []


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        # as one sits on it, its right is what facing it is its left
        ("the remote is on the side table at the right-hand end of the couch, as you sit on it",
         [("left", "couch")]),
        ("the remote is on the side table at the right-hand end of the couch",
         [("right", "couch")]),
        # "its" of a subject that is not the support's: the item named before
        ("there's the couch; the little table's at its left-hand end", [("left", "couch")]),
        ("the keys are on the worktop, at its left-hand end", [("left", "")]),
    ],
)  # fmt: skip
def test_sides_said_sitting_on_it_and_its_end_of_another_item(text, expected):
    assert [(c.toward, c.item) for c in chunk_text(text, NAMES).place] == expected


def test_a_corner_said_right_after_a_cue_is_the_supports_own():
    """ "the foot end, far corner": the corner goes on with the cue before it; a corner said
    alone is where the support stands ("the desk in the corner")."""
    parts = [
        (c.toward, c.part)
        for c in chunk_text("the book is on the bed, foot end, far corner", NAMES).place
    ]
    assert parts == [("front", "end"), ("far", "corner")]
    assert chunk_text("the book is on the bed in the far corner", NAMES).place == []
