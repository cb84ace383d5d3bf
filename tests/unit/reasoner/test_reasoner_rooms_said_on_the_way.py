"""Rooms a route names on its way to the goal room: a room waved off when it is named, a
room a door just taken leads into ("go in the door on your left, that's the kitchen"), a
room gone into before another is named, and an item of the way said on the robot's side.
In two hand-written homes: the flat's east-west hallway, and the bungalow, with no hallway
(the robot in the living room facing north; the kitchen, then the spare room, lie through
doors)."""

from __future__ import annotations

from pathlib import Path

import pytest

from shared.world import load_world
from tests.unit.reasoner.translating import translate

HOMES = Path(__file__).resolve().parents[3] / "scenarios" / "homes"
BUNGALOW = load_world(HOMES / "bungalow.yaml")
FLAT = load_world(HOMES / "flat_hallway.yaml")  # the robot in its east-west hallway


@pytest.mark.parametrize(
    "dismissal", ["skip that one", "not that one", "leave it", "so ignore that one"]
)
def test_a_room_waved_off_when_named_is_not_the_goal(dismissal):
    text = (
        f"the first door on your left is the study, {dismissal}, the next one along on the"
        " left is the living room; the keys are on the table"
    )
    assert translate(text, FLAT).room == "living_room"


@pytest.mark.parametrize(
    ("world", "text", "room"),
    [
        pytest.param(
            FLAT,
            "go down the hall and take the second door on your left. Not the first one,"
            " that's the study. The keys are on the table",
            "living_room",
            id="the room a door turned down leads to is not the goal",
        ),
        pytest.param(
            FLAT,
            "the first door on your left is the study, the keys are on the desk",
            "study",
            id="a room named and not waved off stays the goal",
        ),
        pytest.param(
            BUNGALOW,
            "go in the door on your left, that's the kitchen. Then through the door at the"
            " back into the spare room, the glasses are just on your right",
            "guest_room",
            id="a room a door just taken leads into is the way to one gone into after it",
        ),
        pytest.param(
            BUNGALOW,
            "go through the door into the kitchen. The spare room's the door across, a bit"
            " to your right. In you go, and the glasses are on your left",
            "guest_room",
            id="a room gone into before another is named is the way",
        ),
        pytest.param(
            BUNGALOW,
            "go into the kitchen, the glasses are on the counter by the spare room door",
            "kitchen",
            id="a room gone into stays the goal when the next room only tells a place",
        ),
    ],
)
def test_the_goal_room_among_the_rooms_a_route_names(world, text, room):
    assert translate(text, world).room == room


@pytest.mark.parametrize("side", ["off to your left", "just to your left", "over on your left"])
def test_an_item_on_the_robots_side_with_a_move_after_it_is_a_landmark_of_the_way(side):
    # a side said after a lead ("off to your left") is a side said alone, as "on your left"
    # is: the couch, with a move after it, is the living room's, not the bedroom's support
    text = f"with the couch {side}, go through the door ahead into the bedroom; it's on your right"
    t = translate(text, BUNGALOW)
    assert t.status == "running" and t.room == "bedroom", t.message
    assert t.target != "couch"
