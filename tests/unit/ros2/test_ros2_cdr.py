"""ROS 2 CDR of the bridge: Twist, Odometry and String, units, frames and bad payloads."""

from __future__ import annotations

import math

import pytest
from hypothesis import given
from hypothesis import strategies as st

from services.ros2 import cdr
from shared.errors import DecodeError
from tests.factories import odometry

# as rmw_zenoh puts them in its keys (and rosbags and ROS 2 compute them from the definitions)
PUBLISHED_HASHES = {
    cdr.TWIST: "RIHS01_9c45bf16fe0983d80e3cfe750d6835843d265a9a6c46bd2e609fcddde6fb8d2a",
    cdr.ODOMETRY: "RIHS01_3cc97dc7fb7502f8714462c526d369e35b603cfc34d946e3f2eda2766dfec6e0",
}


def test_type_hashes_are_the_ones_ros2_publishes():
    for ros_type, expected in PUBLISHED_HASHES.items():
        assert cdr.type_hash(ros_type) == expected


def test_twist_is_little_endian_cdr_with_linear_x_and_angular_z():
    data = cdr.twist_cdr(0.3, -0.5)
    assert data[:4] == b"\x00\x01\x00\x00" and len(data) == 4 + 6 * 8
    msg = cdr.STORE.deserialize_cdr(data, cdr.TWIST)
    assert (msg.linear.x, msg.linear.y, msg.angular.z, msg.angular.x) == (0.3, 0.0, -0.5, 0.0)
    assert cdr.read_twist(data) == (0.3, -0.5)


def test_odometry_pose_quaternion_twist_and_stamp():
    odom = odometry(37, 2.0, -1.5, 2.0, v_mps=0.25, w_radps=-0.4, stamp_s=3.7)
    msg = cdr.STORE.deserialize_cdr(cdr.odometry_cdr(odom), cdr.ODOMETRY)
    assert (msg.header.frame_id, msg.child_frame_id) == ("odom", "base_link")
    assert (msg.header.stamp.sec, msg.header.stamp.nanosec) == (3, 700_000_000)
    q = msg.pose.pose.orientation
    assert (q.x, q.y) == (0.0, 0.0)
    assert (q.z, q.w) == pytest.approx((math.sin(1.0), math.cos(1.0)))
    assert (msg.pose.pose.position.x, msg.pose.pose.position.y) == (2.0, -1.5)
    assert (msg.twist.twist.linear.x, msg.twist.twist.angular.z) == (0.25, -0.4)
    assert len(msg.pose.covariance) == 36 and not msg.pose.covariance.any()
    back = cdr.read_odometry(cdr.odometry_cdr(odom))
    assert (back.x_m, back.y_m, back.yaw_rad, back.v_mps) == pytest.approx((2.0, -1.5, 2.0, 0.25))


@given(st.floats(min_value=-math.pi + 1e-9, max_value=math.pi))
def test_yaw_survives_the_quaternion(yaw):
    q = cdr.yaw_quaternion(yaw)
    assert math.isclose(sum(c * c for c in q), 1.0, rel_tol=1e-12)
    assert math.isclose(cdr.quaternion_yaw(*q), yaw, abs_tol=1e-9)


def test_string_round_trip():
    text = "the mug, it's uh on the night stand — in the bedroom"
    assert cdr.read_string(cdr.string_cdr(text)) == text


@pytest.mark.parametrize(
    "payload, says",
    [
        (b"", "4-byte header"),
        (b"\x07\x07\x00\x00" + bytes(48), "not CDR"),
        (b"\x00\x01\x00\x00" + bytes(20), "Twist"),
        (cdr.twist_cdr(0.1, 0.1) + b"trailing", "Twist"),
        (cdr.string_cdr("not a twist"), "Twist"),
        (cdr.twist_cdr(float("nan"), 0.0), "linear.x"),
        (cdr.twist_cdr(0.0, float("inf")), "angular.z"),
    ],
)
def test_bad_twists_raise_one_decode_error_naming_the_key(payload, says):
    with pytest.raises(DecodeError) as err:
        cdr.read_twist(payload, "bot/cmd_vel")
    assert "bot/cmd_vel" in str(err.value) and says in str(err.value)


def test_dds_padding_counted_in_the_options_is_accepted():
    data = cdr.twist_cdr(0.2, 0.1)
    padded = data[:3] + b"\x02" + data[4:] + b"\x00\x00"
    assert cdr.read_twist(padded) == (0.2, 0.1)


def test_big_endian_cdr_is_read_too():
    msg = cdr.STORE.deserialize_cdr(cdr.twist_cdr(0.3, 0.5), cdr.TWIST)
    big = bytes(cdr.STORE.serialize_cdr(msg, cdr.TWIST, little_endian=False))
    assert big[:2] == b"\x00\x00"
    assert cdr.read_twist(big) == (0.3, 0.5)
