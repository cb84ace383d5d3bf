"""The goal room holds what the object is on; the object's support is not an item passed
on the way, and "on that" is the item named last; a name's word said as two is one word;
a description that says where, naming no room, means the robot's room."""

from __future__ import annotations

from pathlib import Path

import pytest

from services.parser.chunker import chunk_text
from services.parser.vocabulary import Names
from services.reasoner.home import Home
from services.reasoner.translator import Translation, Translator
from shared.schema import Status
from shared.world import load_world

HOMES = Path(__file__).resolve().parents[3] / "scenarios" / "homes"
FLAT = load_world(HOMES / "flat_hallway.yaml")  # starts in the hallway


def translate(text: str, world=FLAT) -> Translation:
    r = chunk_text(text, Names.from_world(world))
    assert r.ok, r.message
    return Translator(world).translate(r.chunks, text)


@pytest.mark.parametrize(
    ("text", "room", "target"),
    [
        # the kitchen is on the way: it has no sideboard, the dining room has
        (
            "go into the kitchen and through the wide opening to the dining room, "
            "the wallet is on the sideboard",
            "dining_room",
            "sideboard",
        ),
        # a room said only as a landmark of the support cannot hold it
        ("my mug is on the kitchen island, the end closest to the dining room", "kitchen", ""),
        # the island is passed on the way: the counter holds the mug
        (
            "go into the kitchen, walk past the island, the mug is on the counter",
            "kitchen",
            "counter",
        ),
    ],
)
def test_the_goal_room_holds_the_support(text, room, target):
    t = translate(text)
    assert t.status == Status.RUNNING, t.message
    assert t.room == room
    if target:
        assert t.target == target


def test_on_that_is_the_item_named_last():
    t = translate(
        "go in the dining room, the table is in the middle and the sideboard is by the wall, "
        "the wallet is on that"
    )
    assert (t.room, t.target) == ("dining_room", "sideboard")
    t = translate("go in the dining room, the wallet is on the sideboard")
    assert t.target == "sideboard"


def test_a_name_said_as_two_words_is_one():
    t = translate("the mug is on the work top in the kitchen")
    assert (t.room, t.target) == ("kitchen", "counter")  # the worktop is the counter


def test_a_place_said_without_a_room_is_where_the_robot_is():
    t = translate("it's just a few steps ahead of you, on your right")
    assert t.status == Status.RUNNING and t.room == "hallway"


def test_a_name_said_with_another_size_word_answers_as_the_world_files():
    # the kitchen's table is "small table" in its world file; "the little table" is it too
    home = Home(load_world(HOMES / "generated" / "home_1_12.yaml"))
    assert home.rooms_holding("little table") == set()
    assert home.rooms_answering("little table") == home.rooms_answering("tiny table") == {"kitchen"}
    assert home.rooms_answering("low table") == set()  # not a size word


BUNGALOW = load_world(HOMES / "bungalow.yaml")  # starts in the lounge, facing north


@pytest.mark.parametrize(
    "text",
    [
        # a room whose door is taken before another room is named is the way
        "the kitchen door is on your right. go in and over to the door in the far wall, "
        "that's the spare room. the book is on the table",
        "the doorway to the kitchen is on your right, the spare room is through there. "
        "the book is on the table",
        # a room crossed is the way
        "go into the kitchen and cross the kitchen to the far door. the spare room's through "
        "there. the book is on the table",
    ],
)
def test_a_room_whose_door_is_taken_or_that_is_crossed_is_the_way(text):
    assert translate(text, BUNGALOW).room == "guest_room"


@pytest.mark.parametrize(
    ("text", "room", "target"),
    [
        ("the door is in the same wall as the bookshelf. go through into the spare room. the "
         "desk is on your right and the book is on top.", "guest_room", "desk"),
        ("turn right, there's a doorway with the armchair beside it. go through into the "
         "kitchen and you'll see the table. the book is on the end closest to you",
         "kitchen", "table"),
    ],
)  # fmt: skip
def test_on_top_or_on_an_end_said_alone_is_the_item_named_before(text, room, target):
    t = translate(text, BUNGALOW)
    assert (t.status, t.room, t.target) == (Status.RUNNING, room, target)


def test_a_support_named_right_after_the_object_is_its_name_even_with_a_part_word():
    # "side" opens the name: not "on the side of" the coffee table passed before
    text = (
        "go into the living room, keeping the coffee table on your right. the book is on the "
        "side table by the armchair"
    )
    assert translate(text, BUNGALOW).target == "side table"


def test_a_landmark_by_the_door_gone_through_is_the_ways():
    # the armchair stands in the lounge, by the way out: not a relation of the kitchen's table
    text = (
        "the book's in the kitchen. turn right, there's a doorway with the armchair beside it. "
        "go through and the book is on the table"
    )
    t = translate(text, BUNGALOW)
    assert t.status == Status.RUNNING and t.room == "kitchen"
    assert not any(n.reference_object == "armchair" for n in t.nodes)
    assert any("a landmark on the way" in n for n in t.notes)


def test_on_it_is_the_item_said_to_be_there_not_one_named_after_it():
    text = (
        "go into the bedroom. the nightstand is there, beside the head of the bed. the book's on it"
    )
    t = translate(text, BUNGALOW)
    assert (t.room, t.target) == ("bedroom", "nightstand")


def test_a_kind_the_home_has_is_not_its_head_word():
    """A route that takes no door ends in the start room only if that room holds the
    support: the hallway's console table is a table, but no coffee table; the one room with
    a coffee table is meant."""
    t = translate(
        "go straight along for a few metres and keep going, the mug is on the coffee table"
    )
    assert t.status == Status.RUNNING, t.message
    assert t.room != "hallway" and t.target == "coffee table"
    assert t.room in Home(FLAT).rooms_answering("coffee table")


@pytest.mark.parametrize(
    "text",
    [
        "my mug is on the end table by the couch, at the end that's away from the kitchen",
        "the mug is on the end table, the end of the couch furthest from the kitchen",
    ],
)
def test_a_room_a_place_is_told_away_from_is_not_the_goal(text):
    t = translate(text)
    assert t.status == Status.RUNNING, t.message
    assert t.room == "living_room", t.message


def test_the_room_the_object_is_brought_from_is_the_goal():
    t = translate("could you bring my mug back from the living room? it's on the table")
    assert t.status == Status.RUNNING, t.message
    assert t.room == "living_room", t.message


@pytest.mark.parametrize(
    "text,told_from",
    [
        ("the end furthest from the kitchen", True),
        ("in the back corner if you're looking in from the kitchen", True),
        ("bring the mug back from the kitchen", False),
        ("could you fetch my glasses from the kitchen", False),
    ],
)
def test_a_room_after_from_is_the_goal_only_for_a_verb_of_fetching(text, told_from):
    from services.reasoner.rooms import _told_from
    from shared.schema import Chunk

    start = text.index("from the kitchen")
    chunk = Chunk(type="ORMTP", text="from the kitchen", start=start, end=len(text), norm="")
    assert _told_from(Home(FLAT), chunk, text) is told_from
