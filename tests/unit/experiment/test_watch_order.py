"""The runner's watch of a trial takes its samples in any order between publishers: an end
that comes before the last odometry ticks, or a snapshot before the end, is judged again when
what it follows arrives; a forged one never becomes the outcome."""

from __future__ import annotations

import itertools

import pytest

from services.experiment.watch import TrialRequest, TrialWatch
from shared import keys
from shared.codec import encode
from shared.schema import SensorSnapshot, Status, TrialEnd
from tests.factories import odometry

ROBOT, TRIAL = "robot1", "t1"


def _snapshot(ids: dict, message: str, x_m: float, y_m: float) -> SensorSnapshot:
    return SensorSnapshot(
        **ids,
        status=Status.SUCCEEDED,
        message=message,
        x_m=x_m,
        y_m=y_m,
        yaw_rad=1.57,
        target_object="fork",
        furniture_in_view=[],
        objects_in_view=["fork"],
        success=True,
        png=b"",
    )


def _samples():
    odom = []
    for k in range(5):
        o = odometry(k, 6.0, 0.6 + 0.1 * k, 1.57, robot=ROBOT, trial=TRIAL, stamp_s=0.1 * k)
        odom.append((keys.key(ROBOT, keys.ODOM), encode(o)))
    ids = {"robot": ROBOT, "trial": TRIAL, "stamp_s": 0.4}
    end = TrialEnd(**ids, status=Status.SUCCEEDED, message="done", target_room="living_room")
    snap = _snapshot(ids, "fork in view", 6.0, 1.0)
    return (
        odom,
        (keys.key(ROBOT, keys.TRIAL_END), encode(end)),
        (
            keys.key(ROBOT, keys.SNAPSHOT),
            encode(snap),
        ),
    )


def _record(order):
    watch = TrialWatch(robot=ROBOT, trial=TRIAL)
    for key_expr, payload in order:
        watch.on_sample(key_expr, payload)
    return watch, watch.record(TrialRequest(id="x", scenario="fork", text="t"), "home", 0.1)


@pytest.mark.parametrize("late", [0, 1, 2, 3])
def test_an_end_and_a_snapshot_before_the_last_ticks_still_make_the_outcome(late):
    odom, end, snap = _samples()
    order = odom[: len(odom) - late] + [end, snap] + odom[len(odom) - late :]
    watch, rec = _record(order)
    assert watch.done and rec.success and rec.message == "fork in view"
    assert rec.sim_duration_s == pytest.approx(0.4)


def test_every_order_gives_the_same_record():
    odom, end, snap = _samples()
    records = set()
    for perm in itertools.permutations([end, snap, odom[-1], odom[-2]]):
        _, rec = _record(odom[:-2] + list(perm))
        records.add((rec.status, rec.success, rec.message, rec.path_length_m))
    assert len(records) == 1


def test_a_snapshot_away_from_the_robot_is_never_the_outcome():
    odom, end, _ = _samples()
    ids = {"robot": ROBOT, "trial": TRIAL, "stamp_s": 0.4}
    forged = _snapshot(ids, "forged", 9.0, 3.0)
    watch, rec = _record([*odom, (keys.key(ROBOT, keys.SNAPSHOT), encode(forged)), end])
    assert not watch.done and not rec.success
