"""potential(): a probe is scored as a small table-like item placed there would be by
ground(), for every kind of node; and what that promise means for places not yet seen."""

import math

import numpy as np
import pytest

from services.reasoner.grounding import ground
from services.reasoner.potential import PROBE_HALF_M, potential
from shared.geometry import Box
from shared.schema import Pose
from tests.factories import furniture, rdt_node

ROOM = Box(0.0, 0.0, 6.0, 5.0)
ENTRY = Pose(x_m=3.0, y_m=0.2, yaw_rad=math.pi / 2)  # entering from the south, facing north
NOW = Pose(x_m=2.0, y_m=1.5, yaw_rad=0.6)
FURNITURE = [
    furniture("couch", x_m=3.0, y_m=2.2, size_x_m=2.0, size_y_m=0.9, front_yaw_rad=math.pi / 2),
    furniture("bed", x_m=1.2, y_m=3.9, size_x_m=1.6, size_y_m=2.0, front_yaw_rad=-math.pi / 2),
    furniture("dresser", x_m=5.4, y_m=1.0, size_x_m=0.5, size_y_m=1.2, front_yaw_rad=math.pi),
]
TOLERANCE = 0.03  # the probe's force histogram is the raster one's integral, on sampled lines


def furniture_node(direction, ref="couch", **fields):
    return rdt_node("FURNITURE", direction, reference_object=ref, **fields)


NODES = {
    "behind the couch": furniture_node("back"),
    "in front of the couch": furniture_node("front"),
    "left of the couch": furniture_node("left"),
    "right of the couch": furniture_node("right"),
    "behind the couch as you face it": furniture_node("back", frame="relative"),
    "left of the couch sitting on it": furniture_node("left", frame="intrinsic"),
    "left of the bed seen from the dresser": furniture_node("left", "bed", viewer_object="dresser"),
    "next to the bed": furniture_node("side", "bed"),
    "between the couch and the bed": furniture_node(
        "between", "couch", second_reference_object="bed"
    ),
    "at the head of the bed": furniture_node("head", "bed"),
    "at the foot of the bed": furniture_node("foot", "bed"),
    "at the far end of the couch": furniture_node("far_end"),
    "at the near end of the couch": furniture_node("near_end"),
    "to your left": rdt_node("ROBOT", "left"),
    "in front of you": rdt_node("ROBOT", "front"),
    "behind you": rdt_node("ROBOT", "back"),
    "in the middle": rdt_node("ROBOT", "middle"),
    "in the back of the room": rdt_node("ROOM", "back"),
    "on the left side of the room": rdt_node("ROOM", "left"),
    "in a corner": rdt_node("ROOM", "corner"),
    "in the middle of the room": rdt_node("ROOM", "middle"),
    "against the back wall": rdt_node("WALL", "back"),
    "against a side wall": rdt_node("WALL", "side"),
    "against the right wall": rdt_node("WALL", "right"),
}


def free_points(step=0.35):
    """Probe points in the room whose small table stands clear of every item."""
    xs, ys = np.meshgrid(np.arange(0.3, 5.8, step), np.arange(0.3, 4.8, step))
    pts = np.stack([xs.ravel(), ys.ravel()], axis=1)
    clear = 0.1 + PROBE_HALF_M
    keep = [
        all(
            abs(x - f.center_x_m) > f.size_x_m / 2 + clear
            or abs(y - f.center_y_m) > f.size_y_m / 2 + clear
            for f in FURNITURE
        )
        for x, y in pts
    ]
    return pts[np.array(keep)]


def grounded_score(nodes, x, y, current):
    """The best score (over the frames) ground() gives a small table placed at (x, y)."""
    side = 2 * PROBE_HALF_M
    probe = furniture("table", id="probe", x_m=x, y_m=y, size_x_m=side, size_y_m=side)
    g = ground("table", nodes, [*FURNITURE, probe], ENTRY, ROOM, current)
    (cand,) = [c for c in g.ranked("intrinsic") if c.id == "probe"]
    return max(cand.scores.values())


@pytest.mark.parametrize("current", [None, NOW], ids=["at the entry", "after moves"])
@pytest.mark.parametrize("name", list(NODES))
def test_a_probe_scores_as_a_small_table_placed_there(name, current):
    pts = free_points()
    probe = potential("table", [NODES[name]], FURNITURE, ENTRY, ROOM, current, pts)
    item = np.array([grounded_score([NODES[name]], x, y, current) for x, y in pts])
    worst = int(np.argmax(np.abs(probe - item)))
    assert abs(probe[worst] - item[worst]) < TOLERANCE, (name, pts[worst])


