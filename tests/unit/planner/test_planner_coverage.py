"""coverage.py: cells are seen inside the viewing cone, within range, and not behind walls or
tall furniture; headings and lookouts go where the most promising unseen weight is."""

import math

import numpy as np
import pytest

from services.planner.coverage import Coverage
from shared.geometry import Box

ROOM = Box(0.0, 0.0, 6.0, 4.0)
OUTLINE = [((0, 0), (6, 0)), ((6, 0), (6, 4)), ((6, 4), (0, 4)), ((0, 4), (0, 0))]
FOV = math.radians(60)


def coverage(walls=OUTLINE, range_m=4.0, **kw) -> Coverage:
    return Coverage(ROOM, walls, FOV, range_m, sensor_height_m=1.0, **kw)


def cell(c: Coverage, x: float, y: float) -> int:
    return int(np.argmin(np.hypot(c.pts[:, 0] - x, c.pts[:, 1] - y)))


def test_cells_cover_the_room_and_only_those_no_table_can_stand_in_start_seen():
    c = coverage()
    assert len(c.pts) == 24 * 16 and c.pts[:, 0].min() == pytest.approx(0.125)
    # a cell against a wall holds the centre of a small table pushed against it
    assert not c.seen[cell(c, 0.1, 2.0)] and not c.seen[cell(c, 1.0, 2.0)]
    assert c.fraction_seen == 0.0
    # with cells of 0.5 m, a cell's centre 0.25 m from the wall still holds the centre of a
    # table 0.4 m across; cells of 0.1 m against the wall cannot (their points lie < 0.1 m off)
    assert not coverage(cell_m=0.5).seen.any()
    fine = coverage(cell_m=0.1)
    assert fine.seen[cell(fine, 0.05, 2.0)] and not fine.seen[cell(fine, 0.25, 2.0)]


def test_observe_marks_the_cells_inside_the_cone_and_range():
    c = coverage()
    new = c.observe(0.5, 2.0, 0.0)  # facing east along the room's middle
    assert new > 0 and new == int(c.seen.sum() - coverage().seen.sum())
    assert c.seen[cell(c, 3.0, 2.0)]  # ahead
    assert c.seen[cell(c, 3.0, 2.0 + 2.5 * math.tan(FOV / 2) - 0.3)]  # inside the cone's edge
    assert not c.seen[cell(c, 3.0, 3.7)]  # outside the cone
    assert not c.seen[cell(c, 5.3, 2.0)]  # beyond range (4 m)
    assert c.observe(0.5, 2.0, 0.0) == 0  # nothing new the second time


def test_a_wall_hides_what_is_behind_it():
    partition = ((3.0, 1.0), (3.0, 3.0))
    c = coverage([*OUTLINE, partition])
    c.observe(0.5, 2.0, 0.0)
    assert c.seen[cell(c, 2.5, 2.0)] and not c.seen[cell(c, 3.6, 2.0)]


def test_tall_furniture_hides_what_is_behind_it_and_low_furniture_does_not():
    c = coverage()
    c.add_furniture(Box(2.0, 1.6, 2.5, 2.4), height_m=1.8)  # a wardrobe
    c.observe(0.5, 2.0, 0.0)
    assert not c.seen[cell(c, 3.5, 2.0)]
    low = coverage()
    low.add_furniture(Box(2.0, 1.6, 2.5, 2.4), height_m=0.4)  # an ottoman
    low.observe(0.5, 2.0, 0.0)
    assert low.seen[cell(low, 3.5, 2.0)]


def test_cells_under_perceived_furniture_are_seen_and_those_beside_it_are_not():
    c = coverage(min_item_half_m=0.2)
    c.add_furniture(Box(4.0, 1.0, 5.0, 2.0), height_m=0.9)
    assert c.seen[cell(c, 4.5, 1.5)] and c.seen[cell(c, 4.9, 1.5)]
    # the cell whose centre is 0.125 m off the item's edge holds the centre of a nightstand
    # standing against it (0.2 m off): in the 0.48 m gap of a bed and a wall, it is the
    # nightstand's place
    assert not c.seen[cell(c, 5.125, 1.5)] and not c.seen[cell(c, 5.5, 1.5)]


def test_best_heading_faces_the_most_unseen_weight():
    c = coverage()
    weight = np.where(c.pts[:, 1] > 3.0, 1.0, 0.0)  # promising along the north wall
    heading, gain = c.best_heading(3.0, 1.0, weight)
    assert abs(heading - math.pi / 2) < math.radians(30) and gain > 0
    c.seen |= weight > 0
    assert c.best_heading(3.0, 1.0, weight) == (0.0, 0.0)  # nothing left to see


def test_best_lookout_is_a_free_point_that_shows_the_unseen_weight():
    c = coverage(range_m=3.0)
    weight = np.where((c.pts[:, 0] > 4.5) & (c.pts[:, 1] > 2.5), 1.0, 0.0)  # the NE corner
    spot = c.best_lookout(0.5, 0.5, lambda x, y: True, weight)
    assert spot is not None and math.hypot(spot[0] - 5.25, spot[1] - 3.25) < 3.0 * 0.9
    assert math.hypot(spot[0] - 0.5, spot[1] - 0.5) >= 0.75
    blocked = c.best_lookout(0.5, 0.5, lambda x, y: x < 2.0, weight)  # only the west is free
    assert blocked is None or blocked[0] < 2.0
    assert c.best_lookout(0.5, 0.5, lambda x, y: True, np.zeros(len(c.pts))) is None


def test_what_is_too_near_for_the_sensor_stays_unseen():
    """A probe 0.4 m below a Kinect-like sensor (43 deg vertical field, 0.8 m minimum range)
    is out of sight within about 1 m: the cone's lower edge passes over it."""
    c = coverage(min_range_m=0.8, vfov_rad=math.radians(43))
    assert c.near_m == pytest.approx(0.4 / math.tan(math.radians(21.5)))
    c.observe(0.5, 2.0, 0.0)
    assert not c.seen[cell(c, 1.1, 2.0)]  # 0.6 m ahead: below the cone
    assert c.seen[cell(c, 2.5, 2.0)]
    near = coverage(min_range_m=0.8, vfov_rad=math.radians(43))
    near.seen[:] = True
    near.seen[cell(near, 1.1, 2.0)] = False  # only a cell too near is left
    assert near.best_heading(0.5, 2.0, np.ones(len(near.pts)))[1] == 0.0
