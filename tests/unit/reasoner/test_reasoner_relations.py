"""relations.py: the degree of each relation for one perceived item."""

import math

import numpy as np
import pytest

from services.reasoner.relations import (
    ROBOT_NEAR_M,
    UNSEEN_REFERENCE,
    Probes,
    box_gap,
    end_degree,
    furniture_degree,
    hof_degree,
    nearness,
    node_viewer,
    region_degree,
    robot_degree,
    room_degree,
    viewed_end_yaw,
)
from shared.geometry import Box
from shared.schema import Pose
from tests.factories import furniture, rdt_node

# a couch facing north (its seat toward y+), seen by a robot entering from the south
COUCH = furniture("couch", x_m=3.0, y_m=2.0, size_x_m=2.0, size_y_m=0.9, front_yaw_rad=math.pi / 2)
BED = furniture("bed", x_m=3.0, y_m=5.0, size_x_m=1.6, size_y_m=2.0, front_yaw_rad=math.pi / 2)
ENTRY = Pose(x_m=3.0, y_m=0.0, yaw_rad=math.pi / 2)
ROOM = Box(0.0, 0.0, 6.0, 7.0)


def table(x, y, name="t"):
    return furniture("table", id=name, x_m=x, y_m=y, size_x_m=0.5, size_y_m=0.5)


def degree(item, direction, frame, ref="couch", memory=(COUCH, BED), viewer=ENTRY, **fields):
    node = rdt_node("FURNITURE", direction, reference_object=ref, **fields)
    return furniture_degree(item, node, {f.id: f for f in memory}, frame, viewer)


NORTH, SOUTH = table(3.0, 2.9), table(3.0, 1.1)  # just past the couch's seat / its back
WEST, EAST = table(1.5, 2.0), table(4.5, 2.0)


def test_behind_the_couch_in_both_frames():
    # intrinsic: behind = away from its seat (south); relative: the far side from the robot
    assert degree(SOUTH, "back", "intrinsic")[0] > 0.6 > 0.1 > degree(NORTH, "back", "intrinsic")[0]
    assert degree(NORTH, "back", "relative")[0] > 0.6 > 0.1 > degree(SOUTH, "back", "relative")[0]
    deg, why = degree(NORTH, "back", "relative")
    assert why == "back of couch, relative frame"


def test_left_and_right_flip_between_the_frames():
    # sitting on the couch (facing north) its left is west; the robot at the entry faces
    # its back, so its left is west too: the frames agree
    assert degree(WEST, "left", "intrinsic")[0] > 0.6 and degree(WEST, "left", "relative")[0] > 0.6
    north_viewer = Pose(x_m=3.0, y_m=4.0, yaw_rad=-math.pi / 2)  # facing its seat
    assert degree(EAST, "left", "relative", viewer=north_viewer)[0] > 0.6  # facing the seat
    assert degree(EAST, "left", "intrinsic", viewer=north_viewer)[0] < 0.1


def test_the_degree_falls_with_distance():
    near, far = table(3.0, 1.1), table(3.0, -1.5)
    assert degree(far, "back", "intrinsic")[0] < 0.5 * degree(near, "back", "intrinsic")[0]
    assert nearness(box_of_item(far), box_of_item(COUCH)) == pytest.approx(
        math.exp(-(3.05 - math.hypot(0.5, 0.5) / 2) / 1.2)
    )


def box_of_item(f):
    return Box.from_center(f.center_x_m, f.center_y_m, f.size_x_m, f.size_y_m)


def test_next_to_is_either_end_or_close_by_whatever_the_frame():
    at_end = degree(EAST, "side", "intrinsic")[0]
    assert at_end > 0.7 and at_end == degree(EAST, "side", "relative")[0]
    close_behind = table(3.0, 1.2)
    assert degree(close_behind, "side", "intrinsic")[0] > 0.6  # a close side counts too
    assert degree(table(0.4, 6.5), "side", "intrinsic")[0] < 0.3
    assert degree(EAST, "side", "intrinsic")[1] == "side of couch"


def test_between_lies_on_the_segment_joining_the_two():
    mid, aside, beyond = table(3.0, 3.45), table(5.5, 3.45), table(3.0, 6.6)
    between = lambda t: degree(t, "between", "intrinsic", second_reference_object="bed")  # noqa: E731
    assert between(mid)[0] > 0.7 and between(mid)[1] == "between couch and bed"
    assert between(aside)[0] < 0.2 and between(beyond)[0] == 0.0
    # the same item twice is no pair
    assert degree(mid, "between", "intrinsic", memory=(COUCH,))[1] == "no pair of references seen"


def test_head_foot_and_the_ends_seen_from_the_viewer():
    head, foot = table(3.0, 6.35), table(3.0, 3.65)  # the bed's front (foot) faces south
    bed = furniture("bed", x_m=3.0, y_m=5.0, size_x_m=1.6, size_y_m=2.0, front_yaw_rad=-math.pi / 2)
    mem = (COUCH, bed)
    assert degree(head, "head", "intrinsic", "bed", mem)[0] == 1.0
    assert degree(foot, "head", "intrinsic", "bed", mem)[0] < 0.3
    assert degree(foot, "foot", "intrinsic", "bed", mem)[0] == 1.0
    # the couch's long axis runs east-west; seen from the west, the far end is the east one
    west_viewer = Pose(x_m=0.0, y_m=2.0, yaw_rad=0.0)
    assert viewed_end_yaw(COUCH, True, west_viewer) == 0.0
    assert viewed_end_yaw(COUCH, False, west_viewer) == pytest.approx(math.pi)
    by_east_end = table(4.4, 2.0)
    far = degree(by_east_end, "far_end", "intrinsic", viewer=west_viewer)[0]
    near = degree(by_east_end, "near_end", "intrinsic", viewer=west_viewer)[0]
    assert far == 1.0 and near < 0.2
    ref = Box(0.0, 0.0, 2.0, 1.0)  # strip along the east end: x in [1.33, 2.7]
    assert end_degree(Box(2.5, 0.2, 2.75, 0.5), ref, 0.0) == pytest.approx(0.8)  # touching it
    assert end_degree(Box(3.2, 0.2, 3.5, 0.5), ref, 0.0) == pytest.approx(math.exp(-0.5 / 0.5))


