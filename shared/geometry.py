"""Plane geometry in the world frame (x east, y north, metres, radians)."""

from __future__ import annotations

import math
from dataclasses import dataclass

from shared.schema import Pose

Point = tuple[float, float]


def wrap_angle(a: float) -> float:
    """Angle in (-pi, pi]."""
    a = math.fmod(a + math.pi, 2.0 * math.pi)
    if a <= 0.0:
        a += 2.0 * math.pi
    return a - math.pi


@dataclass(frozen=True)
class Box:
    """Axis-aligned rectangle."""

    xmin: float
    ymin: float
    xmax: float
    ymax: float

    @classmethod
    def from_center(cls, cx: float, cy: float, sx: float, sy: float) -> Box:
        return cls(cx - sx / 2, cy - sy / 2, cx + sx / 2, cy + sy / 2)

    @property
    def center(self) -> Point:
        return ((self.xmin + self.xmax) / 2, (self.ymin + self.ymax) / 2)

    def contains(self, x: float, y: float, margin: float = 0.0) -> bool:
        return (
            self.xmin - margin <= x <= self.xmax + margin
            and self.ymin - margin <= y <= self.ymax + margin
        )

    def distance(self, x: float, y: float) -> float:
        dx = max(self.xmin - x, 0.0, x - self.xmax)
        dy = max(self.ymin - y, 0.0, y - self.ymax)
        return math.hypot(dx, dy)

    def corners(self) -> list[Point]:
        return [
            (self.xmin, self.ymin),
            (self.xmax, self.ymin),
            (self.xmax, self.ymax),
            (self.xmin, self.ymax),
        ]

    def segment_interval(self, p: Point, q: Point) -> tuple[float, float] | None:
        """Parameters t0 <= t1 in [0, 1] where segment p->q is inside the box (slab method)."""
        t0, t1 = 0.0, 1.0
        for lo, hi, a, d in (
            (self.xmin, self.xmax, p[0], q[0] - p[0]),
            (self.ymin, self.ymax, p[1], q[1] - p[1]),
        ):
            if abs(d) < 1e-12:
                if a < lo or a > hi:
                    return None
                continue
            ta, tb = (lo - a) / d, (hi - a) / d
            if ta > tb:
                ta, tb = tb, ta
            t0, t1 = max(t0, ta), min(t1, tb)
            if t0 > t1:
                return None
        return t0, t1


def segments_intersect(p1: Point, p2: Point, q1: Point, q2: Point) -> bool:
    """Whether closed segments p1-p2 and q1-q2 share a point."""

    def orient(a: Point, b: Point, c: Point) -> float:
        return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])

    def on_seg(a: Point, b: Point, c: Point) -> bool:
        return (
            min(a[0], b[0]) - 1e-12 <= c[0] <= max(a[0], b[0]) + 1e-12
            and min(a[1], b[1]) - 1e-12 <= c[1] <= max(a[1], b[1]) + 1e-12
        )

    d1, d2 = orient(q1, q2, p1), orient(q1, q2, p2)
    d3, d4 = orient(p1, p2, q1), orient(p1, p2, q2)
    if ((d1 > 0 > d2) or (d1 < 0 < d2)) and ((d3 > 0 > d4) or (d3 < 0 < d4)):
        return True
    return (
        (d1 == 0 and on_seg(q1, q2, p1))
        or (d2 == 0 and on_seg(q1, q2, p2))
        or (d3 == 0 and on_seg(p1, p2, q1))
        or (d4 == 0 and on_seg(p1, p2, q2))
    )


def point_in_polygon(x: float, y: float, polygon: list[Point]) -> bool:
    """Even-odd rule; points on the boundary count as inside for axis-aligned rooms."""
    inside = False
    n = len(polygon)
    for i in range(n):
        (x0, y0), (x1, y1) = polygon[i], polygon[(i + 1) % n]
        if (
            min(x0, x1) <= x <= max(x0, x1)
            and min(y0, y1) <= y <= max(y0, y1)
            and (abs((x1 - x0) * (y - y0) - (y1 - y0) * (x - x0)) < 1e-9)
        ):
            return True
        if (y0 > y) != (y1 > y):
            xc = x0 + (y - y0) * (x1 - x0) / (y1 - y0)
            if x < xc:
                inside = not inside
    return inside


def pose_of(x_m: float, y_m: float, yaw_rad: float) -> Pose:
    """A :class:`~shared.schema.Pose` from positional values (the one pose type)."""
    return Pose(x_m=float(x_m), y_m=float(y_m), yaw_rad=float(yaw_rad))
