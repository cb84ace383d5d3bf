"""The oracle's per-robot state and the trial verdict, without a bus."""

from __future__ import annotations

import math

import cv2
import numpy as np
import pytest

from services.perception.oracle import Oracle
from services.perception.outcome import judge
from shared.errors import UnknownScenario, UnknownWorld
from shared.schema import Status, TrialEnd
from shared.world import World, load_world
from shared.worlds import Worlds
from tests.factories import odometry, trial_start

FORK_POSE = (10.1, 4.95, -math.pi / 2)


@pytest.fixture(scope="module")
def world() -> World:
    return load_world()


def end(status: str = Status.ARRIVED, furniture: str = "sofa_table", trial: str = "t1") -> TrialEnd:
    return TrialEnd(
        robot="r1",
        trial=trial,
        stamp_s=12.5,
        status=status,
        message="done",
        target_furniture=furniture,
    )


def oracle(world: World, trial: str = "t1", scenario: str = "fork") -> Oracle:
    """An oracle with robot r1 in trial ``trial`` of ``scenario``."""
    o = Oracle(Worlds.of(world))
    o.start_trial("r1", trial_start(trial=trial, scenario=scenario))
    return o


def test_percepts_for_every_tick_even_when_nothing_is_in_view(world: World) -> None:
    o = oracle(world)
    p = o.percepts("r1", odometry(0, 6.0, 0.6, math.pi / 2))
    assert (p.tick, p.x_m, p.y_m, p.stamp_s, p.trial) == (0, 6.0, 0.6, 0.0, "t1")
    assert p.furniture == [] and p.objects == []
    p = o.percepts("r1", odometry(7, *FORK_POSE))
    assert p.tick == 7 and p.yaw_rad == FORK_POSE[2]
    assert "sofa_table" in [f.id for f in p.furniture]
    assert [ob.name for ob in p.objects] == ["fork"]


def test_snapshot_success_at_the_last_pose(world: World) -> None:
    o = oracle(world)
    o.percepts("r1", odometry(0, 6.0, 0.6, math.pi / 2))
    o.percepts("r1", odometry(1, *FORK_POSE))
    s = o.snapshot("r1", end())
    assert s.success and s.status == Status.SUCCEEDED
    assert s.message == "fork in view on sofa_table"
    assert (s.x_m, s.y_m, s.yaw_rad) == FORK_POSE
    assert (s.trial, s.stamp_s, s.target_object) == ("t1", 12.5, "fork")
    assert s.objects_in_view == ["fork"] and "sofa_table" in s.furniture_in_view
    assert cv2.imdecode(np.frombuffer(s.png, np.uint8), cv2.IMREAD_COLOR) is not None


def test_arrived_without_the_target_in_view(world: World) -> None:
    o = oracle(world)
    o.percepts("r1", odometry(3, 7.0, 4.5, 0.0))  # doorway: couch and sofa table, fork too far
    s = o.snapshot("r1", end(furniture="coffee_table"))
    assert not s.success and s.status == Status.TARGET_NOT_IN_VIEW
    assert s.message == "arrived at coffee_table but the fork is not in view"


def test_other_end_statuses_pass_through_unchanged(world: World) -> None:
    o = oracle(world)
    o.percepts("r1", odometry(3, *FORK_POSE))
    s = o.snapshot("r1", end(status=Status.TIMEOUT))
    assert not s.success and s.status == Status.TIMEOUT  # in view, but the robot never arrived
    assert "timeout" in s.message and "fork is in view" in s.message


def test_each_trial_names_its_scenario_and_unknown_ones_are_refused(world: World) -> None:
    o = oracle(world, "t1", "mug")
    assert o.state("r1").scenario == "mug"
    with pytest.raises(UnknownScenario):
        o.start_trial("r1", trial_start(trial="t3", scenario="unicorn"))
    assert o.state("r1") is None  # a refused start leaves no trial behind
    with pytest.raises(UnknownWorld):
        o.start_trial("r1", trial_start(trial="t4", world="castle"))
    assert o.state("r2") is None  # per robot
    o.start_trial("r1", trial_start(trial="t2", scenario="mug"))
    o.percepts("r1", odometry(1, *FORK_POSE, trial="t2"))
    s = o.snapshot("r1", end(trial="t2"))
    assert s.target_object == "mug" and not s.success and "fork" not in s.objects_in_view


def test_new_trial_forgets_the_old_pose(world: World) -> None:
    o = oracle(world, "t1")
    o.percepts("r1", odometry(5, *FORK_POSE, trial="t1"))
    o.start_trial("r1", trial_start(trial="t2"))
    s = o.snapshot("r1", end(trial="t2"))
    r = world.robot
    assert (s.x_m, s.y_m, s.yaw_rad) == (r.start_x_m, r.start_y_m, r.start_yaw_rad)


def test_judge_only_arrival_can_succeed() -> None:
    assert judge(Status.ARRIVED, "", "fork", "sofa_table", "sofa_table", ["fork"]).success
    assert not judge(Status.ARRIVED, "", "fork", "sofa_table", "x", ["mug"]).success
    v = judge(Status.ARRIVED, "", "fork", "sofa_table", "", [])
    assert v.message == "arrived but the fork is not in view"
    v = judge(Status.COLLISION, "hit the couch", "fork", "sofa_table", "", ["fork"])
    assert (v.success, v.status) == (False, Status.COLLISION)
    assert "hit the couch" in v.message
