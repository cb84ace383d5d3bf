"""Low-level motion: follow a path (carrot on the polyline), turn to a heading.

Pure functions of the pose; they return body-frame (v_mps, w_radps). The robot drives and
turns at once while the heading error is moderate, and turns in place only when the error
is large, which keeps spin time low.
"""

from __future__ import annotations

import math

from shared.geometry import Point, wrap_angle

SPIN_ABOVE_RAD = 0.9  # turn in place when the heading error exceeds this
K_HEADING = 2.2
ARC_MPS = 0.15  # speed while turning sharply in open space
TIGHT_TURN_RAD = 0.6  # near obstacles, turn in place above this heading error


def project(path: list[Point], x: float, y: float, from_seg: int = 0) -> tuple[int, float]:
    """(segment index, fraction) of the point of ``path`` nearest (x, y), at/after from_seg."""
    best = (math.inf, from_seg, 0.0)
    for i in range(from_seg, len(path) - 1):
        (ax, ay), (bx, by) = path[i], path[i + 1]
        dx, dy = bx - ax, by - ay
        ll = dx * dx + dy * dy
        t = 0.0 if ll == 0 else max(0.0, min(1.0, ((x - ax) * dx + (y - ay) * dy) / ll))
        d = math.hypot(ax + t * dx - x, ay + t * dy - y)
        if d < best[0] - 1e-9:
            best = (d, i, t)
    return best[1], best[2]


def carrot(path: list[Point], seg: int, t: float, lookahead: float) -> Point:
    (ax, ay), (bx, by) = path[seg], path[seg + 1]
    px, py = ax + t * (bx - ax), ay + t * (by - ay)
    remaining = lookahead
    i = seg
    while i < len(path) - 1:
        qx, qy = path[i + 1]
        d = math.hypot(qx - px, qy - py)
        if d >= remaining and d > 0.0:
            return (px + (qx - px) * remaining / d, py + (qy - py) * remaining / d)
        remaining -= d
        px, py = qx, qy
        i += 1
    return path[-1]


def remaining_length(path: list[Point], seg: int, t: float) -> float:
    (ax, ay), (bx, by) = path[seg], path[seg + 1]
    px, py = ax + t * (bx - ax), ay + t * (by - ay)
    total = math.hypot(bx - px, by - py)
    for i in range(seg + 1, len(path) - 1):
        total += math.hypot(path[i + 1][0] - path[i][0], path[i + 1][1] - path[i][1])
    return total


def track(
    path: list[Point],
    seg: int,
    x: float,
    y: float,
    yaw: float,
    v_max: float,
    w_max: float,
    lookahead: float = 0.45,
    open_space: bool = False,
    tight: bool = False,
) -> tuple[float, float, int, float]:
    """Velocity to follow ``path``: (v, w, segment, remaining length). A large heading
    error turns in place, or, in ``open_space`` (nothing near), on a tight arc at walking
    pace, as a person turns; when ``tight`` (something close by) the robot turns on the spot
    before it drives on, so it never swings its body into what is beside it."""
    seg, t = project(path, x, y, seg)
    left = remaining_length(path, seg, t) + math.hypot(
        path[seg][0] + t * (path[seg + 1][0] - path[seg][0]) - x,
        path[seg][1] + t * (path[seg + 1][1] - path[seg][1]) - y,
    )
    cx, cy = carrot(path, seg, t, min(lookahead, left))
    if math.hypot(cx - x, cy - y) < 1e-6:
        return 0.0, 0.0, seg, left
    err = wrap_angle(math.atan2(cy - y, cx - x) - yaw)
    w = max(-w_max, min(w_max, K_HEADING * err))
    if abs(err) > SPIN_ABOVE_RAD or (tight and abs(err) > TIGHT_TURN_RAD):
        return (ARC_MPS if open_space else 0.0), w, seg, left
    v = min(v_max, 0.25 + 0.9 * left) * max(0.0, math.cos(err)) ** 2
    return min(v, v_max), w, seg, left


def turn_to(yaw: float, goal_yaw: float, w_max: float, tol: float = 0.04) -> tuple[float, bool]:
    """Angular velocity to face ``goal_yaw`` and whether it is already faced."""
    err = wrap_angle(goal_yaw - yaw)
    if abs(err) < tol:
        return 0.0, True
    w = K_HEADING * err
    w = math.copysign(max(min(abs(w), w_max), 0.25), w)
    return w, False
