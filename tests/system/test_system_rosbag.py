"""``make rosbag``: a whole fetch's recording, written by the real recorder, exported as a
ROS 2 bag and read back with rosbags."""

from __future__ import annotations

import subprocess
import sys

import pytest
from rosbags.highlevel import AnyReader
from rosbags.rosbag2 import Reader

from services.experiment.inprocess import InMemoryMesh
from services.experiment.watch import TrialRequest
from services.ros2 import cdr
from services.ros2.recording import read_samples
from shared import keys
from shared.codec import decode
from shared.schema import Odometry, Status, VelocityCommand
from shared.worlds import Worlds
from tests.busutil import REPO

FIG1 = "the fork is in the living room on the right on the table to the right side behind the couch"


@pytest.fixture(scope="module")
def recording(tmp_path_factory):
    out = tmp_path_factory.mktemp("rec")
    mesh = InMemoryMesh(Worlds(), recordings=out)
    try:
        rec = mesh.run(TrialRequest(id="fig1-bag", scenario="fork", text=FIG1))
    finally:
        mesh.close()
    assert rec.status == Status.SUCCEEDED and rec.recording
    return rec.recording


def export(recording, out, *extra) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "services.ros2.bag", str(recording), str(out), *extra],
        cwd=REPO,
        capture_output=True,
        text=True,
        timeout=120,
    )


def recorded(recording, stream, cls):
    return [
        decode(s.payload, cls)
        for s in read_samples(recording)
        if s.key == keys.key("robot1", stream)
    ]


@pytest.mark.parametrize("storage", ["sqlite3", "mcap"])
def test_the_bag_holds_the_trial_cmd_vel_odom_and_instruction(recording, tmp_path, storage):
    out = tmp_path / "bag"
    done = export(recording, out, "--storage", storage)
    assert done.returncode == 0, done.stderr
    assert "/cmd_vel" in done.stdout and "0 samples left out" in done.stdout
    odom = recorded(recording, keys.ODOM, Odometry)
    cmds = recorded(recording, keys.CMD_VEL, VelocityCommand)
    assert len(odom) > 50 and len(cmds) > 50

    with Reader(out) as bag:  # rosbag2 metadata as ros2 bag reads it
        types = {c.topic: c.msgtype for c in bag.connections}
        hashes = {c.topic: c.digest for c in bag.connections}
    assert types == {
        "/cmd_vel": "geometry_msgs/msg/Twist",
        "/odom": "nav_msgs/msg/Odometry",
        "/instruction": "std_msgs/msg/String",
    }
    assert hashes["/cmd_vel"] == cdr.type_hash(cdr.TWIST)

    with AnyReader([out], default_typestore=cdr.STORE) as bag:
        got: dict[str, list] = {"/cmd_vel": [], "/odom": [], "/instruction": []}
        for conn, stamp_ns, raw in bag.messages():
            got[conn.topic].append((stamp_ns, bag.deserialize(raw, conn.msgtype)))
    assert [m.data for _, m in got["/instruction"]] == [FIG1]
    assert len(got["/odom"]) == len(odom) and len(got["/cmd_vel"]) == len(cmds)
    for (stamp_ns, msg), o in zip(got["/odom"], odom, strict=True):
        assert stamp_ns == round(o.stamp_s * 1e9)
        p, q = msg.pose.pose.position, msg.pose.pose.orientation
        assert (p.x, p.y) == (o.x_m, o.y_m)
        assert cdr.quaternion_yaw(q.x, q.y, q.z, q.w) == pytest.approx(o.yaw_rad, abs=1e-9)
        assert msg.twist.twist.linear.x == o.v_mps
    for (stamp_ns, msg), c in zip(got["/cmd_vel"], cmds, strict=True):
        assert stamp_ns == round(c.stamp_s * 1e9)
        assert (msg.linear.x, msg.angular.z) == (c.v_mps, c.w_radps)
    assert got["/odom"][-1][0] > 5e9  # simulated seconds of the whole fetch


def test_bad_exports_say_why_and_write_nothing(recording, tmp_path):
    (tmp_path / "taken").mkdir()
    done = export(recording, tmp_path / "taken")
    assert done.returncode == 1 and "exists" in done.stderr and "Traceback" not in done.stderr
    junk = tmp_path / "junk.rrd"
    junk.write_bytes(b"not a recording")
    done = export(junk, tmp_path / "out")
    assert done.returncode == 1 and "not a Rerun recording" in done.stderr
    assert "Traceback" not in done.stderr and not (tmp_path / "out").exists()
    done = export(tmp_path / "missing.rrd", tmp_path / "out2")
    assert done.returncode == 1 and "no recording" in done.stderr
