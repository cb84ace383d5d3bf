"""The ROS 2 bridge node: one robot's ``cmd_vel`` and ``odom`` to and from ROS 2 CDR.

ROS 2 side (keys outside ``fetch/``, in the key form of zenoh-bridge-ros2dds or of rmw_zenoh;
``shared.keys.ros_key``):

* ``cmd_vel`` in (``geometry_msgs/msg/Twist``): a ``VelocityCommand`` for the robot's current
  trial, answering the last odometry tick the bridge saw. On the lock-step simulator each
  Twist so advances the robot one tick (0.1 s of simulated time); on the real-time one
  (``--realtime``) it is the command of the next 0.5 s. Between trials a Twist moves nothing
  and is reported once, as is a payload that is not CDR of a Twist (an error event on
  ``fetch/<robot>/error/ros2``); the bridge keeps running.
* ``odom`` out (``nav_msgs/msg/Odometry``): every odometry sample of the robot.
* ``instruction`` out (``std_msgs/msg/String``): the text of each trial as it starts.

The CDR translation is :mod:`services.ros2.cdr`; :class:`Ros2Topics` (keys, samples and
rmw_zenoh's attachment) is shared with the robot role (:mod:`services.ros2.robot`).
"""

from __future__ import annotations

import hashlib
import struct
import time
from collections.abc import Callable

from services.ros2 import cdr
from shared import keys
from shared.errors import DecodeError
from shared.node import Node, Out, Ros2Sample
from shared.schema import Odometry, TrialEnd, TrialStart, VelocityCommand

GID_BYTES = 16  # RMW_GID_STORAGE_SIZE since Iron (Humble's is 24)
HUMBLE_GID_BYTES = 24


def rmw_zenoh_attachment(sequence: int, stamp_ns: int, gid: bytes) -> bytes:
    """The attachment rmw_zenoh reads with each sample, in Zenoh's serialization format as
    zenoh-cpp's ``ext::Serializer`` writes rmw_zenoh's ``AttachmentData``: the publisher's
    sequence number and source timestamp (nanoseconds) as little-endian int64, then its
    gid as a sequence (its length, 16 or Humble's 24, as a one-byte LEB128, then the bytes)."""
    if len(gid) not in (GID_BYTES, HUMBLE_GID_BYTES):
        raise ValueError(
            f"a gid has {GID_BYTES} bytes ({HUMBLE_GID_BYTES} on Humble), got {len(gid)}"
        )
    return struct.pack("<qqB", sequence, stamp_ns, len(gid)) + gid


class Ros2Topics:
    """The ROS 2 topics of a node for one robot: their keys in one key form, and samples
    (with rmw_zenoh's attachment when that is the form). In rmw_zenoh's form the node
    publishes with the type hash of Iron and later (Humble's rmw_zenoh writes
    ``TypeHashNotSupported`` there: ``humble=True``) and subscribes with ``*`` in its place,
    so it hears publishers of either."""

    ROS_TYPES: dict[str, str] = {}
    ROS_INPUTS: frozenset[str] = frozenset()

    def __init__(
        self,
        robot: str,
        form: str,
        namespace: str,
        domain: int,
        clock_ns: Callable[[], int],
        humble: bool = False,
    ) -> None:
        keys.key(robot, keys.ODOM)  # a valid robot id
        self.robot, self.form = robot, form
        self._gid_bytes = HUMBLE_GID_BYTES if humble else GID_BYTES

        def hash_part(topic: str, ros_type: str) -> str:
            if topic in self.ROS_INPUTS:
                return keys.ANY_TYPE_HASH
            return keys.NO_TYPE_HASH if humble else cdr.type_hash(ros_type)

        self._keys = {
            topic: keys.ros_key(form, topic, t, hash_part(topic, t), domain, namespace)
            for topic, t in self.ROS_TYPES.items()
        }
        self._clock_ns = clock_ns
        self._sequence: dict[str, int] = {}

    def ros2_keys(self) -> dict[str, str]:
        return dict(self._keys)

    def _sample(self, topic: str, payload: bytes) -> Ros2Sample:
        if self.form != keys.RMW_ZENOH:
            return Ros2Sample(payload=payload)
        seq = self._sequence[topic] = self._sequence.get(topic, 0) + 1
        gid = hashlib.sha256(self._keys[topic].encode()).digest()[: self._gid_bytes]
        return Ros2Sample(
            payload=payload, attachment=rmw_zenoh_attachment(seq, self._clock_ns(), gid)
        )


class Ros2BridgeNode(Ros2Topics, Node):
    id = "ros2"
    ROS_TYPES = {"cmd_vel": cdr.TWIST, "odom": cdr.ODOMETRY, "instruction": cdr.STRING}
    ROS_INPUTS = frozenset({"cmd_vel"})

    def __init__(
        self,
        robot: str = "robot1",
        form: str = keys.ROS2DDS,
        namespace: str = "",
        domain: int = 0,
        clock_ns: Callable[[], int] = time.time_ns,
        humble: bool = False,
    ) -> None:
        Node.__init__(self)
        Ros2Topics.__init__(self, robot, form, namespace, domain, clock_ns, humble)
        self.trial: str | None = None  # the robot's current trial, from its odometry
        self.tick = 0
        self.stamp_s = 0.0
        self._told_idle = False

    # --- fetch side -------------------------------------------------------------------------
    def on_trial_start(self, msg: TrialStart) -> list[Out]:
        if msg.robot != self.robot:
            return []
        self.trial, self.tick, self.stamp_s, self._told_idle = msg.trial, 0, msg.stamp_s, False
        return [("instruction", self._sample("instruction", cdr.string_cdr(msg.text)))]

    def on_trial_end(self, msg: TrialEnd) -> list[Out]:
        if msg.robot == self.robot and msg.trial == self.trial:
            self.trial, self._told_idle = None, False
        return []

    def on_odom(self, msg: Odometry) -> list[Out]:
        if msg.robot != self.robot:
            return []
        self.trial, self.tick, self.stamp_s = msg.trial, msg.tick, msg.stamp_s
        return [("odom", self._sample("odom", cdr.odometry_cdr(msg)))]

    # --- ROS 2 side -------------------------------------------------------------------------
    def on_ros2_cmd_vel(self, payload: bytes, key_expr: str) -> list[Out]:
        try:
            v, w = cdr.read_twist(payload, key_expr)
        except DecodeError as exc:
            return [self.error(self.robot, key_expr, "decode_error", str(exc), self.trial or "")]
        if self.trial is None:
            if self._told_idle:
                return []
            self._told_idle = True
            return [
                self.error(
                    self.robot,
                    key_expr,
                    "no_trial",
                    f"robot {self.robot!r} has no trial running: a Twist moves it only during "
                    "one (further ones are dropped without a word until then)",
                )
            ]
        cmd = VelocityCommand(
            robot=self.robot,
            trial=self.trial,
            stamp_s=self.stamp_s,
            tick=self.tick,
            v_mps=v,
            w_radps=w,
        )
        return [(keys.CMD_VEL, cmd)]
