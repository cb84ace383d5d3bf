"""The occupancy grid's paths keep their clearance, and squeeze through a gap the robot fits
only when no path keeps it."""

from __future__ import annotations

from shared.geometry import Box
from shared.occupancy import OccupancyGrid

ROOM = Box(0.0, 0.0, 6.0, 4.0)
OUTLINE = [((0, 0), (6, 0)), ((6, 0), (6, 4)), ((6, 4), (0, 4)), ((0, 4), (0, 0))]


def _grid(tight_m=None, right_end_m: float = 6.0) -> OccupancyGrid:
    g = OccupancyGrid(ROOM, OUTLINE, inflation_m=0.35, tight_m=tight_m)
    # a partition across the room with a 0.7 m gap between two items in it
    g.add_box("left", Box(0.0, 1.8, 2.65, 2.2))
    g.add_box("right", Box(3.35, 1.8, right_end_m, 2.2))
    return g


def test_no_path_through_a_gap_narrower_than_the_clearance():
    assert _grid().plan((3.0, 1.0), (3.0, 3.0)) is None
    assert not _grid().reachable_from((3.0, 1.0))(3.0, 3.0)


def test_a_tight_gap_is_taken_when_no_other_way_is():
    g = _grid(tight_m=0.28)
    path = g.plan((3.0, 1.0), (3.0, 3.0))
    assert path is not None and path[-1] == (3.0, 3.0)
    assert all(g.clearance_at(x, y) >= 0.28 for x, y in path)
    assert g.reachable_from((3.0, 1.0))(3.0, 3.0)
    assert not g.reachable_from((3.0, 1.0))(3.0, 2.0)  # the gap itself is no place to stand


def test_a_wide_way_is_preferred_over_a_tight_one():
    g = _grid(tight_m=0.28, right_end_m=5.0)  # a wide way round at the east end
    path = g.plan((3.0, 1.0), (3.0, 3.0))
    assert path is not None and all(g.clearance_at(x, y) >= 0.35 for x, y in path[1:-1])
