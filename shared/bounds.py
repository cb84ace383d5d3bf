"""Bounds on what a message may mean, beside its shape (``shared/schema.py``).

The codec (:func:`shared.codec.decode`) checks every number a message carries against the
bound of its field, found by the field's unit suffix (``_m``, ``_rad``, ``_mps``, ``_s``, ...)
or its name (``tick``, ``contacts``): a number out of bounds is a :class:`DecodeError` like a
wrong type, so it never reaches a node. The checks here that need a trial's home (a pose
inside the world, a footprint no larger than the world) or the mesh's configuration (its
robot list) are called by the nodes and the runner that know them; each raises
:class:`~shared.errors.OutOfBounds` naming the field and the bound.

Every bound is far outside what a real trial produces (a home is tens of metres, the robot
moves at under 1 m/s), so honest messages never meet one; a forged or corrupted one does.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from functools import lru_cache
from typing import TYPE_CHECKING

from shared.errors import OutOfBounds
from shared.geometry import Box
from shared.status import Status

if TYPE_CHECKING:
    from shared.world import World

MAX_COORD_M = 1_000.0  # any length or coordinate, any home
MAX_ANGLE_RAD = 1_000.0  # headings are not always wrapped; still finite and small
MAX_SPEED_MPS = 5.0
MAX_TURN_RADPS = 20.0
MAX_TIME_S = 1_000_000.0
MAX_TICK = 10_000_000
MAX_COUNT = 1_000_000  # contacts, samples, indices
MAX_INT = 2**31 - 1
POSE_MARGIN_M = 1.0  # a pose may lie this far outside the outer walls (no further)
MAX_PROBES = 4096  # places one grounding query may ask to rate
MAX_FURNITURE = 512  # furniture items in one percept or grounding query


@dataclass(frozen=True)
class Bound:
    lo: float
    hi: float
    unit: str = ""

    def check(self, value: float) -> str:
        """'' when ``value`` is inside the bound, else why not."""
        if not math.isfinite(value):
            return "number is not finite"
        if not self.lo <= value <= self.hi:
            unit = f" {self.unit}" if self.unit else ""
            return f"{value:g} outside [{self.lo:g}, {self.hi:g}]{unit}"
        return ""


FINITE = Bound(-1e12, 1e12)
SUFFIXES: tuple[tuple[str, Bound], ...] = (
    ("_mps", Bound(-MAX_SPEED_MPS, MAX_SPEED_MPS, "m/s")),
    ("_radps", Bound(-MAX_TURN_RADPS, MAX_TURN_RADPS, "rad/s")),
    ("_rad", Bound(-MAX_ANGLE_RAD, MAX_ANGLE_RAD, "rad")),
    ("_pct", Bound(0.0, 100.0, "%")),
    ("_s", Bound(0.0, MAX_TIME_S, "s")),
    ("_m", Bound(-MAX_COORD_M, MAX_COORD_M, "m")),
)
NAMED: dict[str, Bound] = {
    "tick": Bound(0, MAX_TICK),
    "contacts": Bound(0, MAX_COUNT),
    "samples": Bound(0, MAX_COUNT),
    "start": Bound(0, MAX_COUNT),
    "end": Bound(0, MAX_COUNT),
    "node_index": Bound(-1, MAX_COUNT),
}
_LAST_NAME = re.compile(r"([A-Za-z_][A-Za-z0-9_]*)(?:\[\d+\])*$")


@lru_cache(maxsize=1024)
def bound_of(path: str, is_int: bool) -> Bound:
    """The bound of a number at ``path`` (``furniture[2].center_x_m``), by its field name."""
    m = _LAST_NAME.search(path)
    name = m.group(1) if m else path
    if name in NAMED:
        return NAMED[name]
    for suffix, bound in SUFFIXES:
        if name.endswith(suffix):
            return bound
    return Bound(-MAX_INT, MAX_INT) if is_int else FINITE


def check_number(path: str, value: float) -> str:
    """'' when the number at ``path`` is inside its field's bound, else why not."""
    return bound_of(path, isinstance(value, int)).check(value)


