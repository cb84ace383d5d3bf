"""ROS 2 messages of the bridge and the bag export, to and from CDR (pure; no Zenoh).

The message definitions, the CDR encoding and the RIHS01 type hashes all come from the
``rosbags`` package (its ROS 2 Jazzy type store; these three types are the same in Humble):
a re-implementation of CDR alignment and of the type-description hash would be code to get
wrong, and rosbags is what the bag writer uses anyway.

Units and frames follow REP 103 and REP 105, which the project's world frame already
matches (x east, y north, yaw counter-clockwise from east, metres, radians, seconds):

* ``geometry_msgs/msg/Twist`` <-> ``VelocityCommand``: ``linear.x`` is ``v_mps`` (m/s,
  forward), ``angular.z`` is ``w_radps`` (rad/s, to the left); a differential drive has no
  other component, so the others are sent as 0 and ignored when read.
* ``nav_msgs/msg/Odometry`` <- ``Odometry``: the pose of ``base_link`` in the ``odom`` frame
  (the world frame), its orientation the quaternion of the yaw about z; the twist in
  ``base_link`` (``linear.x`` = ``v_mps``, ``angular.z`` = ``w_radps``); covariances zero
  (the simulator's pose is ground truth); the header stamp is the trial's simulated time.
* ``std_msgs/msg/String``: the instruction's text.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from rosbags.serde import SerdeError
from rosbags.typesys import Stores, get_typestore

from shared.errors import DecodeError
from shared.schema import Odometry

TWIST = "geometry_msgs/msg/Twist"
ODOMETRY = "nav_msgs/msg/Odometry"
STRING = "std_msgs/msg/String"
ODOM_FRAME, BASE_FRAME = "odom", "base_link"
MAX_STRING_BYTES = 64 * 1024  # an instruction is at most 2,000 characters

STORE = get_typestore(Stores.ROS2_JAZZY)
_T = STORE.types


def type_hash(ros_type: str) -> str:
    """The RIHS01 type hash of ``ros_type`` (``RIHS01_<64 hex>``), as ROS 2 computes it."""
    return STORE.hash_rihs01(ros_type)


def message_definition(ros_type: str) -> str:
    """The ``.msg`` text of ``ros_type`` and its dependencies (for bag metadata)."""
    return STORE.generate_msgdef(ros_type)[0]


@dataclass(frozen=True, kw_only=True)
class RosOdometry:
    """What a ``nav_msgs/msg/Odometry`` says, in the project's units."""

    stamp_s: float
    frame_id: str
    child_frame_id: str
    x_m: float
    y_m: float
    yaw_rad: float
    v_mps: float
    w_radps: float


def yaw_quaternion(yaw_rad: float) -> tuple[float, float, float, float]:
    """``(x, y, z, w)`` of a rotation by ``yaw_rad`` about z."""
    return 0.0, 0.0, math.sin(yaw_rad / 2.0), math.cos(yaw_rad / 2.0)


def quaternion_yaw(x: float, y: float, z: float, w: float) -> float:
    """The yaw (rotation about z, radians in (-pi, pi]) of a quaternion (x, y, z, w)."""
    return math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))


