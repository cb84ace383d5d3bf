"""The hops of the lock-step loop from arrival times: each gap between a stream and the one
it causes, one robot's alone, never across a trial's start or end."""

from __future__ import annotations

from bench.hops import HOPS, hop_figures, hop_gaps


def k(stream: str, robot: str = "robot1") -> str:
    return f"fetch/{robot}/{stream}"


def test_the_three_hops_in_loop_order():
    assert HOPS == ("cmd_vel->odom", "odom->percepts", "percepts->cmd_vel")


def test_gaps_of_one_robot_in_lock_step():
    arrivals = [
        (0.000, k("trial/start")),
        (0.010, k("odom")),  # the trial's first odometry: no command before it
        (0.012, k("percepts")),
        (0.013, k("behaviour")),  # not in the loop: ignored
        (0.015, k("cmd_vel")),
        (0.016, k("odom", "robot2")),  # another robot's: ignored
        (0.019, k("odom")),
        (0.020, k("percepts")),
        (0.024, k("cmd_vel")),
        (0.030, k("trial/end")),
        (0.500, k("odom")),  # the next trial: no hop from the last command
    ]
    gaps = hop_gaps(arrivals, "robot1")
    assert [round(g * 1e3, 3) for g in gaps["odom->percepts"]] == [2.0, 1.0]
    assert [round(g * 1e3, 3) for g in gaps["percepts->cmd_vel"]] == [3.0, 4.0]
    assert [round(g * 1e3, 3) for g in gaps["cmd_vel->odom"]] == [4.0]
    f = hop_figures(arrivals, "robot1")
    assert round(f.median_ms["percepts->cmd_vel"], 3) == 3.5
    assert f.count == {"cmd_vel->odom": 1, "odom->percepts": 2, "percepts->cmd_vel": 2}
    assert round(f.tick_ms, 3) == 4.0 + 1.5 + 3.5


def test_a_missing_sample_breaks_the_chain_rather_than_making_a_long_hop():
    arrivals = [(0.0, k("odom")), (0.001, k("cmd_vel")), (0.002, k("odom"))]
    gaps = hop_gaps(arrivals, "robot1")  # odom -> cmd_vel is no hop (percepts not seen)
    assert gaps["odom->percepts"] == [] and gaps["percepts->cmd_vel"] == []
    assert [round(g * 1e3, 3) for g in gaps["cmd_vel->odom"]] == [1.0]
