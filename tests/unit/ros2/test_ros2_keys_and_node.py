"""The ROS 2 key forms, the graph file's ROS 2 topics, and the bridge node's logic."""

from __future__ import annotations

import pytest
import zenoh
import zenoh.ext as ze

from services.ros2 import cdr
from services.ros2.node import Ros2BridgeNode, rmw_zenoh_attachment
from shared import keys
from shared.errors import GraphFileError, UndeclaredKey
from shared.graph import load_graph
from shared.node import Ros2Sample, check_handlers, checked, dispatch_ros2, ros2_ready
from shared.schema import ErrorEvent, Status, TrialEnd, VelocityCommand
from tests.factories import odometry, trial_start

TWIST_HASH = "RIHS01_9c45bf16fe0983d80e3cfe750d6835843d265a9a6c46bd2e609fcddde6fb8d2a"


def test_ros2dds_keys_are_the_topic_name_under_the_namespace():
    assert keys.ros2dds_key("cmd_vel") == "cmd_vel"
    assert keys.ros2dds_key("/cmd_vel") == "cmd_vel"
    assert keys.ros2dds_key("cmd_vel", "/bot1") == "bot1/cmd_vel"
    assert keys.ros2dds_key("odom", "fleet/bot1/") == "fleet/bot1/odom"


def test_rmw_zenoh_keys_are_domain_name_type_and_hash():
    assert (
        keys.rmw_zenoh_key("cmd_vel", cdr.TWIST, TWIST_HASH)
        == f"0/cmd_vel/geometry_msgs::msg::dds_::Twist_/{TWIST_HASH}"
    )
    odom = keys.rmw_zenoh_key("odom", cdr.ODOMETRY, cdr.type_hash(cdr.ODOMETRY), 42, "/bot1")
    assert odom.startswith("42/bot1/odom/nav_msgs::msg::dds_::Odometry_/RIHS01_")


def test_rmw_zenoh_inputs_hear_every_distribution_and_humble_outputs_have_no_hash():
    jazzy = Ros2BridgeNode(form=keys.RMW_ZENOH).ros2_keys()
    assert jazzy["cmd_vel"] == "0/cmd_vel/geometry_msgs::msg::dds_::Twist_/*"
    assert jazzy["odom"].endswith("/" + cdr.type_hash(cdr.ODOMETRY))
    humble = Ros2BridgeNode(form=keys.RMW_ZENOH, humble=True).ros2_keys()
    assert humble["odom"] == "0/odom/nav_msgs::msg::dds_::Odometry_/TypeHashNotSupported"
    assert Ros2BridgeNode(form=keys.ROS2DDS, humble=True).ros2_keys()["odom"] == "odom"


@pytest.mark.parametrize(
    "call",
    [
        lambda: keys.ros2dds_key("cmd vel"),
        lambda: keys.ros2dds_key("1cmd"),
        lambda: keys.ros2dds_key("cmd_vel", "bot*"),
        lambda: keys.ros2dds_key(""),
        lambda: keys.rmw_zenoh_key("cmd_vel", cdr.TWIST, "RIHS01_xyz"),
        lambda: keys.rmw_zenoh_key("cmd_vel", "Twist", TWIST_HASH),
        lambda: keys.rmw_zenoh_key("cmd_vel", cdr.TWIST, TWIST_HASH, domain=-1),
        lambda: keys.ros_key("zenoh_ros1", "cmd_vel", cdr.TWIST, TWIST_HASH),
    ],
)
def test_bad_names_are_refused(call):
    with pytest.raises(ValueError):
        call()


def test_the_graph_declares_the_bridge_and_its_ros2_topics():
    spec = load_graph().node("ros2")
    assert not spec.launch
    assert spec.ros2_inputs == {"cmd_vel": cdr.TWIST}
    assert spec.ros2_outputs == {"odom": cdr.ODOMETRY, "instruction": cdr.STRING}
    assert spec.outputs == {"cmd_vel": "VelocityCommand"}
    check_handlers(spec, Ros2BridgeNode())


def test_a_bad_ros2_section_is_a_graph_file_error(tmp_path):
    graph = tmp_path / "graph.yaml"
    graph.write_text(
        "format: fetch-graph/1\nnodes:\n  - id: x\n    ros2:\n      inputs:\n"
        "        cmd_vel: Twist\n"
    )
    with pytest.raises(GraphFileError, match=r"ros2\.inputs\.cmd_vel"):
        load_graph(graph)


def bridge(form=keys.ROS2DDS) -> Ros2BridgeNode:
    return Ros2BridgeNode("robot1", form, clock_ns=lambda: 123)


