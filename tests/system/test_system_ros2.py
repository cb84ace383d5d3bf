"""The ROS 2 bridge on the real mesh: a router, the six services and two bridge processes.

A test here plays the ROS 2 side as zenoh-bridge-ros2dds or rmw_zenoh would: it publishes
``geometry_msgs/msg/Twist`` CDR on the bridge's ``cmd_vel`` key and reads
``nav_msgs/msg/Odometry`` CDR back on its ``odom`` key, while the simulator moves the robot.
A trial started without a description (a bare TrialStart) leaves the planner idle, so the
Twists alone drive the robot.
"""

from __future__ import annotations

import math
import threading
import time

import pytest
import zenoh

from services.mesh.__main__ import wait_alive
from services.mesh.processes import Launcher
from services.ros2 import cdr
from shared import keys
from shared.bus import open_client
from shared.codec import decode, encode
from shared.schema import ErrorEvent, VelocityCommand
from tests.busutil import Collector, free_port, start_process, stop_process, wait_for
from tests.factories import trial_start

RMW_ROBOT, RMW_DOMAIN = "rosbot", 7


@pytest.fixture(scope="module")
def mesh(tmp_path_factory):
    run_dir = tmp_path_factory.mktemp("ros2mesh")
    router = f"tcp/127.0.0.1:{free_port()}"
    launcher = Launcher(
        router, run_dir=run_dir, recordings=run_dir / "rec", scenario="fork", extra=("ros2",)
    )
    assert "ros2" in launcher.expected()
    launcher.start()
    rmw = None
    try:
        alive = wait_alive(router, launcher.expected(), timeout_s=60)
        assert set(launcher.expected()) <= alive, launcher.dead()
        rmw = start_process(
            [
                "-m",
                "services.ros2",
                "--router",
                router,
                "--robot",
                RMW_ROBOT,
                "--key-form",
                "rmw_zenoh",
                "--domain",
                str(RMW_DOMAIN),
            ],
            run_dir / "ros2_rmw.log",
        )
        yield router
        assert not launcher.dead(), f"a service died: {launcher.dead()}"
        assert rmw.poll() is None, (run_dir / "ros2_rmw.log").read_text()
    finally:
        if rmw is not None:
            stop_process(rmw)
        launcher.stop()


@pytest.fixture()
def session(mesh):
    s = open_client(router=mesh)
    yield s
    s.close()


class RosSide:
    """Odometry CDR (and its attachments) on one key, as a ROS 2 subscriber would get it."""

    def __init__(self, session: zenoh.Session, odom_key: str) -> None:
        self.samples: list[tuple[bytes, bytes | None]] = []
        self._lock = threading.Lock()
        self._sub = session.declare_subscriber(odom_key, self._on)
        time.sleep(0.3)

    def _on(self, sample: zenoh.Sample) -> None:
        att = sample.attachment.to_bytes() if sample.attachment is not None else None
        with self._lock:
            self.samples.append((sample.payload.to_bytes(), att))

    def count(self) -> int:
        with self._lock:
            return len(self.samples)

    def odometry(self) -> list[cdr.RosOdometry]:
        with self._lock:
            return [cdr.read_odometry(p) for p, _ in self.samples]

    def close(self) -> None:
        self._sub.undeclare()


def drive(session, ros: RosSide, cmd_key: str, twists: list[tuple[float, float]]) -> None:
    """Publish each Twist once the odometry of the previous one is back (lock-step)."""
    for v, w in twists:
        seen = ros.count()
        session.put(cmd_key, cdr.twist_cdr(v, w))
        assert wait_for(lambda seen=seen: ros.count() > seen, 10), "no odometry came back"


def check_driven(odom: list[cdr.RosOdometry], forward: int, turning: int) -> None:
    start = odom[0]
    assert (start.frame_id, start.child_frame_id) == ("odom", "base_link")
    assert start.stamp_s == 0.0
    straight = odom[forward]
    dx, dy = straight.x_m - start.x_m, straight.y_m - start.y_m
    travelled = math.hypot(dx, dy)
    # 0.3 m/s for `forward` ticks of 0.1 s, along the start heading
    assert travelled == pytest.approx(0.3 * 0.1 * forward, rel=0.25)
    along = dx * math.cos(start.yaw_rad) + dy * math.sin(start.yaw_rad)
    assert along > 0.95 * travelled
    assert straight.v_mps == pytest.approx(0.3, abs=0.05)
    assert straight.stamp_s == pytest.approx(0.1 * forward)
    end = odom[forward + turning]
    turned = math.remainder(end.yaw_rad - straight.yaw_rad, math.tau)
    assert turned == pytest.approx(0.5 * 0.1 * turning, rel=0.25)  # counter-clockwise
    assert end.w_radps == pytest.approx(0.5, abs=0.1)


