"""Rooms a route names on its way to the goal room, in a home with no hallway (the bungalow:
the robot in the living room facing north; the kitchen, then the spare room, lie through
doors): a room waved off when it is named, a room a door just taken leads into ("go in the
door on your left, that's the kitchen"), a room gone into before another is named, and an
item of the way said on the robot's side."""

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


def test_a_room_a_door_turned_down_leads_to_is_not_the_goal():
    text = (
        "go down the hall and take the second door on your left. Not the first one, that's"
        " the study. The keys are on the table"
    )
    assert translate(text, FLAT).room == "living_room"


def test_a_room_named_and_not_waved_off_stays_the_goal():
    text = "the first door on your left is the study, the keys are on the desk"
    assert translate(text, FLAT).room == "study"


def test_a_room_a_door_just_taken_leads_into_is_the_way_to_a_room_gone_into_after_it():
    text = (
        "go in the door on your left, that's the kitchen. Then through the door at the back"
        " into the spare room, the glasses are just on your right"
    )
    assert translate(text, BUNGALOW).room == "guest_room"


def test_a_room_gone_into_before_another_is_named_is_the_way():
    text = (
        "go through the door into the kitchen. The spare room's the door across, a bit to"
        " your right. In you go, and the glasses are on your left"
    )
    assert translate(text, BUNGALOW).room == "guest_room"


def test_a_room_gone_into_stays_the_goal_when_the_next_room_only_tells_a_place():
    text = "go into the kitchen, the glasses are on the counter by the spare room door"
    assert translate(text, BUNGALOW).room == "kitchen"


@pytest.mark.parametrize("side", ["off to your left", "just to your left", "over on your left"])
def test_an_item_on_the_robots_side_with_a_move_after_it_is_a_landmark_of_the_way(side):
    # a side said after a lead ("off to your left") is a side said alone, as "on your left"
    # is: the couch, with a move after it, is the living room's, not the bedroom's support
    text = f"with the couch {side}, go through the door ahead into the bedroom; it's on your right"
    t = translate(text, BUNGALOW)
    assert t.status == "running" and t.room == "bedroom", t.message
    assert t.target != "couch"
