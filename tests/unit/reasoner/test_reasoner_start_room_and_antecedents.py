"""A route that takes no door ends in the room it starts in; "on it" and "on its end" refer
to the item the route stopped at or described, not to a relation's reference; the size said
of the support stays with it when the object is said to be on it; "go in a step" is the
entering itself."""

from __future__ import annotations

from pathlib import Path

import pytest

from services.parser.chunker import chunk_text
from services.parser.vocabulary import Names
from services.reasoner.translator import Translator
from shared.world import World, load_world

HOMES = Path(__file__).resolve().parents[3] / "scenarios" / "homes"
# flat_hallway: an east-west hallway, a console table at its east end; the robot at its west
# end facing east, doors on both sides
FLAT = load_world(HOMES / "flat_hallway.yaml")
PAPER = load_world()
BUNGALOW = load_world(HOMES / "bungalow.yaml")  # the robot starts in the living room


def _translate(world: World, text: str):
    return Translator(world).translate(chunk_text(text, Names.from_world(world)).chunks, text)


@pytest.mark.parametrize(
    "text",
    [
        "go straight down the hall to the end, past all the doors, the keys are on the "
        "little table there",
        "just go all the way down the hall, the keys are on the table at the end",
    ],
)
def test_a_route_that_takes_no_door_ends_in_the_start_room(text):
    assert _translate(FLAT, text).room == "hallway"


@pytest.mark.parametrize(
    "text",
    [
        "turn around so you're facing the other way and go straight to the wall, the keys "
        "are a bit to your left",
        "Right, turn yourself all the way round. Go straight across to the far wall and the "
        "keys are just to your left there.",
    ],
)
def test_a_route_in_the_start_room_is_walked_there(text):
    """A route through no door, in the room the robot starts in: its moves are moves in
    that room (a turn around, then a walk to the wall); "Right," opening it is no side."""
    t = _translate(BUNGALOW, text)
    assert t.room == "living_room"
    moves = [(n.direction, n.until) for n in t.nodes if n.reference == "NONE"]
    assert moves == [("around", ""), ("front", "wall")]
    assert [(n.reference, n.direction) for n in t.nodes if n.reference == "ROBOT"] == [
        ("ROBOT", "left")
    ]


def test_a_door_taken_still_leads_out_of_the_start_room():
    text = "go down the hall and take the last door on your left, the keys are on the table"
    assert _translate(FLAT, text).room == "living_room"


def test_on_it_is_the_item_stopped_at_not_the_relations_reference():
    text = (
        "go into the bedroom, walk toward the dresser, stop at the small table before the "
        "dresser; the monitor's on it"
    )
    t = _translate(PAPER, text)
    assert t.target == "small table"


def test_on_its_end_is_the_item_described():
    text = (
        "go into the bedroom, you'll pass a bookcase on your left. The desk is against the "
        "far wall; the monitor is on its right-hand end."
    )
    assert _translate(PAPER, text).target == "desk"


def test_a_size_said_of_the_support_is_kept():
    t = _translate(PAPER, "the fork's in the living room on the table there, the tall skinny one")
    assert [n.direction for n in t.nodes if n.reference == "SIZE"] == ["narrow"]


def test_going_in_a_step_is_the_entering_itself():
    t = _translate(PAPER, "go into the bedroom, go in a step and turn left, the mug is ahead")
    assert not [n for n in t.nodes if n.reference == "NONE" and n.direction == "front"]


def test_an_item_said_to_be_passed_is_the_way_wherever_it_is_said():
    t = _translate(
        PAPER,
        "go through the door into the living room, you're passing the end of the bed on "
        "your left, the fork is on the end table",
    )
    assert t.room == "living_room" and not any(n.reference_object == "bed" for n in t.nodes)


def test_the_support_restated_in_other_words_of_its_kind_is_no_reference():
    t = _translate(
        PAPER, "the mug is in the bedroom on the nightstand, the little table by the bed"
    )
    assert not any(n.reference_object == "little table" for n in t.nodes)


def test_the_side_a_walk_keeps_an_item_on_tells_where_it_leads():
    t = _translate(
        PAPER,
        "go into the bedroom, keep the bed on your right and go past it to the back wall, "
        "the mug is on the nightstand there",
    )
    kept = [n for n in t.nodes if n.reference_object == "bed"]
    assert [(n.direction, n.frame) for n in kept] == [("left", "relative")]


def test_a_notes_item_named_at_a_sentences_start_is_what_on_it_means():
    t = _translate(
        PAPER, "Go into the bedroom, past the foot of the bed. Nightstand in the corner, mug on it."
    )
    assert t.target == "nightstand"


def test_items_you_will_have_on_one_side_say_nothing_of_the_object():
    t = _translate(
        PAPER,
        "go into the bedroom, you'll have the desk and the chair on your right, and the mug "
        "is on the nightstand",
    )
    assert t.target == "nightstand" and not [n for n in t.nodes if n.reference != "NONE"]


def test_an_item_passed_on_the_way_is_not_the_support_when_another_is_named():
    t = _translate(
        PAPER,
        "go into the bedroom, ahead past the desk chair, then to the far corner - nightstand there",
    )
    assert t.target == "nightstand"


def test_keep_it_on_your_right_keeps_the_item_named_before():
    t = _translate(
        PAPER,
        "go into the bedroom, go past the bed (keep it on ur R) to the far corner, the mug is "
        "on the nightstand",
    )
    assert [(n.direction, n.reference_object) for n in t.nodes if n.frame == "relative"] == [
        ("left", "bed")
    ]


def test_a_route_that_leaves_the_start_room_does_not_end_there():
    flat = load_world(HOMES / "l_shaped_flat.yaml")  # the robot starts in the bedroom
    text = "Come out of the bedroom and turn left. Head for the end wall; the purse is on the table"
    assert _translate(flat, text).room != "bedroom"