def test_twist_on_the_ros2dds_key_drives_the_robot_and_odometry_comes_back(session):
    robot = "robot1"  # the bridge `make up ROS2=1` starts: zenoh-bridge-ros2dds keys
    cmd_key, odom_key = keys.ros2dds_key("cmd_vel"), keys.ros2dds_key("odom")
    assert (cmd_key, odom_key) == ("cmd_vel", "odom")
    errors = Collector(session, keys.error_key(robot, "ros2"))
    commands = Collector(session, keys.key(robot, keys.CMD_VEL))
    told = Collector(session, keys.ros2dds_key("instruction"))
    ros = RosSide(session, odom_key)
    try:
        session.put(cmd_key, cdr.twist_cdr(0.3, 0.0))  # no trial yet: reported, moves nothing
        assert wait_for(lambda: errors.samples, 10)
        assert decode(errors.samples[0][1], ErrorEvent).error == "no_trial"
        start = trial_start("driven over ROS 2", robot=robot, trial="ros2dds-teleop")
        session.put(keys.key(robot, keys.TRIAL_START), encode(start))
        assert wait_for(lambda: ros.count() >= 1, 15), "no odometry of the trial's start"
        assert wait_for(lambda: told.samples, 5)
        assert cdr.read_string(told.samples[0][1]) == "driven over ROS 2"

        session.put(cmd_key, b"\x00\x01\x00\x00 not a twist")  # bad CDR: an error, no crash
        assert wait_for(lambda: len(errors.samples) >= 2, 10)
        bad = decode(errors.samples[1][1], ErrorEvent)
        assert (bad.error, bad.key) == ("decode_error", "cmd_vel")
        assert "geometry_msgs/msg/Twist" in bad.detail

        drive(session, ros, cmd_key, [(0.3, 0.0)] * 20 + [(0.0, 0.5)] * 10)
        check_driven(ros.odometry(), 20, 10)
        cmds = [decode(p, VelocityCommand) for _, p in commands.samples]
        assert [(c.v_mps, c.w_radps) for c in cmds[:2]] == [(0.3, 0.0), (0.3, 0.0)]
        assert [c.tick for c in cmds[:3]] == [0, 1, 2]  # each answers the tick it saw
        assert {c.trial for c in cmds} == {"ros2dds-teleop"}
    finally:
        for c in (errors, commands, told, ros):
            c.close()


def test_twist_on_the_rmw_zenoh_key_drives_the_robot_and_odometry_comes_back(session):
    twist_hash = "RIHS01_9c45bf16fe0983d80e3cfe750d6835843d265a9a6c46bd2e609fcddde6fb8d2a"
    cmd_key = keys.rmw_zenoh_key("cmd_vel", cdr.TWIST, twist_hash, RMW_DOMAIN)
    assert cmd_key == f"{RMW_DOMAIN}/cmd_vel/geometry_msgs::msg::dds_::Twist_/{twist_hash}"
    odom_key = keys.rmw_zenoh_key("odom", cdr.ODOMETRY, cdr.type_hash(cdr.ODOMETRY), RMW_DOMAIN)
    ros = RosSide(session, odom_key)
    try:
        start = trial_start("driven over rmw_zenoh", robot=RMW_ROBOT, trial="rmw-teleop")
        deadline = time.monotonic() + 30  # the bridge process may still be subscribing
        while ros.count() == 0 and time.monotonic() < deadline:
            session.put(keys.key(RMW_ROBOT, keys.TRIAL_START), encode(start))
            wait_for(lambda: ros.count() > 0, 2)
        assert ros.count() >= 1, "no odometry on the rmw_zenoh key"
        drive(session, ros, cmd_key, [(0.3, 0.0)] * 20 + [(0.0, 0.5)] * 10)
        odom = ros.odometry()
        last_start = max(i for i, o in enumerate(odom) if o.stamp_s == 0.0)
        check_driven(odom[last_start:], 20, 10)
        # Humble's rmw_zenoh writes no type hash; the bridge hears that key form too
        humble_key = keys.rmw_zenoh_key("cmd_vel", cdr.TWIST, keys.NO_TYPE_HASH, RMW_DOMAIN)
        before = ros.odometry()[-1]
        drive(session, ros, humble_key, [(0.3, 0.0)] * 5)
        after = ros.odometry()[-1]
        assert math.hypot(after.x_m - before.x_m, after.y_m - before.y_m) > 0.05
        # each sample carries rmw_zenoh's attachment: sequence number, source time, gid
        atts = [a for _, a in ros.samples]
        assert all(a is not None and len(a) == 33 for a in atts)
        seqs = [int.from_bytes(a[:8], "little", signed=True) for a in atts]
        assert seqs == list(range(seqs[0], seqs[0] + len(seqs)))
        assert len({a[16:] for a in atts}) == 1  # one publisher: one gid (a 16-byte sequence)
    finally:
        ros.close()
