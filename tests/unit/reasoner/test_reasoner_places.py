"""Where on a candidate's top the place cues put the object: ends and sides as one faces the
item's front, a bed's head and foot, near and far from the robot, and the part nearest (or
away from) an anchor: another item, a door, a room's corner, its walls."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from services.experiment.grounding_eval import percepts_of
from services.reasoner.grounding import ground
from services.reasoner.places import candidate_places, item_anchors, named_ends, place_point
from shared.geometry import Box
from shared.schema import PlaceCue, Pose
from shared.world import load_world
from tests.factories import furniture

BUNGALOW = load_world(Path(__file__).resolve().parents[3] / "scenarios" / "homes" / "bungalow.yaml")


ITEMS = [p for room in BUNGALOW.rooms for p in percepts_of(BUNGALOW, room.id)]
BY_ID = {f.id: f for f in ITEMS}
COUNTER = BY_ID["counter"]  # along the kitchen's east wall (x 8.7), y 0.2 .. 3.0, facing west
BED = BY_ID["bed"]  # head against the west wall, foot (its front) east, y 5.7 .. 7.3
IN_KITCHEN = Pose(x_m=6.5, y_m=1.6, yaw_rad=0.0)
IN_BEDROOM = Pose(x_m=3.0, y_m=6.0, yaw_rad=math.pi)


def point(cues, f, view=IN_KITCHEN, room="kitchen"):
    return place_point(cues, f, ITEMS, view, BUNGALOW, room)


def cue(toward="", anchor="", away=False, part="end"):
    return PlaceCue(toward=toward, anchor=anchor, away=away, part=part)


@pytest.mark.parametrize(
    ("c", "south"),
    [
        # facing the counter's front (from the west, looking east), left is north
        (cue("left"), False),
        (cue("right"), True),
        (cue(anchor="stove"), True),  # the cooker stands at the kitchen's south wall
        (cue(anchor="fridge"), False),  # the fridge at its north end
        (cue(anchor="fridge", away=True), True),
        (cue(anchor="guest_room"), False),  # the door to the guest room is in the north wall
    ],
)
def test_an_end_of_a_long_top(c, south):
    x, y = point([c], COUNTER)
    assert abs(x - 8.7) < 0.05  # on its long axis
    assert (y < 1.6) == south and abs(y - 1.6) > 0.9


def test_near_and_far_are_from_where_the_robot_is():
    from_north = Pose(x_m=7.5, y_m=3.8, yaw_rad=-math.pi / 2)
    assert point([cue("near")], COUNTER, from_north)[1] > 2.5
    assert point([cue("far")], COUNTER, from_north)[1] < 0.7


def test_a_beds_head_and_foot_and_its_sides_as_one_faces_its_foot():
    bx, by = BED.center_x_m, BED.center_y_m
    head = point([cue("back")], BED, IN_BEDROOM, "bedroom")
    foot = point([cue("front")], BED, IN_BEDROOM, "bedroom")
    assert head[0] < bx - 0.5 and foot[0] > bx + 0.5
    # standing at its foot (east) facing west, one's left is south
    left = point([cue("left", part="side")], BED, IN_BEDROOM, "bedroom")
    assert left[1] < by - 0.4
    # "up near the top end, on the left side": both axes
    both = point([cue("back"), cue("left", part="side")], BED, IN_BEDROOM, "bedroom")
    assert both[0] < bx - 0.5 and both[1] < by - 0.4


def test_a_side_is_as_one_faces_the_front_and_a_squarish_top_has_no_end_by_an_anchor():
    # "near the foot of it, on the side away from the dresser" (north of the bed)
    x, y = point(
        [cue("front"), cue(anchor="dresser", away=True, part="side")], BED, IN_BEDROOM, "bedroom"
    )
    assert x > BED.center_x_m + 0.5 and y < BED.center_y_m - 0.4
    side_table = BY_ID["side_table"]  # 0.5 m square
    assert point([cue(anchor="door")], side_table, IN_BEDROOM, "living_room") is None
    assert point([cue("left")], side_table, IN_BEDROOM, "living_room") is not None


def test_a_later_cue_on_the_same_axis_replaces_an_earlier_one():
    x, y = point([cue("left"), cue("right")], COUNTER)
    assert y < 1.6 - 0.9


def test_a_corner_after_an_end_is_that_ends_corner():
    """ "the foot end, far corner": the far corner at the foot, not the far corner at the
    head that the corner alone would pick."""
    foot = point([cue("front")], BED, IN_BEDROOM, "bedroom")
    corner = point([cue("front"), cue("far", part="corner")], BED, IN_BEDROOM, "bedroom")
    alone = point([cue("far", part="corner")], BED, IN_BEDROOM, "bedroom")
    assert corner[0] == pytest.approx(foot[0]) and corner[1] > BED.center_y_m
    assert alone[0] < BED.center_x_m  # alone: the corner farthest from the robot, at the head


def test_corner_and_wall_anchors():
    desk = BY_ID["desk"]  # guest room, against its north wall (y 8.5), x 5.85 .. 7.15
    x, y = point(
        [cue(anchor="wall", part="edge")], desk, Pose(x_m=6.5, y_m=6.0, yaw_rad=0), "guest_room"
    )
    assert y > 8.35
    x, _ = point([cue(anchor="corner")], desk, Pose(x_m=6.5, y_m=6.0, yaw_rad=0), "guest_room")
    assert x < 6.0  # the guest room's west wall (x 4.0) is nearer than its east wall


def test_no_point_without_a_cue_the_home_can_place():
    assert point([cue(anchor="piano")], COUNTER) is None
    assert point([], COUNTER) is None
    places = candidate_places([cue("left")], {"counter"}, ITEMS, IN_KITCHEN, BUNGALOW, "kitchen")
    assert set(places) == {"counter"}


def test_the_end_of_another_item_tells_which_candidate():
    # a couch facing north with a side table at each end; "the table at the left end of the
    # couch as you face it" is the east one (one faces the couch looking south)
    couch = furniture("couch", id="couch", x_m=3.0, y_m=1.0, size_x_m=2.0, size_y_m=0.9,
                      front_yaw_rad=math.pi / 2)  # fmt: skip
    west = furniture("side table", id="west", x_m=1.7, y_m=1.0, size_x_m=0.5, size_y_m=0.5)
    east = furniture("side table", id="east", x_m=4.3, y_m=1.0, size_x_m=0.5, size_y_m=0.5)
    items, view = [couch, west, east], Pose(x_m=3.0, y_m=3.5, yaw_rad=-math.pi / 2)
    ends = named_ends([PlaceCue(toward="left", item="couch")], items, view, BUNGALOW, "living_room")
    assert len(ends) == 1 and ends[0].point[0] > 3.5
    g = ground("side table", [], items, view, Box(0.0, 0.0, 6.0, 4.0), ends=ends)
    assert [c.id for c in g.ranked("intrinsic")] == ["east", "west"]
    # an unseen place by that end promises more than one by the other
    probes = np.array([[4.4, 1.0], [1.6, 1.0]])
    low = ground("side table", [], [couch], view, Box(0.0, 0.0, 6.0, 4.0), probes=probes, ends=ends)
    assert low.probe_scores[0] > 2 * low.probe_scores[1]


def test_a_door_the_item_stands_by_tells_which_item():
    # the bedroom's doors: to the lounge at (3.25, 4.5), to the guest room at (4.0, 7.45);
    # its nightstands at (0.225, 5.45) (south) and (0.225, 7.55) (north)
    stands = [BY_ID["nightstand_south"], BY_ID["nightstand_north"]]
    room = BUNGALOW.room("bedroom").bounds

    def ranked(anchor: str, away: bool = False) -> list[str]:
        cue = PlaceCue(toward="", anchor=anchor, away=away, part="item")
        anchors = item_anchors([cue], BUNGALOW, "bedroom")
        g = ground("nightstand", [], stands, IN_BEDROOM, room, ends=anchors)
        return [c.id for c in g.ranked("intrinsic")]

    assert ranked("living_room") == ["nightstand_south", "nightstand_north"]
    assert ranked("guest_room") == ["nightstand_north", "nightstand_south"]
    assert ranked("living_room", away=True) == ["nightstand_north", "nightstand_south"]
    # "the door": the nearer of the room's doors; "the kitchen door" the bedroom has not:
    # the kitchen's middle
    assert len(item_anchors([PlaceCue(toward="", anchor="door", part="item")], BUNGALOW,
                            "bedroom")) == 2  # fmt: skip
    (kitchen,) = item_anchors([PlaceCue(toward="", anchor="kitchen", part="item")], BUNGALOW,
                              "bedroom")  # fmt: skip
    assert kitchen.point == BUNGALOW.room("kitchen").bounds.center
    # an item cue is no place on the top
    assert point([PlaceCue(toward="", anchor="door", part="item")], COUNTER) is None
