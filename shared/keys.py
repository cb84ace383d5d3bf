"""The one key-expression builder: ``fetch/<robot>/<stream>``; nothing else types keys.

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
