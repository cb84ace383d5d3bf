"""The depth camera's sight rule on a 2.5-D map: which 3-D points a sensor pose sees.

One rule, used twice: the perception oracle applies it to the true world (what the Kinect
really sees), and the planner applies it to what it knows (the structure's walls and the
furniture it has perceived) to choose where to stand. Exactly:

* The sensor sits at ``(x, y, h_s)``, heading = the robot's yaw. A point ``p`` is **in view**
  when its horizontal bearing (relative to the heading) is within +-hfov/2, its elevation
  ``atan2(z_p - h_s, horizontal distance)`` within +-vfov/2, its 3-D distance within
  ``[min_range, reach]`` (``reach`` is given per point: recognition ranges differ by class),
  and it is not hidden.
* **Hidden** when the 2-D sight segment sensor -> p shares a point with any wall segment (walls
  are full height; door gaps are where no wall is), or when, for some furniture footprint the
  segment crosses over the parameter interval ``[t0, t1]`` (slab method, closed box), the sight
  line ``z(t) = h_s + t (z_p - h_s)`` has ``min(z(t0), z(t1)) < height - 1e-6`` (a low coffee
  table does not hide a lamp behind it, a couch back hides a mug). A point may name the
  footprint it lies on (``owner``): its own top never hides it.

``margin_rad`` and ``margin_m`` shrink the cone and the ranges: a planner that will stop
near, not exactly at, a chosen pose asks for points seen with room to spare.
All points are tested at once with NumPy.
"""

from __future__ import annotations

import math

import numpy as np

from shared.geometry import Box, Point
from shared.world_model import SensorSpec

HEIGHT_EPS_M = 1e-6
"""A sight line at a footprint's boundary is blocked only below ``height - HEIGHT_EPS_M``."""
_ANGLE_EPS = 1e-9
_PARALLEL_EPS = 1e-12


def wrap(a: np.ndarray | float) -> np.ndarray | float:
    """Angles wrapped to [-pi, pi)."""
    return (a + math.pi) % (2.0 * math.pi) - math.pi


