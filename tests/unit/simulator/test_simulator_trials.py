"""Trial bookkeeping without a bus: lock-step, real-time, trial end, budget, several robots."""

from __future__ import annotations

import pytest

from services.simulator.trials import Simulator
from shared import keys
from shared.errors import UnknownScenario
from shared.schema import Odometry, Status, TrialEnd, VelocityCommand
from shared.world import load_world
from shared.worlds import Worlds
from tests.factories import trial_start

WORLD = load_world()
SPEC = WORLD.robot


def cmd(tick: int, v: float = 0.5, w: float = 0.0, trial: str = "t1") -> VelocityCommand:
    return VelocityCommand(
        robot="r1", trial=trial, stamp_s=tick * 0.1, tick=tick, v_mps=v, w_radps=w
    )


def only_odom(pubs) -> Odometry:
    assert len(pubs) == 1
    stream, msg = pubs[0]
    assert stream == keys.ODOM and isinstance(msg, Odometry)
    return msg


@pytest.fixture()
def sim() -> Simulator:
    return Simulator(Worlds.of(WORLD), max_sim_s=300.0)


def test_start_publishes_tick_zero_at_start_pose(sim):
    odom = only_odom(sim.start("r1", trial_start()))
    assert (odom.robot, odom.trial, odom.tick, odom.stamp_s) == ("r1", "t1", 0, 0.0)
    assert (odom.x_m, odom.y_m) == pytest.approx((SPEC.start_x_m, SPEC.start_y_m))
    assert odom.contacts == 0


def test_lockstep_command_advances_one_tick(sim):
    sim.start("r1", trial_start())
    odom = only_odom(sim.command("r1", cmd(0)))
    assert (odom.tick, odom.stamp_s, odom.trial) == (1, 0.1, "t1")
    assert odom.y_m > SPEC.start_y_m
    assert odom.v_mps == pytest.approx(0.5, abs=1e-6)
    for k in range(1, 20):
        odom = only_odom(sim.command("r1", cmd(k)))
    assert (odom.tick, odom.stamp_s) == (20, 2.0)
    assert odom.y_m - SPEC.start_y_m == pytest.approx(1.0, abs=0.01)


def test_stale_future_and_foreign_commands_are_ignored(sim):
    sim.start("r1", trial_start())
    sim.command("r1", cmd(0))
    assert sim.command("r1", cmd(0)) == []  # stale tick (answered already)
    assert sim.command("r1", cmd(5)) == []  # future tick
    assert sim.command("r1", cmd(1, trial="old")) == []  # other trial
    assert sim.command("r2", cmd(1)) == []  # robot without a trial
    assert sim.robots["r1"].tick == 1
    assert only_odom(sim.command("r1", cmd(1))).tick == 2


def test_new_trial_resets_pose_tick_and_contacts(sim):
    sim.start("r1", trial_start())
    for k in range(200):  # into the north wall and pushing
        odom = only_odom(sim.command("r1", cmd(k)))
    assert odom.contacts == 1
    odom = only_odom(sim.start("r1", trial_start(trial="t2")))
    assert (odom.trial, odom.tick, odom.contacts) == ("t2", 0, 0)
    assert (odom.x_m, odom.y_m) == pytest.approx((SPEC.start_x_m, SPEC.start_y_m))
    assert sim.command("r1", cmd(200)) == []  # the old trial's next command
    assert only_odom(sim.command("r1", cmd(0, trial="t2"))).tick == 1


def test_each_start_names_its_scenario_and_unknown_ones_raise(sim):
    sim.start("r1", trial_start(scenario="mug"))
    assert sim.robots["r1"].scenario == "mug"
    with pytest.raises(UnknownScenario, match="no_such"):
        sim.start("r1", trial_start(trial="t3", scenario="no_such"))
    assert not sim.robots["r1"].running  # no trial after a failed start
    assert sim.command("r1", cmd(0, trial="t3")) == []


def test_unknown_scenario_for_new_robot_creates_no_trial(sim):
    with pytest.raises(UnknownScenario):
        sim.start("r1", trial_start(scenario="nope"))
    assert "r1" not in sim.robots