def test_a_twist_answers_the_last_odometry_tick_of_the_trial():
    node = bridge()
    node.on_trial_start(trial_start(robot="robot1", trial="t7"))
    node.on_odom(odometry(5, 1.0, 2.0, 0.3, robot="robot1", trial="t7"))
    out = node.on_ros2_cmd_vel(cdr.twist_cdr(0.4, -0.2), "cmd_vel")
    assert out == [
        (
            "cmd_vel",
            VelocityCommand(
                robot="robot1", trial="t7", stamp_s=0.5, tick=5, v_mps=0.4, w_radps=-0.2
            ),
        )
    ]


def test_odometry_and_the_instruction_go_out_as_cdr_of_this_robot_only():
    node = bridge()
    [(topic, sample)] = node.on_trial_start(trial_start("go", robot="robot1", trial="t"))
    assert topic == "instruction" and cdr.read_string(sample.payload) == "go"
    assert node.on_odom(odometry(0, robot="robot2", trial="x")) == []
    [(topic, sample)] = node.on_odom(odometry(3, 4.0, 5.0, 1.0, robot="robot1", trial="t"))
    assert topic == "odom" and sample.attachment is None
    assert cdr.read_odometry(sample.payload).x_m == 4.0


def test_twists_between_trials_are_reported_once():
    node = bridge()
    [(stream, err)] = node.on_ros2_cmd_vel(cdr.twist_cdr(0.1, 0.0), "cmd_vel")
    assert stream == "error/ros2" and err.error == "no_trial"
    assert node.on_ros2_cmd_vel(cdr.twist_cdr(0.1, 0.0), "cmd_vel") == []
    node.on_odom(odometry(0, robot="robot1", trial="t"))
    node.on_trial_end(TrialEnd(robot="robot1", trial="t", status=Status.SUCCEEDED, message=""))
    [(_, err)] = node.on_ros2_cmd_vel(cdr.twist_cdr(0.1, 0.0), "cmd_vel")
    assert err.error == "no_trial"


def test_bad_cdr_becomes_an_error_event_and_the_bridge_goes_on():
    node = bridge()
    spec = load_graph().node("ros2")
    node.on_odom(odometry(0, robot="robot1", trial="t"))
    [(stream, err)] = dispatch_ros2(spec, node, "cmd_vel", "cmd_vel", b"\x00\x01\x00\x00 junk")
    assert stream == "error/ros2" and isinstance(err, ErrorEvent)
    assert err.error == "decode_error" and "geometry_msgs/msg/Twist" in err.detail
    [(stream, _)] = dispatch_ros2(spec, node, "cmd_vel", "cmd_vel", cdr.twist_cdr(0.1, 0.0))
    assert stream == "cmd_vel"


def test_the_runtime_check_sends_declared_ros2_topics_to_their_keys():
    node = bridge(keys.RMW_ZENOH)
    spec = load_graph().node("ros2")
    outs = [*node.on_odom(odometry(1, robot="robot1", trial="t")), ("tf", Ros2Sample(payload=b"x"))]
    ready, errors = ros2_ready(spec, node, outs)
    assert [k for k, _, _ in ready] == [node.ros2_keys()["odom"]]
    assert ready[0][2] == rmw_zenoh_attachment(1, 123, ready[0][2][17:])
    [(stream, err)] = errors
    assert stream == "error/ros2" and err.error == "undeclared_output" and "'tf'" in err.detail
    assert checked(spec, node, outs) == []  # not fetch-bus messages


def test_a_node_without_keys_for_its_ros2_topics_is_refused():
    class Keyless(Ros2BridgeNode):
        def ros2_keys(self):
            return {"cmd_vel": "cmd_vel"}

    with pytest.raises(UndeclaredKey, match="odom"):
        check_handlers(load_graph().node("ros2"), Keyless())


def test_rmw_zenoh_attachment_is_what_the_zenoh_serializer_writes():
    gid = bytes(range(16))
    att = rmw_zenoh_attachment(3, 1_700_000_000_123_456_789, gid)
    # int64, int64, then the gid as a sequence, as rmw_zenoh's AttachmentData is written
    want = ze.z_serialize((ze.Int64(3), ze.Int64(1_700_000_000_123_456_789), gid)).to_bytes()
    assert att == want and len(att) == 33
    seq, stamp, back = ze.z_deserialize(tuple[ze.Int64, ze.Int64, bytes], zenoh.ZBytes(att))
    assert (int(seq), int(stamp), back) == (3, 1_700_000_000_123_456_789, gid)
    humble = Ros2BridgeNode(form=keys.RMW_ZENOH, humble=True)
    [(_, sample)] = humble.on_odom(odometry(0, robot="robot1", trial="t"))
    assert sample.attachment[16] == 24 and len(sample.attachment) == 16 + 1 + 24
    with pytest.raises(ValueError):
        rmw_zenoh_attachment(1, 1, b"short")
