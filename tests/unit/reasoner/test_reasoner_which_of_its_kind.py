"""Which item of its kind the target is: by a side said of it ("the left nightstand", "the
far one"), and by its very kind when another item only answers to the name ("the side
table", where an end table is also called one)."""

from __future__ import annotations

import math

from services.experiment.grounding_eval import percepts_of
from services.reasoner.among import among_degree
from services.reasoner.grounding import ground
from shared.schema import Pose, RdtNode
from tests.factories import furniture
from tests.unit.reasoner.translating import PAPER_HOME, translate

BEDROOM = percepts_of(PAPER_HOME, "bedroom")
ROOM = PAPER_HOME.room("bedroom").bounds
DOOR = Pose(x_m=4.1, y_m=6.0, yaw_rad=math.pi)  # in the bedroom door, facing west


def among(t):
    return [(n.direction, n.target) for n in t.nodes if n.reference == "AMONG"]


def test_a_side_said_of_the_support_tells_which_of_its_kind():
    assert among(translate("the mug is on the left nightstand in the bedroom")) == [
        ("left", "nightstand")
    ]
    t = translate("the mug is in the bedroom, on the left-hand one of the two bedside tables")
    assert among(t) == [("left", "nightstand")]
    assert among(translate("the mug is in the bedroom on the far nightstand")) == [
        ("back", "nightstand")
    ]


def test_a_part_of_the_support_says_where_the_object_lies_not_which_item():
    for text in (
        "the mug is on the left end of the dresser in the bedroom",
        "the mug is in the bedroom on the far side of the bed",
        "the mug is at the back of the dresser in the bedroom",
        "the mug is on the nightstand in the bedroom",
        "the mug is in the living room, on the end of the table nearest you",
        "walk into the bedroom, straight ahead and slightly left, to the nightstand",
    ):
        assert among(translate(text)) == [], text


def first(direction: str) -> str:
    node = RdtNode(reference="AMONG", direction=direction, target="nightstand")
    g = ground("nightstand", [node], BEDROOM, DOOR, ROOM)
    return g.ranked("intrinsic")[0].id


def test_the_left_one_seen_from_the_door():
    # facing west from the door, the south nightstand is on the left
    assert first("left") == "nightstand_south"
    assert first("right") == "nightstand_north"


def test_one_item_seen_is_judged_by_where_it_stands_in_the_room():
    south = next(f for f in BEDROOM if f.id == "nightstand_south")
    north = next(f for f in BEDROOM if f.id == "nightstand_north")
    both = [south, north]
    assert among_degree(south, "left", both, DOOR, ROOM) == 1.0
    assert among_degree(north, "left", both, DOOR, ROOM) == 0.0
    # alone, the north one (right of the door's view) is not taken for the left one
    assert (
        among_degree(north, "left", [north], DOOR, ROOM)
        < 0.5
        < among_degree(south, "left", [south], DOOR, ROOM)
    )


def test_the_item_of_the_very_kind_said_comes_before_one_also_called_so():
    names = ["side table", "small table", "table"]
    end = furniture("end table", id="end_table", names=["end table", *names], x_m=1.0, y_m=1.0)
    side = furniture("side table", id="side_table", names=names, x_m=3.0, y_m=1.0)
    entry = Pose(x_m=2.0, y_m=0.0, yaw_rad=math.pi / 2)  # both equally far, either side
    room = PAPER_HOME.room("living_room").bounds
    for seen in ([end, side], [side, end]):
        g = ground("side table", [], seen, entry, room)
        assert g.ranked("intrinsic")[0].id == "side_table"
    g = ground("end table", [], [end, side], entry, room)
    assert g.ranked("intrinsic")[0].id == "end_table"  # only one answers to "end table"


def denied(t):
    return [(n.direction, n.reference_object) for n in t.nodes if n.negated]


def test_the_one_denied_is_away_from_the_item_said():
    t = translate("the mug is on the table in the living room, not the one by the couch")
    assert denied(t) == [("side", "couch")]
    assert "'not the one by the couch' is negated: read as away from it" in t.notes
    # the support's kind said again is not the item denied: the couch is
    t = translate("the mug is on a table in the living room. Not the table next to the couch.")
    assert denied(t) == [("side", "couch")]
