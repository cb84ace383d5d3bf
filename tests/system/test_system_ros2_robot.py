"""A ROS 2 robot in the simulator's place (``make up ROS2=robot``), through the real mesh.

The test stands in for a ROS 2 robot behind zenoh-bridge-ros2dds: it speaks only CDR on
``cmd_vel`` (``geometry_msgs/msg/Twist`` in) and ``odom`` (``nav_msgs/msg/Odometry`` out),
moving a unicycle at 10 Hz of ROS time with the latest Twist. The mesh, without its
simulator, fetches Figure 1's fork with it.
"""

from __future__ import annotations

import math
import threading

import pytest

from services.experiment.client import MeshClient
from services.experiment.watch import TrialRequest
from services.mesh.__main__ import wait_alive
from services.mesh.processes import Launcher
from services.ros2 import cdr
from shared import keys
from shared.bus import open_client
from shared.schema import Odometry, Status
from shared.worlds import Worlds
from tests.busutil import free_port

FIG1 = "the fork is in the living room on the right on the table to the right side behind the couch"
DT_S = 0.1


class RosRobot:
    """A unicycle that answers on ROS 2 keys only; one odometry message per Twist received
    (or per second of waiting), stamped with its own 10 Hz clock."""

    def __init__(self, session, x_m: float, y_m: float, yaw_rad: float) -> None:
        self.session = session
        self.x, self.y, self.yaw, self.v, self.w = x_m, y_m, yaw_rad, 0.0, 0.0
        self.t_s, self.twists = 100.0, []  # ROS time need not start at 0
        self._got = threading.Event()
        self._stop = threading.Event()
        self._sub = session.declare_subscriber(keys.ros2dds_key("cmd_vel"), self._on_twist)
        self._pub = session.declare_publisher(keys.ros2dds_key("odom"))
        self._thread = threading.Thread(target=self._run, daemon=True)

    def _on_twist(self, sample) -> None:
        self.v, self.w = cdr.read_twist(sample.payload.to_bytes())
        self.twists.append((self.v, self.w))
        self._got.set()

    def _odometry(self) -> bytes:
        odom = Odometry(
            robot="ros",
            trial="",
            stamp_s=self.t_s,
            tick=0,
            x_m=self.x,
            y_m=self.y,
            yaw_rad=self.yaw,
            v_mps=self.v,
            w_radps=self.w,
        )
        return cdr.odometry_cdr(odom)

    def _run(self) -> None:
        while not self._stop.is_set():
            self._got.clear()
            self._pub.put(self._odometry())
            self._got.wait(1.0)
            mid = self.yaw + self.w * DT_S / 2
            self.x += self.v * math.cos(mid) * DT_S
            self.y += self.v * math.sin(mid) * DT_S
            self.yaw = math.remainder(self.yaw + self.w * DT_S, math.tau)
            self.t_s += DT_S

    def start(self) -> None:
        self._thread.start()

    def close(self) -> None:
        self._stop.set()
        self._thread.join(5)
        self._sub.undeclare()
        self._pub.undeclare()


@pytest.fixture(scope="module")
def mesh(tmp_path_factory):
    run_dir = tmp_path_factory.mktemp("ros2robot")
    router = f"tcp/127.0.0.1:{free_port()}"
    launcher = Launcher(
        router,
        run_dir=run_dir,
        recordings=run_dir / "rec",
        scenario="fork",
        extra=("ros2_robot",),
        without=("simulator",),
    )
    assert "simulator" not in launcher.expected() and "ros2_robot" in launcher.expected()
    launcher.start()
    try:
        alive = wait_alive(router, launcher.expected(), timeout_s=60)
        assert set(launcher.expected()) <= alive, launcher.dead()
        yield router
        assert not launcher.dead(), f"a service died: {launcher.dead()}"
    finally:
        launcher.stop()


def test_the_mesh_fetches_with_a_ros2_robot_in_the_simulators_place(mesh):
    world = Worlds().load_default()
    spec = world.robot
    session = open_client(router=mesh)
    robot = RosRobot(session, spec.start_x_m, spec.start_y_m, spec.start_yaw_rad)
    client = MeshClient(session, "robot1", "two_room_home")
    try:
        robot.start()
        rec = client.run(TrialRequest(id="fig1-ros2-robot", scenario="fork", text=FIG1), 120)
    finally:
        client.close()
        robot.close()
        session.close()
    assert rec.status == Status.SUCCEEDED and rec.success, rec.message
    assert (rec.target_room, rec.target_furniture) == ("living_room", "sofa_table")
    assert rec.path_length_m > 3.0
    # the robot went where its own odometry says, and the mesh recorded that pose
    assert (rec.final_pose.x_m, rec.final_pose.y_m) == pytest.approx((robot.x, robot.y), abs=0.2)
    assert len(robot.twists) > 30 and any(v > 0.1 for v, _ in robot.twists)
    assert robot.twists[-1] == (0.0, 0.0)  # the trial's end stops the robot
