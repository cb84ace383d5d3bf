"""The robot role: a ROS 2 robot's Odometry in as ticks of the trial, the planner's
commands out as Twist."""

from __future__ import annotations

import pytest

from services.ros2 import cdr
from services.ros2.robot import Ros2RobotNode
from shared import keys
from shared.graph import load_graph
from shared.node import check_handlers
from shared.schema import Status, TrialEnd, VelocityCommand
from tests.factories import odometry, trial_start


def ros_odom(stamp_s: float, x_m: float = 1.0) -> bytes:
    return cdr.odometry_cdr(odometry(0, x_m, 2.0, 0.5, v_mps=0.2, stamp_s=stamp_s))


@pytest.fixture()
def node() -> Ros2RobotNode:
    n = Ros2RobotNode("robot1")
    check_handlers(load_graph().node("ros2_robot"), n)
    return n


def twist_of(out) -> tuple[float, float]:
    [(topic, sample)] = out
    assert topic == "cmd_vel"
    return cdr.read_twist(sample.payload)


def test_the_graph_puts_the_robot_role_in_the_simulators_place():
    spec = load_graph().node("ros2_robot")
    assert spec.outputs == {"odom": "Odometry"} and "cmd_vel" in spec.inputs
    assert spec.ros2_inputs == {"odom": cdr.ODOMETRY}
    assert spec.ros2_outputs == {"cmd_vel": cdr.TWIST}


def test_odometry_is_forwarded_only_during_a_trial_as_ticks_from_its_first_stamp(node):
    assert node.on_ros2_odom(ros_odom(50.0), "odom") == []  # no trial: not forwarded
    assert twist_of(node.on_trial_start(trial_start(robot="robot1", trial="t"))) == (0.0, 0.0)
    ticks = []
    for stamp in (50.0, 50.05, 50.1, 50.2, 50.25, 50.3):
        ticks += node.on_ros2_odom(ros_odom(stamp), "odom")
    got = [(o.tick, o.stamp_s) for _, o in ticks]
    assert got == [(0, 0.0), (1, 0.1), (2, 0.2), (3, 0.3)]  # at most one per 0.1 s
    first = ticks[0][1]
    assert (first.trial, first.x_m, first.yaw_rad, first.v_mps) == pytest.approx(
        ("t", 1.0, 0.5, 0.2)
    )
    assert all(stream == keys.ODOM for stream, _ in ticks)


def test_commands_of_the_trial_go_out_as_twist_and_its_end_stops_the_robot(node):
    node.on_trial_start(trial_start(robot="robot1", trial="t"))
    cmd = VelocityCommand(robot="robot1", trial="t", tick=0, v_mps=0.3, w_radps=-0.1)
    assert twist_of(node.on_cmd_vel(cmd)) == (0.3, -0.1)
    other = VelocityCommand(robot="robot1", trial="old", tick=0, v_mps=0.3, w_radps=0.0)
    assert node.on_cmd_vel(other) == []
    end = TrialEnd(robot="robot1", trial="t", status=Status.SUCCEEDED, message="")
    assert twist_of(node.on_trial_end(end)) == (0.0, 0.0)
    assert node.on_cmd_vel(cmd) == []


def test_bad_or_backward_odometry_is_an_error_event(node):
    node.on_trial_start(trial_start(robot="robot1", trial="t"))
    [(stream, err)] = node.on_ros2_odom(cdr.twist_cdr(0.1, 0.1), "odom")
    assert stream == "error/ros2_robot" and err.error == "decode_error"
    node.on_ros2_odom(ros_odom(10.0), "odom")
    [(stream, err)] = node.on_ros2_odom(ros_odom(9.0), "odom")
    assert err.error == "stale_odometry"
    [(_, odom)] = node.on_ros2_odom(ros_odom(10.1), "odom")
    assert odom.tick == 1


def test_rmw_zenoh_form_keys_and_attachments():
    n = Ros2RobotNode("robot1", keys.RMW_ZENOH, "bot1", 3, clock_ns=lambda: 5)
    assert n.ros2_keys()["cmd_vel"].startswith("3/bot1/cmd_vel/geometry_msgs::msg::dds_::Twist_/")
    [(_, sample)] = n.on_trial_start(trial_start(robot="robot1", trial="t"))
    assert sample.attachment[:17] == (1).to_bytes(8, "little") + (5).to_bytes(8, "little") + b"\x10"


def test_a_negative_period_is_refused():
    with pytest.raises(ValueError):
        Ros2RobotNode(period_s=-1)
