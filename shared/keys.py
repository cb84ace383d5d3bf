"""The one key-expression builder: ``fetch/<robot>/<stream>``, and the ROS 2 topics' keys of
the two ROS 2 bridges (:func:`ros_key`, docs/ros2.md); nothing else types keys.

Streams are lower snake case, ``/``-separated, never with a leading ``/``. Liveliness tokens
live under the verbatim chunk ``@alive`` so that ``fetch/**`` (the recorder) never sees them.
"""

from __future__ import annotations

import re

ROOT = "fetch"
ALIVE = "@alive"
ANY = "*"

INSTRUCTION = "instruction"
TRIAL_START = "trial/start"
CHUNKS = "chunks"
RDT = "rdt"
CMD_VEL = "cmd_vel"
ODOM = "odom"
PERCEPTS = "percepts"
BEHAVIOUR = "behaviour"
TRIAL_END = "trial/end"
SNAPSHOT = "trial/snapshot"
TRIAL_RECORD = "trial/record"
RECORDING = "recording"
GROUND = "ground"  # the reasoner's queryable
ERROR = "error"

STREAMS = (
    INSTRUCTION,
    TRIAL_START,
    CHUNKS,
    RDT,
    CMD_VEL,
    ODOM,
    PERCEPTS,
    BEHAVIOUR,
    TRIAL_END,
    SNAPSHOT,
    TRIAL_RECORD,
    RECORDING,
    GROUND,
    ERROR,
)

_CHUNK = re.compile(r"^[a-z0-9][a-z0-9_]*$")


def _check_chunk(name: str, what: str) -> str:
    if not _CHUNK.match(name):
        raise ValueError(f"{what} {name!r} must be lower snake case ([a-z0-9_], no '/')")
    return name


def key(robot: str, stream: str) -> str:
    """``fetch/<robot>/<stream>``; ``robot='*'`` gives a pattern over all robots."""
    if robot != ANY:
        _check_chunk(robot, "robot id")
    for part in stream.split("/"):
        _check_chunk(part, "stream")
    return f"{ROOT}/{robot}/{stream}"


def error_key(robot: str, service: str) -> str:
    return key(robot, f"{ERROR}/{service}")


def everything() -> str:
    """Every sample of every robot (the recorder's subscription)."""
    return f"{ROOT}/**"


def alive(service: str) -> str:
    return f"{ROOT}/{ALIVE}/{_check_chunk(service, 'service')}"


def alive_all() -> str:
    return f"{ROOT}/{ALIVE}/*"


def namespace(name: str) -> str:
    """A Zenoh namespace (a prefix every key of a session gets on the wire, e.g. ``replay``:
    ``fetch/r/odom`` travels as ``replay/fetch/r/odom``); lower snake case chunks."""
    for part in name.split("/"):
        _check_chunk(part, "namespace")
    return name


def parse(key_expr: str) -> tuple[str, str]:
    """Split ``fetch/<robot>/<stream>`` into (robot, stream); ValueError otherwise."""
    parts = str(key_expr).split("/")
    if len(parts) < 3 or parts[0] != ROOT:
        raise ValueError(f"not a fetch key: {key_expr!r}")
    return parts[1], "/".join(parts[2:])


# --- ROS 2 topics (outside ``fetch/``; docs/ros2.md) ------------------------------------------
# Two ROS 2 <-> Zenoh bridges, two key forms for one ROS 2 topic:
#   * zenoh-bridge-ros2dds: the fully qualified topic name without its leading '/',
#     the bridge's namespace first (``/cmd_vel`` -> ``cmd_vel``, or ``bot1/cmd_vel``);
#   * rmw_zenoh: ``<domain id>/<fully qualified name>/<DDS type name>/<type hash>``
#     (``0/cmd_vel/geometry_msgs::msg::dds_::Twist_/RIHS01_<64 hex>``).
ROS2DDS = "ros2dds"
RMW_ZENOH = "rmw_zenoh"
ROS_KEY_FORMS = (ROS2DDS, RMW_ZENOH)

_ROS_NAME = re.compile(r"^[A-Za-z][A-Za-z0-9_]*$")
_ROS_TYPE = re.compile(r"^([A-Za-z][A-Za-z0-9_]*)/msg/([A-Z][A-Za-z0-9]*)$")
_TYPE_HASH = re.compile(r"^RIHS01_[0-9a-f]{64}$")
NO_TYPE_HASH = "TypeHashNotSupported"  # rmw_zenoh's hash part on Humble, which has none
ANY_TYPE_HASH = "*"  # a subscription that hears every distribution's hash part


def ros_name(topic: str, namespace: str = "") -> str:
    """The fully qualified ROS 2 name of ``topic`` in ``namespace`` (``/ns/cmd_vel``);
    ValueError for a name ROS 2 would refuse."""
    parts = [p for p in f"{namespace}/{topic}".split("/") if p]
    bad = [p for p in parts if not _ROS_NAME.match(p)]
    if not parts or bad or "//" in topic.strip("/"):
        raise ValueError(
            f"ROS 2 name {namespace!r} + {topic!r}: every part must be a letter then "
            "letters, digits or '_'"
        )
    return "/" + "/".join(parts)


def dds_type_name(ros_type: str) -> str:
    """``geometry_msgs/msg/Twist`` -> ``geometry_msgs::msg::dds_::Twist_`` (rmw_zenoh's
    type part, the name ROS 2's DDS type support gives the type)."""
    m = _ROS_TYPE.match(ros_type)
    if not m:
        raise ValueError(f"not a ROS 2 message type: {ros_type!r} (package/msg/Name)")
    return f"{m.group(1)}::msg::dds_::{m.group(2)}_"


def ros2dds_key(topic: str, namespace: str = "") -> str:
    """zenoh-bridge-ros2dds's key of ``topic``: its fully qualified name without the '/'."""
    return ros_name(topic, namespace)[1:]


def rmw_zenoh_key(
    topic: str, ros_type: str, type_hash: str, domain: int = 0, namespace: str = ""
) -> str:
    """rmw_zenoh's key of ``topic``: ``<domain>/<name>/<DDS type name>/<type hash>``; the hash
    is ``RIHS01_<64 hex>`` (Iron and later), :data:`NO_TYPE_HASH` (Humble) or
    :data:`ANY_TYPE_HASH` (a subscription to either)."""
    if not (isinstance(domain, int) and 0 <= domain <= 232):
        raise ValueError(f"ROS 2 domain id must be 0..232, got {domain!r}")
    if not (_TYPE_HASH.match(type_hash) or type_hash in (NO_TYPE_HASH, ANY_TYPE_HASH)):
        raise ValueError(f"not a RIHS01 type hash: {type_hash!r}")
    return f"{domain}/{ros_name(topic, namespace)[1:]}/{dds_type_name(ros_type)}/{type_hash}"


def ros_key(
    form: str, topic: str, ros_type: str, type_hash: str, domain: int = 0, namespace: str = ""
) -> str:
    """The key of ``topic`` in key form ``form`` (:data:`ROS2DDS` or :data:`RMW_ZENOH`)."""
    if form == ROS2DDS:
        return ros2dds_key(topic, namespace)
    if form == RMW_ZENOH:
        return rmw_zenoh_key(topic, ros_type, type_hash, domain, namespace)
    raise ValueError(f"unknown ROS 2 key form {form!r} (one of {', '.join(ROS_KEY_FORMS)})")