def test_an_unseen_reference_or_viewpoint_gives_the_unseen_degree():
    deg, why = degree(NORTH, "back", "intrinsic", ref="piano")
    assert deg == UNSEEN_REFERENCE and why == "no piano seen yet"
    deg, why = degree(NORTH, "left", "relative", viewer_object="dresser")
    assert deg == UNSEEN_REFERENCE and "dresser" in why
    assert degree(COUCH, "back", "intrinsic", memory=(COUCH,))[0] == UNSEEN_REFERENCE  # not itself


def test_the_viewpoint_item_sets_the_relative_frame():
    dresser = furniture("dresser", x_m=3.0, y_m=6.5)
    node = rdt_node("FURNITURE", "left", reference_object="couch", viewer_object="dresser")
    assert node_viewer(node, [COUCH, dresser], ENTRY) == Pose(x_m=3.0, y_m=6.5, yaw_rad=0.0)
    assert node_viewer(node, [COUCH], ENTRY) == ENTRY
    # from the dresser (north) the couch's left, as seen, is the east; from the robot, west
    from_dresser = node_viewer(node, [COUCH, dresser], ENTRY)
    mem = (COUCH, dresser)
    kw = {"viewer_object": "dresser", "memory": mem}
    assert degree(EAST, "left", "relative", viewer=from_dresser, **kw)[0] > 0.6
    assert degree(WEST, "left", "relative", viewer=from_dresser, **kw)[0] < 0.1


def test_robot_bearings_are_a_soft_half_plane_preferring_near_items():
    pose = Pose(x_m=0.0, y_m=0.0, yaw_rad=0.0)  # facing east
    ahead, left, right = table(2.0, 0.0), table(0.5, 2.0), table(0.5, -2.0)
    assert robot_degree(ahead, "front", pose) == pytest.approx(math.exp(-2.0 / ROBOT_NEAR_M))
    assert robot_degree(left, "left", pose) > 0.7 > robot_degree(right, "left", pose) == 0.0
    assert robot_degree(right, "right", pose) > 0.7
    assert robot_degree(ahead, "back", pose) == 0.0 and robot_degree(ahead, "middle", pose) == 1.0
    assert robot_degree(table(4.0, 0.0), "front", pose) < robot_degree(ahead, "front", pose)


def test_room_regions_are_seen_from_the_entry():
    back, front = table(3.0, 6.8), table(3.0, 0.2)
    left, right = table(0.2, 3.5), table(5.8, 3.5)  # entering northward: west is left
    node = lambda d, ref="ROOM": rdt_node(ref, d)  # noqa: E731
    assert room_degree(back, node("back"), ENTRY, ROOM, False) == 1.0
    assert room_degree(front, node("back"), ENTRY, ROOM, False) == 0.0
    assert room_degree(left, node("left"), ENTRY, ROOM, False) == 1.0
    assert room_degree(right, node("left"), ENTRY, ROOM, False) == 0.0
    assert room_degree(table(3.0, 3.5), node("middle"), ENTRY, ROOM, False) == 1.0
    corner = room_degree(table(0.2, 6.8), node("corner"), ENTRY, ROOM, False)
    assert corner == 1.0 > room_degree(back, node("corner"), ENTRY, ROOM, False)
    assert region_degree("back", 0.7, 0.5, False) == pytest.approx((0.7 - 0.4) / 0.55)


def test_walls_are_measured_in_metres():
    node = rdt_node("WALL", "back")
    against = table(3.0, 7.0 - 0.25 - 0.5)  # 0.5 m from the back wall: within reach
    off = table(3.0, 7.0 - 0.25 - 0.6 - 0.3)  # 0.3 m further
    assert room_degree(against, node, ENTRY, ROOM, True) == 1.0
    assert room_degree(off, node, ENTRY, ROOM, True) == pytest.approx(math.exp(-1.0), rel=1e-6)
    side = rdt_node("WALL", "side")
    assert room_degree(table(0.3, 3.5), side, ENTRY, ROOM, True) == 1.0
    assert room_degree(table(3.0, 3.5), side, ENTRY, ROOM, True) < 0.01


def test_probes_get_one_degree_each_as_the_item_would():
    pts = np.array([[3.0, 2.9], [3.0, 1.1], [4.5, 2.0]])
    probes = Probes(x_m=pts[:, 0], y_m=pts[:, 1], half_m=0.25)
    node = rdt_node("FURNITURE", "back", reference_object="couch")
    degs, _ = furniture_degree(probes, node, {"couch": COUCH}, "intrinsic", ENTRY)
    items = [degree(table(x, y), "back", "intrinsic")[0] for x, y in pts]
    assert degs.shape == (3,) and np.allclose(degs, items, atol=0.02)
    ref = box_of_item(COUCH)
    assert np.allclose(
        box_gap(probes, ref), [box_gap(box_of_item(table(x, y)), ref) for x, y in pts]
    )
    assert (
        hof_degree(Probes(x_m=np.array([3.0]), y_m=np.array([2.0]), half_m=0.25), ref, 0.0)[0]
        == 0.0
    )
