"""Which of the items of its kind the target is, by a side ("the left nightstand", "the far
counter"): an AMONG node's degree in [0, 1].

Seen from the way in (the room's entry view), each candidate's position is projected on the
side's axis (forward for ``back``, backward for ``front``, to the left for ``left``...). With
two candidates or more that stand apart along it, the degree is where the candidate lies
between the nearest and the farthest of them (the farthest that way scores 1); with one seen
so far, where it lies across the room along that axis, so that a lone item on the wrong side
is not taken for the one said while the other is unseen.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from shared.geometry import Box
from shared.schema import FurniturePercept, Pose

APART_M = 0.3  # candidates closer than this along the axis are not told apart by it


def _axis(direction: str, pose: Pose) -> tuple[float, float]:
    fx, fy = math.cos(pose.yaw_rad), math.sin(pose.yaw_rad)
    return {"back": (fx, fy), "front": (-fx, -fy), "left": (-fy, fx), "right": (fy, -fx)}[direction]


def among_degree(
    c: FurniturePercept,
    direction: str,
    cands: Sequence[FurniturePercept],
    view: Pose,
    room: Box,
) -> float:
    """How far toward ``direction`` (seen from ``view``) ``c`` stands among ``cands``."""
    ax, ay = _axis(direction, view)

    def along(x: float, y: float) -> float:
        return (x - view.x_m) * ax + (y - view.y_m) * ay

    v = along(c.center_x_m, c.center_y_m)
    vals = [along(f.center_x_m, f.center_y_m) for f in cands]
    if len(vals) >= 2 and max(vals) - min(vals) >= APART_M:
        return (v - min(vals)) / (max(vals) - min(vals))
    span = [along(x, y) for x, y in room.corners()]
    return min(1.0, max(0.0, (v - min(span)) / max(max(span) - min(span), 1e-6)))
