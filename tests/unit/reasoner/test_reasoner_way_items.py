"""Furniture named on the way of a route is not what the object lies on, and a room walked
along before another is named is the way to it (``services/reasoner/translator.py``,
``services/reasoner/rooms.py``)."""

from pathlib import Path

from services.reasoner.translator import DEFAULT_TARGET
from shared.schema import Status
from shared.world import load_world
from tests.unit.reasoner.translating import translate

HOMES = Path(__file__).resolve().parents[3] / "scenarios" / "homes"


def test_only_an_item_passed_leaves_the_support_unnamed():
    t = translate("go into the living room past the bookcase and it is a bit further on the left")
    assert (t.status, t.room, t.target) == (Status.RUNNING, "living_room", DEFAULT_TARGET)


def test_an_item_on_the_robots_side_with_a_move_after_it_is_a_landmark():
    t = translate(
        "go into the living room, bookcase just on your right, walk three metres, "
        "the keys are on your left"
    )
    assert (t.room, t.target) == ("living_room", DEFAULT_TARGET)


def test_an_item_on_the_robots_side_with_no_move_after_it_holds_the_object():
    t = translate("go into the living room, the end table is on your right, the keys are on it")
    assert t.target in ("end table", "table")


def test_a_side_said_of_the_object_is_not_said_of_the_item():
    # the move comes before the item: the item is where the route ends
    t = translate("walk three metres into the living room, the keys are on the end table")
    assert t.target in ("end table", "table")


def test_a_room_walked_along_is_the_way_to_the_room_named_after_it():
    # a generated development home whose robot starts in the bedroom, off the hallway
    home = load_world(HOMES / "generated" / "home_1_17.yaml")
    text = (
        "out the door, turn left, down the hall nearly to the end, guest room door on "
        "your left. In, turn left, it's up in the corner"
    )
    t = translate(text, home)
    assert (t.room, t.target) == ("guest_room", DEFAULT_TARGET)


def test_a_room_gone_into_before_another_is_the_way_to_it():
    # the bungalow's rooms open into each other: living room, kitchen, guest room
    home = load_world(HOMES / "bungalow.yaml")
    text = (
        "turn right, the door ahead is the kitchen; go in, turn left, through the door in "
        "the far wall into the guest room, it's in the corner on your right"
    )
    assert translate(text, home).room == "guest_room"


def test_an_item_gone_round_is_passed_on_the_way():
    text = (
        "The mug is on the nightstand in the bedroom. Go around the couch and through the door"
        " in the corner. Nightstand's along the wall you just came through, to your left."
    )
    t = translate(text)
    assert t.status == Status.RUNNING and (t.room, t.target) == ("bedroom", "nightstand")
    assert "'Go around the couch': a landmark on the way, not in the bedroom" in t.notes
    # a turn around goes round no item, and an object "around the bed" lies by it
    assert translate("turn around, the mug is on the nightstand in the bedroom").room == "bedroom"
    t = translate("the mug is somewhere around the bed in the bedroom")
    assert t.status == Status.RUNNING and t.room == "bedroom"
    # "round" as a shape is no way round
    t = translate("go into the bedroom and go to the little table, the round one, the mug's on it")
    assert t.target == "little table"