class Sight:
    """The sight rule over fixed walls and furniture footprints (arrays built once)."""

    def __init__(
        self,
        sensor: SensorSpec,
        walls: list[tuple[Point, Point]],
        boxes: list[tuple[Box, float]],
        margin_rad: float = 0.0,
        margin_m: float = 0.0,
    ) -> None:
        self.height = sensor.height_m
        self.half_hfov = math.radians(sensor.horizontal_fov_deg) / 2 - margin_rad
        self.half_vfov = math.radians(sensor.vertical_fov_deg) / 2 - margin_rad
        self.min_range = sensor.min_range_m + margin_m
        self.margin_m = margin_m
        w = np.array(walls, dtype=float).reshape(-1, 2, 2)
        self.wall_a, self.wall_b = w[:, 0, :], w[:, 1, :]
        self.box_lo = np.array([[b.xmin, b.ymin] for b, _ in boxes], dtype=float).reshape(-1, 2)
        self.box_hi = np.array([[b.xmax, b.ymax] for b, _ in boxes], dtype=float).reshape(-1, 2)
        self.box_height = np.array([h for _, h in boxes], dtype=float)

    def in_view(
        self,
        points: np.ndarray,
        reach: np.ndarray | float,
        x: float,
        y: float,
        yaw: float,
        owner: np.ndarray | None = None,
    ) -> np.ndarray:
        """(N,) bool: which of ``points`` (N, 3) are seen from pose (x, y, yaw); ``owner[n]``
        is the index (in ``boxes``) of the footprint point n lies on, or -1."""
        return self.in_view_from(points, reach, np.array([[x, y, yaw]], dtype=float), owner)[0]

    def in_view_from(
        self,
        points: np.ndarray,
        reach: np.ndarray | float,
        poses: np.ndarray,
        owner: np.ndarray | None = None,
    ) -> np.ndarray:
        """(P, N) bool: which of ``points`` (N, 3) each of ``poses`` (P rows of x, y, yaw)
        sees; the same rule as :meth:`in_view`, for many poses at once."""
        h = self.height
        origin = np.column_stack([poses[:, 0], poses[:, 1], np.full(len(poses), h)])
        d = points[None, :, :] - origin[:, None, :]  # (P, N, 3)
        horiz = np.hypot(d[..., 0], d[..., 1])
        bearing = wrap(np.arctan2(d[..., 1], d[..., 0]) - poses[:, 2:3])
        elevation = np.arctan2(d[..., 2], horiz)
        dist = np.sqrt(horiz * horiz + d[..., 2] * d[..., 2])
        ok = (
            (np.abs(bearing) <= self.half_hfov + _ANGLE_EPS)
            & (np.abs(elevation) <= self.half_vfov + _ANGLE_EPS)
            & (dist >= self.min_range)
            & (dist <= np.asarray(reach) - self.margin_m)
        )
        pi, ni = np.nonzero(ok)
        if pi.size:
            at, q = poses[pi, :2], points[ni]
            hidden = self.wall_blocked(at, q[:, :2])
            keep = ~hidden
            own = np.full(len(q), -1) if owner is None else owner[ni]
            hidden[keep] = self.box_blocked(at[keep], q[keep], own[keep])
            ok[pi[hidden], ni[hidden]] = False
        return ok

    def wall_blocked(self, at: np.ndarray, q: np.ndarray) -> np.ndarray:
        """(M,) bool: segment at[m] -> q[m] shares a point with some wall (closed segments)."""
        if len(self.wall_a) == 0 or len(q) == 0:
            return np.zeros(len(q), bool)
        a, b = self.wall_a[None, :, :], self.wall_b[None, :, :]  # (1, W, 2)
        p = at[:, None, :]  # (M, 1, 2)
        qq = q[:, None, :]  # (M, 1, 2)

        def orient(o: np.ndarray, u: np.ndarray, v: np.ndarray) -> np.ndarray:
            return (u[..., 0] - o[..., 0]) * (v[..., 1] - o[..., 1]) - (u[..., 1] - o[..., 1]) * (
                v[..., 0] - o[..., 0]
            )

        d1, d2 = orient(a, b, p), orient(a, b, qq)  # (M, W), (M, W)
        d3, d4 = orient(p, qq, a), orient(p, qq, b)  # (M, W)
        cross = (d1 * d2 <= 0) & (d3 * d4 <= 0)
        # Not collinear: the sign tests decide. Collinear (all four zero): the extents must meet.
        collinear = (d1 == 0) & (d2 == 0)
        if collinear.any():
            lo_s, hi_s = np.minimum(p, qq), np.maximum(p, qq)  # (M, 1, 2)
            lo_w, hi_w = np.minimum(a, b), np.maximum(a, b)  # (1, W, 2)
            overlap = np.all((lo_s <= hi_w) & (lo_w <= hi_s), axis=-1)
            cross &= ~collinear | overlap
        return cross.any(axis=1)

    def box_blocked(self, at: np.ndarray, q: np.ndarray, owner: np.ndarray) -> np.ndarray:
        """(M,) bool: the sight line at[m] -> q[m] passes through some footprint below its
        height."""
        if len(self.box_lo) == 0 or len(q) == 0:
            return np.zeros(len(q), bool)
        h = self.height
        t0 = np.zeros((len(q), len(self.box_lo)))
        t1 = np.ones_like(t0)
        for axis in (0, 1):
            origin = at[:, axis : axis + 1]  # (M, 1)
            dv = q[:, axis : axis + 1] - origin  # (M, 1)
            lo, hi = self.box_lo[None, :, axis], self.box_hi[None, :, axis]  # (1, F)
            flat = np.abs(dv) < _PARALLEL_EPS
            safe = np.where(flat, 1.0, dv)
            ta, tb = (lo - origin) / safe, (hi - origin) / safe
            t_enter, t_leave = np.minimum(ta, tb), np.maximum(ta, tb)
            inside = (lo <= origin) & (origin <= hi)  # (M, F): for segments parallel to the slab
            t_enter = np.where(flat, np.where(inside, -np.inf, np.inf), t_enter)
            t_leave = np.where(flat, np.where(inside, np.inf, -np.inf), t_leave)
            t0, t1 = np.maximum(t0, t_enter), np.minimum(t1, t_leave)
        dz = (q[:, 2] - h)[:, None]
        hit = t0 <= t1  # the segment crosses the footprint (t0 may be inf where it does not)
        t0, t1 = np.where(hit, t0, 0.0), np.where(hit, t1, 0.0)
        z_low = np.minimum(h + t0 * dz, h + t1 * dz)
        blocked = hit & (z_low < self.box_height[None, :] - HEIGHT_EPS_M)
        blocked &= owner[:, None] != np.arange(len(self.box_lo))[None, :]  # not its own top
        return blocked.any(axis=1)


def top_samples(
    cx: float,
    cy: float,
    sx: float,
    sy: float,
    z: float,
    spacing_m: float = 0.10,
    inset_m: float = 0.02,
) -> np.ndarray:
    """(n, 3) grid on a footprint's top (centre, size) at height ``z``: spacing about
    ``spacing_m``, the outermost samples ``inset_m`` inside the edges."""

    def axis(c: float, s: float) -> np.ndarray:
        usable = max(s - 2.0 * inset_m, 0.0)
        n = max(1, round(usable / spacing_m) + 1)
        return c + np.linspace(-usable / 2, usable / 2, n) if n > 1 else np.array([c])

    gx, gy = np.meshgrid(axis(cx, sx), axis(cy, sy), indexing="ij")
    return np.column_stack([gx.ravel(), gy.ravel(), np.full(gx.size, z)])