# --- the trial's home ------------------------------------------------------------------------


_EXTENTS: dict[int, tuple[World, Box]] = {}


def world_extent(world: World) -> Box:
    """The box holding every room of ``world``."""
    hit = _EXTENTS.get(id(world))
    if hit is not None and hit[0] is world:
        return hit[1]
    boxes = [r.bounds for r in world.rooms]
    box = Box(
        min(b.xmin for b in boxes),
        min(b.ymin for b in boxes),
        max(b.xmax for b in boxes),
        max(b.ymax for b in boxes),
    )
    if len(_EXTENTS) > 256:
        _EXTENTS.clear()
    _EXTENTS[id(world)] = (world, box)
    return box


def check_pose(world: World, x_m: float, y_m: float, what: str = "pose") -> None:
    """A pose inside the home (within ``POSE_MARGIN_M`` of its outer walls)."""
    box = world_extent(world)
    if not box.contains(x_m, y_m, POSE_MARGIN_M):
        raise OutOfBounds(
            what,
            f"({x_m:g}, {y_m:g}) is off the map of {world.name!r} "
            f"(x {box.xmin:g}..{box.xmax:g}, y {box.ymin:g}..{box.ymax:g} m)",
        )


def check_footprint(
    world: World, cx_m: float, cy_m: float, sx_m: float, sy_m: float, what: str
) -> None:
    """A furniture footprint inside the home and no larger than it."""
    box = world_extent(world)
    if sx_m < 0 or sy_m < 0:
        raise OutOfBounds(what, f"negative size {sx_m:g} x {sy_m:g} m")
    if sx_m > box.xmax - box.xmin + POSE_MARGIN_M or sy_m > box.ymax - box.ymin + POSE_MARGIN_M:
        raise OutOfBounds(
            what, f"a footprint of {sx_m:g} x {sy_m:g} m is larger than the home {world.name!r}"
        )
    check_pose(world, cx_m, cy_m, what)


# --- the mesh's robots -----------------------------------------------------------------------


def robot_list(spec: str | int | None) -> frozenset[str] | None:
    """The robots a mesh serves: ``"robot1,kitchen"`` (names), ``"4"`` (robot1..robot4), or
    ``""``/None (any robot)."""
    if spec is None:
        return None
    spec = str(spec).strip()
    if not spec:
        return None
    if spec.isdigit():
        n = int(spec)
        if n < 1:
            raise ValueError(f"a mesh needs at least one robot, got {spec!r}")
        return frozenset(f"robot{k}" for k in range(1, n + 1))
    names = frozenset(s.strip() for s in spec.split(",") if s.strip())
    from shared import keys  # robot ids are key chunks

    for name in names:
        keys.key(name, keys.ODOM)
    return names


# --- whole messages (the codec calls this after a message's fields are read) ----------------

STATUSES = frozenset(s.value for s in Status)
STATUS_CHECKED = ("TrialEnd", "SensorSnapshot", "TrialRecord", "ChunkTree", "RdtChain")


def message_problem(msg: object) -> tuple[str, str]:
    """(field, why) of a decoded message that is well formed but means nothing, else ('', '')."""
    name = type(msg).__name__
    if name in STATUS_CHECKED and getattr(msg, "status", "") not in STATUSES:
        return "status", f"{msg.status!r} is not a trial status ({', '.join(sorted(STATUSES))})"
    if name == "GroundingQuery":
        if len(msg.probe_x_m) != len(msg.probe_y_m):
            return "probe_y_m", f"{len(msg.probe_x_m)} x values but {len(msg.probe_y_m)} y values"
        if len(msg.probe_x_m) > MAX_PROBES:
            return "probe_x_m", f"{len(msg.probe_x_m)} probes (at most {MAX_PROBES})"
    for field in ("furniture",):
        items = getattr(msg, field, None)
        if isinstance(items, list) and len(items) > MAX_FURNITURE:
            return field, f"{len(items)} items (at most {MAX_FURNITURE})"
    return "", ""