def test_a_chain_of_nodes_multiplies_their_factors_like_ground():
    nodes = [rdt_node("ROOM", "back"), furniture_node("right"), furniture_node("side", "bed")]
    pts = free_points(0.7)
    probe = potential("table", nodes, FURNITURE, ENTRY, ROOM, None, pts)
    # ground() takes each frame for the whole chain, potential() the better frame per node:
    # with only the right of the couch frame-dependent, the two agree
    item = np.array([grounded_score(nodes, x, y, None) for x, y in pts])
    assert np.max(np.abs(probe - item)) < TOLERANCE


def test_behind_the_couch_is_promising_behind_it_in_the_frame_stated():
    # the couch faces north (its seat toward the bed), the robot enters from the south
    pts = np.array([[3.0, 3.3], [3.0, 1.1], [0.4, 0.4]])  # north of it, south, far off
    node = furniture_node("back", frame="intrinsic")
    north, south, off = potential("table", [node], FURNITURE, ENTRY, ROOM, None, pts)
    assert south > 0.6 and north < 0.1 and off < south
    node = furniture_node("back", frame="relative")  # as you face it: its far side
    north, south, off = potential("table", [node], FURNITURE, ENTRY, ROOM, None, pts)
    assert north > 0.6 and south < 0.1 and off < north
    either = potential("table", [furniture_node("back")], FURNITURE, ENTRY, ROOM, None, pts)
    assert either[0] > 0.6 and either[1] > 0.6  # the frame left open: the better of the two


def test_an_unseen_reference_leaves_every_place_equally_promising():
    pts = free_points()
    node = furniture_node("back", "piano")
    score = potential("table", [node], FURNITURE, ENTRY, ROOM, None, pts)
    assert np.allclose(score, score[0]) and 0.0 < score[0] < 1.0
    seen_viewer = furniture_node("left", "bed", viewer_object="wardrobe")
    score = potential("table", [seen_viewer], FURNITURE, ENTRY, ROOM, None, pts)
    assert np.allclose(score, score[0])


def test_a_probe_on_top_of_an_item_holds_nothing_there():
    node = furniture_node("back", frame="intrinsic")
    (on_couch,) = potential("table", [node], FURNITURE, ENTRY, ROOM, None, np.array([[3, 2.2]]))
    (behind,) = potential("table", [node], FURNITURE, ENTRY, ROOM, None, np.array([[3, 1.1]]))
    assert on_couch < 0.1 < behind


def test_no_nodes_and_no_moves_leave_every_place_fully_promising():
    pts = free_points()
    assert np.array_equal(
        potential("table", [], FURNITURE, ENTRY, ROOM, None, pts), np.ones(len(pts))
    )
    ahead = potential("table", [], FURNITURE, ENTRY, ROOM, NOW, pts)
    here = np.array([[NOW.x_m + math.cos(NOW.yaw_rad), NOW.y_m + math.sin(NOW.yaw_rad)]])
    there = np.array([[NOW.x_m - math.cos(NOW.yaw_rad), NOW.y_m - math.sin(NOW.yaw_rad)]])
    assert ahead.max() < 1.0
    assert (
        potential("table", [], FURNITURE, ENTRY, ROOM, NOW, here)[0]
        > 10 * potential("table", [], FURNITURE, ENTRY, ROOM, NOW, there)[0]
    )


def test_a_probe_close_behind_an_item_is_a_table_as_narrow_as_fits_there():
    # 0.3 m from the couch's back: a 0.5 m table cannot stand there, a 0.4 m one can
    x, y = 3.0, FURNITURE[0].center_y_m - FURNITURE[0].size_y_m / 2 - 0.3
    node = furniture_node("back", frame="intrinsic")
    (probe,) = potential("table", [node], FURNITURE, ENTRY, ROOM, None, np.array([[x, y]]))
    narrow = furniture("table", id="narrow", x_m=x, y_m=y, size_x_m=0.4, size_y_m=0.4)
    g = ground("table", [node], [*FURNITURE, narrow], ENTRY, ROOM)
    (cand,) = [c for c in g.ranked("intrinsic") if c.id == "narrow"]
    assert probe > 0.6 and abs(probe - cand.score) < TOLERANCE