def _time(stamp_s: float):
    ns = max(0, round(stamp_s * 1e9))
    return _T["builtin_interfaces/msg/Time"](sec=ns // 1_000_000_000, nanosec=ns % 1_000_000_000)


def _vector(x: float = 0.0, y: float = 0.0, z: float = 0.0):
    return _T["geometry_msgs/msg/Vector3"](x=float(x), y=float(y), z=float(z))


def twist_cdr(v_mps: float, w_radps: float) -> bytes:
    msg = _T[TWIST](linear=_vector(v_mps), angular=_vector(z=w_radps))
    return bytes(STORE.serialize_cdr(msg, TWIST))


def odometry_cdr(odom: Odometry, frame_id: str = ODOM_FRAME, child: str = BASE_FRAME) -> bytes:
    """``nav_msgs/msg/Odometry`` of the robot's odometry, stamped with its simulated time."""
    qx, qy, qz, qw = yaw_quaternion(odom.yaw_rad)
    pose = _T["geometry_msgs/msg/Pose"](
        position=_T["geometry_msgs/msg/Point"](x=float(odom.x_m), y=float(odom.y_m), z=0.0),
        orientation=_T["geometry_msgs/msg/Quaternion"](x=qx, y=qy, z=qz, w=qw),
    )
    twist = _T[TWIST](linear=_vector(odom.v_mps), angular=_vector(z=odom.w_radps))
    zeros = np.zeros(36, dtype=np.float64)
    msg = _T[ODOMETRY](
        header=_T["std_msgs/msg/Header"](stamp=_time(odom.stamp_s), frame_id=frame_id),
        child_frame_id=child,
        pose=_T["geometry_msgs/msg/PoseWithCovariance"](pose=pose, covariance=zeros),
        twist=_T["geometry_msgs/msg/TwistWithCovariance"](twist=twist, covariance=zeros.copy()),
    )
    return bytes(STORE.serialize_cdr(msg, ODOMETRY))


def string_cdr(text: str) -> bytes:
    return bytes(STORE.serialize_cdr(_T[STRING](data=text), STRING))


def _read(payload: bytes, ros_type: str, key: str):
    if not isinstance(payload, bytes | bytearray | memoryview) or len(payload) < 4:
        raise DecodeError(key, "", f"not ROS 2 CDR of {ros_type}: shorter than its 4-byte header")
    data = bytes(payload)
    if data[0] != 0 or data[1] not in (0, 1):
        raise DecodeError(
            key, "", f"not ROS 2 CDR of {ros_type}: encapsulation {data[:2].hex()} is not CDR"
        )
    pad = data[3] & 0x3  # DDS counts the padding it added at the end in the options
    if pad and len(data) - pad >= 4:
        data = data[: len(data) - pad]
    try:
        return STORE.deserialize_cdr(data, ros_type)
    except (SerdeError, ValueError, IndexError, UnicodeDecodeError) as exc:
        raise DecodeError(key, "", f"not ROS 2 CDR of {ros_type}: {exc}") from None


def _finite(key: str, **values: float) -> None:
    for name, value in values.items():
        if not math.isfinite(value):
            raise DecodeError(key, name, f"must be a finite number, got {value!r}")


def read_twist(payload: bytes, key: str = "") -> tuple[float, float]:
    """``(v_mps, w_radps)`` of a ``geometry_msgs/msg/Twist``; :class:`DecodeError` when the
    payload is not one or a used component is not finite."""
    msg = _read(payload, TWIST, key)
    v, w = float(msg.linear.x), float(msg.angular.z)
    _finite(key, **{"linear.x": v, "angular.z": w})
    return v, w


def read_odometry(payload: bytes, key: str = "") -> RosOdometry:
    msg = _read(payload, ODOMETRY, key)
    p, q, t = msg.pose.pose.position, msg.pose.pose.orientation, msg.twist.twist
    out = RosOdometry(
        stamp_s=msg.header.stamp.sec + msg.header.stamp.nanosec * 1e-9,
        frame_id=msg.header.frame_id,
        child_frame_id=msg.child_frame_id,
        x_m=float(p.x),
        y_m=float(p.y),
        yaw_rad=quaternion_yaw(q.x, q.y, q.z, q.w),
        v_mps=float(t.linear.x),
        w_radps=float(t.angular.z),
    )
    _finite(key, x=out.x_m, y=out.y_m, yaw=out.yaw_rad, v=out.v_mps, w=out.w_radps)
    return out


def read_string(payload: bytes, key: str = "") -> str:
    if len(payload) > MAX_STRING_BYTES:
        raise DecodeError(key, "data", f"{len(payload)} bytes exceed {MAX_STRING_BYTES}")
    return str(_read(payload, STRING, key).data)