def test_a_budget_must_be_positive():
    with pytest.raises(ValueError):
        Simulator(Worlds.of(WORLD), max_sim_s=0.0)


def test_trial_end_stops_ticking(sim):
    sim.start("r1", trial_start())
    sim.command("r1", cmd(0))
    end = TrialEnd(robot="r1", trial="other", status=Status.ARRIVED, message="")
    assert not sim.end("r1", end)  # another trial's end changes nothing
    assert sim.end("r1", TrialEnd(robot="r1", trial="t1", status=Status.ARRIVED, message="x"))
    assert sim.command("r1", cmd(1)) == []
    assert not sim.end("r1", TrialEnd(robot="r1", trial="t1", status=Status.ARRIVED, message="x"))


def test_budget_exhausted_ends_with_timeout():
    sim = Simulator(Worlds.of(WORLD), max_sim_s=1.0)
    sim.start("r1", trial_start())
    for k in range(9):
        only_odom(sim.command("r1", cmd(k, v=0.0)))
    pubs = sim.command("r1", cmd(9, v=0.0))
    assert [stream for stream, _ in pubs] == [keys.ODOM, keys.TRIAL_END]
    odom, end = pubs[0][1], pubs[1][1]
    assert (odom.tick, odom.stamp_s) == (10, 1.0)
    assert isinstance(end, TrialEnd)
    assert (end.robot, end.trial, end.stamp_s, end.status) == ("r1", "t1", 1.0, Status.TIMEOUT)
    assert end.message == "simulated-time budget of 1 s exhausted"
    assert sim.command("r1", cmd(10)) == []  # stopped
    assert sim.tick_all(0.0) == []


def test_realtime_ticks_with_latest_fresh_command():
    sim = Simulator(Worlds.of(WORLD), max_sim_s=300.0, lockstep=False)
    sim.start("r1", trial_start())
    assert sim.command("r1", cmd(0, v=0.5), now_s=100.0) == []  # stored, not applied
    [(robot, (stream, odom))] = sim.tick_all(100.1)
    assert (robot, stream, odom.tick) == ("r1", keys.ODOM, 1)
    assert odom.v_mps == pytest.approx(0.5, abs=1e-6)
    sim.command("r1", cmd(7, v=0.2, w=0.5), now_s=100.15)  # any tick of the trial counts
    odom = sim.tick_all(100.2)[0][1][1]
    assert (odom.v_mps, odom.w_radps) == pytest.approx((0.2, 0.5), abs=1e-6)
    sim.command("r1", cmd(8, v=0.5, trial="old"), now_s=100.25)  # foreign: ignored
    odom = sim.tick_all(100.3)[0][1][1]
    assert odom.v_mps == pytest.approx(0.2, abs=1e-6)
    odom = sim.tick_all(100.7)[0][1][1]  # 0.55 s after the last command: stale -> stop
    assert (odom.tick, odom.v_mps, odom.w_radps) == (
        4,
        pytest.approx(0.0, abs=1e-9),
        pytest.approx(0.0, abs=1e-9),
    )


def test_realtime_without_command_stands_still():
    sim = Simulator(Worlds.of(WORLD), max_sim_s=300.0, lockstep=False)
    sim.start("r1", trial_start())
    for _ in range(5):
        [(_robot, (_stream, odom))] = sim.tick_all(0.0)
    assert odom.tick == 5
    assert (odom.x_m, odom.y_m) == pytest.approx((SPEC.start_x_m, SPEC.start_y_m))


def test_robots_are_independent(sim):
    sim.start("r1", trial_start())
    sim.start("r2", trial_start(robot="r2", trial="u1"))
    assert sim.robots["r1"].physics.space is not sim.robots["r2"].physics.space
    for k in range(10):
        sim.command("r1", cmd(k))
    odom2 = only_odom(
        sim.command("r2", VelocityCommand(robot="r2", trial="u1", tick=0, v_mps=0.0, w_radps=1.0))
    )
    assert (odom2.robot, odom2.trial, odom2.tick) == ("r2", "u1", 1)
    assert odom2.y_m == pytest.approx(SPEC.start_y_m)
    assert sim.robots["r1"].tick == 10
    assert sim.robots["r1"].physics.state.y_m > SPEC.start_y_m + 0.4
