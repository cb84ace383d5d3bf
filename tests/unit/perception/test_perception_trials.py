"""The perception node keeps to the running trial: one per robot, odometry on the map and
forward in ticks, an end of the running trial stamped no later than its last tick; a trial's
state is freed at its end."""

from __future__ import annotations

import math

from services.perception.node import PerceptionNode
from shared.schema import Status, TrialEnd
from shared.worlds import Worlds
from tests.factories import odometry, trial_start

FORK_POSE = (10.1, 4.95, -math.pi / 2)  # facing the sofa table, the fork in view


def node() -> PerceptionNode:
    n = PerceptionNode(Worlds())
    assert n.on_trial_start(trial_start(scenario="fork")) == []
    return n


def end(stamp_s: float = 0.5, trial: str = "t1") -> TrialEnd:
    return TrialEnd(
        robot="r1", trial=trial, stamp_s=stamp_s, status=Status.ARRIVED, message="",
        target_furniture="sofa_table",
    )  # fmt: skip


def errors(out) -> list[str]:
    return [m.error for s, m in out if s.startswith("error/")]


def test_the_same_trial_without_contact_succeeds_and_its_state_is_freed():
    n = node()
    n.on_odom(odometry(5, *FORK_POSE))
    [(_, snap)] = n.on_trial_end(end())
    assert snap.success
    assert n.oracle.state("r1") is None and n.last_odom == {}
    assert n.on_trial_end(end()) == []  # a replayed end: nothing to judge
    assert errors(n.on_trial_start(trial_start(scenario="fork"))) == ["busy"]  # replayed start


def test_odometry_off_the_map_or_back_in_ticks_is_refused():
    n = node()
    assert errors(n.on_odom(odometry(5, 1e3 - 1, 4.0))) == ["out_of_bounds"]
    assert n.on_odom(odometry(5, *FORK_POSE))[0][0] == "percepts"
    assert errors(n.on_odom(odometry(5, *FORK_POSE))) == ["out_of_bounds"]
    assert errors(n.on_odom(odometry(3, *FORK_POSE))) == ["out_of_bounds"]


def test_a_busy_robot_refuses_another_start_and_an_end_from_the_future():
    n = node()
    n.on_odom(odometry(5, *FORK_POSE))
    assert errors(n.on_trial_start(trial_start(scenario="mug", trial="t2"))) == ["busy"]
    assert errors(n.on_trial_end(end(stamp_s=60.0))) == ["out_of_bounds"]
    assert n.on_trial_end(end(trial="t2")) == []  # another trial's end
    [(stream, snap)] = n.on_trial_end(end(stamp_s=0.5))
    assert stream == "trial/snapshot" and snap.trial == "t1" and snap.success
