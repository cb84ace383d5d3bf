"""The ROS 2 robot node: a ROS 2 robot in the simulator's place.

The planner's ``cmd_vel`` goes out as ``geometry_msgs/msg/Twist`` on the robot's ROS 2
``cmd_vel`` topic, and the robot's ``nav_msgs/msg/Odometry`` on ``odom`` comes in as the
mesh's ``odom`` (the pose, the body twist and the header stamp, in the same units and
frames as :mod:`services.ros2.cdr` writes them). The odometry's frame must be the home's
world frame: localise the robot in the home's map (or start it at the scenario's start pose
with its odometry reset there).

During a trial (from ``trial/start`` to ``trial/end`` of this robot) every odometry message
at least ``period_s`` of ROS time after the last one forwarded becomes the next tick: tick 0
is the first, and ``stamp_s`` counts the ROS time from it. Between trials the odometry is not
forwarded, and a trial's start and end each send a zero Twist (the robot stands). Payloads
that are not CDR of an Odometry, or that go back in time, are reported on
``fetch/<robot>/error/ros2_robot``; the node keeps running.
"""

from __future__ import annotations

import time
from collections.abc import Callable

from services.ros2 import cdr
from services.ros2.node import Ros2Topics
from shared import keys
from shared.errors import DecodeError
from shared.node import Node, Out
from shared.schema import Odometry, TrialEnd, TrialStart, VelocityCommand

EPS_S = 1e-6


class Ros2RobotNode(Ros2Topics, Node):
    id = "ros2_robot"
    ROS_TYPES = {"cmd_vel": cdr.TWIST, "odom": cdr.ODOMETRY}
    ROS_INPUTS = frozenset({"odom"})

    def __init__(
        self,
        robot: str = "robot1",
        form: str = keys.ROS2DDS,
        namespace: str = "",
        domain: int = 0,
        period_s: float = 0.1,
        clock_ns: Callable[[], int] = time.time_ns,
        humble: bool = False,
    ) -> None:
        Node.__init__(self)
        Ros2Topics.__init__(self, robot, form, namespace, domain, clock_ns, humble)
        if not period_s >= 0:
            raise ValueError(f"the odometry period must be >= 0 s, got {period_s}")
        self.period_s = period_s
        self.trial: str | None = None
        self.tick = -1
        self.t0_s = self.last_s = 0.0

    def on_trial_start(self, msg: TrialStart) -> list[Out]:
        if msg.robot != self.robot:
            return []
        self.trial, self.tick = msg.trial, -1
        return [self._twist(0.0, 0.0)]

    def on_trial_end(self, msg: TrialEnd) -> list[Out]:
        if msg.robot != self.robot or msg.trial != self.trial:
            return []
        self.trial = None
        return [self._twist(0.0, 0.0)]

    def on_cmd_vel(self, msg: VelocityCommand) -> list[Out]:
        if msg.robot != self.robot or msg.trial != self.trial:
            return []
        return [self._twist(msg.v_mps, msg.w_radps)]

    def on_ros2_odom(self, payload: bytes, key_expr: str) -> list[Out]:
        try:
            odom = cdr.read_odometry(payload, key_expr)
        except DecodeError as exc:
            return [self.error(self.robot, key_expr, "decode_error", str(exc), self.trial or "")]
        if self.trial is None:
            return []
        if self.tick >= 0:
            if odom.stamp_s < self.last_s:
                return [
                    self.error(
                        self.robot,
                        key_expr,
                        "stale_odometry",
                        f"stamp {odom.stamp_s:.3f} s is before the last one, {self.last_s:.3f} s",
                        self.trial,
                    )
                ]
            if odom.stamp_s - self.last_s < self.period_s - EPS_S:
                return []
        else:
            self.t0_s = odom.stamp_s
        self.tick += 1
        self.last_s = odom.stamp_s
        out = Odometry(
            robot=self.robot,
            trial=self.trial,
            stamp_s=round(odom.stamp_s - self.t0_s, 9),
            tick=self.tick,
            x_m=odom.x_m,
            y_m=odom.y_m,
            yaw_rad=odom.yaw_rad,
            v_mps=odom.v_mps,
            w_radps=odom.w_radps,
        )
        return [(keys.ODOM, out)]

    def _twist(self, v: float, w: float) -> Out:
        return ("cmd_vel", self._sample("cmd_vel", cdr.twist_cdr(v, w)))
