"""Routes along a hallway, as people give them in any home: the last door on a side, the
door at the end of the hall, a count in figures ("2nd"), a door passed on the way, a hall
walked down from whatever angle the robot stood at, and an item's room said in its name
("the guest nightstand")."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest

from services.parser.chunker import chunk_text
from services.parser.vocabulary import Names
from services.reasoner.home import Home
from services.reasoner.translator import Translator, preorder
from services.reasoner.walker import walk_route
from shared.world import World, load_world

HOMES = Path(__file__).resolve().parents[3] / "scenarios" / "homes"
# flat_hallway: an east-west hallway; the robot at its west end facing east. Doors on the
# north (left) side: study, then living room; on the south (right): kitchen, then dining.
FLAT = load_world(HOMES / "flat_hallway.yaml")


def _room(world: World, text: str) -> str:
    return Translator(world).translate(chunk_text(text, Names.from_world(world)).chunks, text).room


def _facing(world: World, yaw_rad: float) -> World:
    return dataclasses.replace(world, robot=dataclasses.replace(world.robot, start_yaw_rad=yaw_rad))


@pytest.mark.parametrize(
    ("text", "room"),
    [
        ("take the door on your left, the keys are on the desk", "study"),
        ("take the last door on your left, the keys are on the table", "living_room"),
        ("the last door on the right, it's on the table", "dining_room"),
        ("go down the hall, 2nd door on your left, it's on the table", "living_room"),
        ("go down the hall, first door on your right, it's on the counter", "kitchen"),
    ],
)
def test_doors_counted_from_the_nearest_or_the_last(text, room):
    assert _room(FLAT, text) == room


@pytest.mark.parametrize(
    "text",
    [
        "go all the way down the hall, then the door on your right, it's on the table",
        "walk to the end of the hallway and take the door on the right, it's on the table",
        "down the hall to the end, right door, it's on the table",
    ],
)
def test_a_door_taken_at_the_end_of_the_hall_is_the_farthest_on_its_side(text):
    assert _room(FLAT, text) == "dining_room"


def test_a_walk_to_the_end_after_the_door_is_a_walk_inside():
    text = "go in the door on your right and all the way to the back, it's on the counter"
    assert _room(FLAT, text) == "kitchen"


def test_a_door_passed_on_the_way_is_not_counted_again():
    text = "go down the hall past the kitchen door and take the door on your right"
    assert _room(FLAT, text) == "dining_room"
    assert _room(FLAT, "go past the study and take the next door on the left") == "living_room"


def test_right_before_a_way_to_the_end_only_intensifies():
    text = "go past the kitchen door, right to the far end, then the door on your left"
    assert _room(FLAT, text) == "living_room"


@pytest.mark.parametrize("yaw_rad", [-2.3, 2.3, -1.2, 1.2, 0.0])
def test_down_the_hall_is_along_it_from_any_heading(yaw_rad):
    # from the west end, facing any way but west, "down the hall" is east
    world = _facing(FLAT, yaw_rad)
    assert _room(world, "go down the hall, the last door on the left, it's on the table") == (
        "living_room"
    )
    assert _room(world, "go down the hallway, first door on the right, it's on the counter") == (
        "kitchen"
    )


def test_an_item_named_for_its_room():
    bungalow = load_world(HOMES / "bungalow.yaml")  # nightstands in the bedroom and guest room
    assert _room(bungalow, "the pills are on the guest nightstand") == "guest_room"
    assert _room(bungalow, "the pills are on the spare nightstand") == "guest_room"


def test_a_room_gone_into_before_another_is_the_way():
    # bungalow: nightstands in the bedroom and the guest room, joined by a connecting door
    bungalow = load_world(HOMES / "bungalow.yaml")
    routed = (
        "go into the bedroom, then take the door into the spare room, the pills are on the "
        "nightstand"
    )
    assert _room(bungalow, routed) == "guest_room"
    assert _room(bungalow, "go into the bedroom, the pills are on the nightstand") == "bedroom"


# home_1_11 (generated): the robot stands in the hallway with the study's door to its left
# and the bedroom's to its right, in the walls it would face after turning
HOME_1_11 = load_world(HOMES / "generated" / "home_1_11.yaml")


@pytest.mark.parametrize(
    ("text", "room"),
    [
        ("turn to your left. keep walking forward and it's on your right", "study"),
        ("turn right, go straight ahead, then turn left and it's on the table", "bedroom"),
    ],
)
def test_a_walk_straight_on_after_a_turn_goes_through_the_door_it_meets(text, room):
    assert _room(HOME_1_11, text) == room


def test_a_walk_that_meets_no_door_stays_in_the_room():
    # turned round, the robot faces the hall's west end wall: no door in the way
    text = "turn around and keep walking forward, it's on the table on your left"
    seq = preorder(chunk_text(text, Names.from_world(HOME_1_11)).chunks)
    assert walk_route(Home(HOME_1_11), seq) == ("", "")


@pytest.mark.parametrize(
    ("text", "room"),
    [
        # the study door is 2.5 m along, the living room's 4.7 m: "about five metres" has
        # just passed the second, which people still mean
        (
            "walk about five metres down the hall. The door on your left, it's on the table",
            "living_room",
        ),
        ("walk three metres down the hall. Then the door on your left, it's on the desk", "study"),
        ("go six metres along the hall. Door on your right, it's on the table", "dining_room"),
    ],
)
def test_a_door_counted_after_a_measured_walk_is_counted_from_where_it_ends(text, room):
    assert _room(FLAT, text) == room
