"""The behaviour model with the simulator's physics and the oracle, in one process."""

import math

import pytest

from services.experiment.inprocess import run_local
from shared.geometry import Box
from shared.occupancy import OccupancyGrid
from shared.schema import Status
from shared.world import load_world

WORLD = load_world()


def grid():
    return OccupancyGrid(Box(0, 0, 12, 8), list(WORLD.walls))


def test_plan_goes_through_the_door_not_the_wall():
    g = grid()
    path = g.plan((6.0, 0.6), (9.0, 4.5))
    assert path is not None and path[0] == (6.0, 0.6)
    # the path crosses x = 7 only inside the living-room door gap
    for (x0, y0), (x1, y1) in zip(path, path[1:], strict=False):
        if (x0 - 7.0) * (x1 - 7.0) < 0:
            y = y0 + (7.0 - x0) * (y1 - y0) / (x1 - x0)
            assert 4.0 + 0.25 < y < 5.0 - 0.25
    assert all(g.free(x, y) for x, y in path[1:])


def test_perceived_furniture_blocks_the_plan():
    g = grid()
    direct = g.plan((8.0, 4.5), (11.0, 4.5))
    assert len(direct) == 2  # a straight line in the empty room
    g.add_box("wall_of_boxes", Box(9.0, 1.0, 9.5, 7.0))
    around = g.plan((8.0, 4.5), (11.0, 4.5))
    assert around is not None and len(around) > 2
    assert all(not Box(9.0, 1.0, 9.5, 7.0).contains(x, y) for x, y in around)


def test_unreachable_goal_gives_none():
    g = grid()
    g.add_box("plug", Box(6.9, 3.9, 7.3, 5.1))  # block the living-room door
    assert g.plan((6.0, 0.6), (9.0, 4.5)) is None


def test_figure_1_fetch_succeeds_without_collision():
    r = run_local(
        WORLD,
        "fork",
        "the fork is in the living room on the right on the table to "
        "the right side behind the couch",
    )
    assert r.status == Status.SUCCEEDED and r.success, r.message
    assert r.target_room == "living_room" and r.target_furniture == "sofa_table"
    assert "fork" in r.objects_in_view
    assert r.odometry[-1].contacts == 0
    last = r.odometry[-1]
    sofa = WORLD.furniture_by_id("sofa_table")
    bearing = math.atan2(sofa.center_m[1] - last.y_m, sofa.center_m[0] - last.x_m)
    assert abs(math.remainder(bearing - last.yaw_rad, 2 * math.pi)) < 0.1  # faces it


def test_dynamic_description_reaches_the_end_table():
    r = run_local(
        WORLD,
        "glasses_case",
        "Take a right through the door. Go forward and turn "
        "right and you'll find the glasses case.",
    )
    assert r.success and r.target_furniture == "end_table", r.message


@pytest.mark.parametrize(
    "text,status",
    [
        ("asdf qwerty", Status.UNPARSEABLE),
        ("the fork is in the bedroom behind the couch", Status.UNGROUNDED),
    ],
)
def test_ungroundable_descriptions_stop_at_once(text, status):
    r = run_local(WORLD, "fork", text)
    assert r.status == status and not r.success
    assert len(r.odometry) == 1  # the robot never moved
