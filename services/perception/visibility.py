"""The perception oracle's visibility rule (pure logic, no bus): what the Kinect sees.

The paper's simulation rule: an item is perceived when it is inside the viewing cone, close
enough, and not hidden. Here, exactly:

* The sensor sits at ``(x, y, h_s)`` with ``h_s = world.robot.sensor.height_m``, heading = robot
  yaw. A 3-D point ``p`` is **in view** when its horizontal bearing (relative to the heading)
  is within +-hfov/2, its elevation ``atan2(z_p - h_s, horizontal distance)`` within +-vfov/2,
  its 3-D distance within ``[min_range_m, min(max_range_m, class range)]`` (class range:
  ``furniture_recognition_range_m`` for furniture samples, ``small_object_recognition_range_m``
  for small objects), and it is not hidden.
* **Hidden** when the 2-D sight segment sensor -> p shares a point with any wall segment (walls
  are full height; door gaps are simply where no wall is), or when, for some furniture
  footprint the segment crosses over the parameter interval ``[t0, t1]`` (slab method, closed
  box), the sight line ``z(t) = h_s + t (z_p - h_s)`` has
  ``min(z(t0), z(t1)) < height - 1e-6`` (the world is 2.5-D: a low coffee table does not hide a
  lamp behind it, a couch back hides a mug).
* **Furniture** is sampled on its top surface: a grid of spacing about
  :data:`SAMPLE_SPACING_M`, inset :data:`SAMPLE_INSET_M` from the edges, at ``z = height``. It is
  perceived when at least :data:`FURNITURE_VISIBLE_FRACTION` of its samples are in view (the
  oracle's rule: the paper gives none). A furniture item's own footprint never hides its own
  samples: its top is the surface being sampled, and for furniture taller than the sensor
  (the bookshelf) it stands in for the visible front face.
* A **small object** (the scenario's target and the distractors) at ``(x, y, z_top)`` is
  perceived when its mid-height point ``z_top - object_height / 2`` or its top point is in
  view.

Percepts report bearings relative to the heading (+ to the left) and horizontal ranges to the
furniture centre / the object. All sample points are tested at once with NumPy.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from shared.schema import FurniturePercept, ObjectPercept
from shared.world import Placement, World

FURNITURE_VISIBLE_FRACTION = 0.20
"""A furniture item is perceived when at least this fraction of its top samples is in view."""
SAMPLE_SPACING_M = 0.10
"""Approximate spacing of the furniture top-surface sample grid."""
SAMPLE_INSET_M = 0.02
"""Distance of the outermost samples from the footprint's edges."""
HEIGHT_EPS_M = 1e-6
"""A sight line at a footprint's boundary is blocked only below ``height - HEIGHT_EPS_M``."""
_ANGLE_EPS = 1e-9
_PARALLEL_EPS = 1e-12


def wrap(a: np.ndarray | float) -> np.ndarray | float:
    """Angles wrapped to [-pi, pi)."""
    return (a + math.pi) % (2.0 * math.pi) - math.pi


def top_samples(cx: float, cy: float, sx: float, sy: float, z: float) -> np.ndarray:
    """(n, 3) grid on a footprint's top: spacing ~SAMPLE_SPACING_M, inset SAMPLE_INSET_M."""

    def axis(c: float, s: float) -> np.ndarray:
        usable = max(s - 2.0 * SAMPLE_INSET_M, 0.0)
        n = max(1, round(usable / SAMPLE_SPACING_M) + 1)
        return c + np.linspace(-usable / 2, usable / 2, n) if n > 1 else np.array([c])

    gx, gy = np.meshgrid(axis(cx, sx), axis(cy, sy), indexing="ij")
    return np.column_stack([gx.ravel(), gy.ravel(), np.full(gx.size, z)])


@dataclass(frozen=True)
class View:
    """One evaluation of the rule at a pose: per-point and per-item results."""

    furniture_fraction: np.ndarray  # (F,) share of each furniture item's samples in view
    furniture_seen: np.ndarray  # (F,) bool, fraction >= FURNITURE_VISIBLE_FRACTION
    objects_seen: np.ndarray  # (O,) bool


class Scene:
    """Pose-independent arrays of one world and scenario, built once and reused every tick."""

    def __init__(self, world: World, scenario_id: str) -> None:
        self.world = world
        self.scenario_id = scenario_id
        self.placements: list[Placement] = world.objects_in(scenario_id)  # KeyError if unknown
        s = world.robot.sensor
        self.sensor_height = s.height_m
        self.half_hfov = math.radians(s.horizontal_fov_deg) / 2
        self.half_vfov = math.radians(s.vertical_fov_deg) / 2
        self.min_range = s.min_range_m
        furn_reach = min(s.max_range_m, s.furniture_recognition_range_m)
        obj_reach = min(s.max_range_m, s.small_object_recognition_range_m)

        walls = np.array(world.walls, dtype=float).reshape(-1, 2, 2)
        self.wall_a, self.wall_b = walls[:, 0, :], walls[:, 1, :]
        boxes = [f.box for f in world.furniture]
        self.box_lo = np.array([[b.xmin, b.ymin] for b in boxes], dtype=float).reshape(-1, 2)
        self.box_hi = np.array([[b.xmax, b.ymax] for b in boxes], dtype=float).reshape(-1, 2)
        self.box_height = np.array([f.height_m for f in world.furniture], dtype=float)

        points, reach, owner = [], [], []
        for i, f in enumerate(world.furniture):
            pts = top_samples(*f.center_m, *f.size_m, f.height_m)
            points.append(pts)
            reach.append(np.full(len(pts), furn_reach))
            owner.append(np.full(len(pts), i))
        self.n_furniture_points = sum(len(p) for p in points)
        self.sample_counts = np.array([len(p) for p in points], dtype=float)
        self.object_xyz: list[tuple[float, float, float]] = []
        for p in self.placements:
            ox, oy, top = world.object_position(p)
            self.object_xyz.append((ox, oy, top))
            points.append(np.array([[ox, oy, top - p.object_height_m / 2], [ox, oy, top]]))
            reach.append(np.full(2, obj_reach))
            owner.append(np.full(2, -1))
        self.points = np.concatenate(points) if points else np.zeros((0, 3))
        self.reach = np.concatenate(reach) if reach else np.zeros(0)
        self.owner = np.concatenate(owner).astype(int) if owner else np.zeros(0, int)
        self.furniture_owner = self.owner[: self.n_furniture_points]

    # --- the rule ------------------------------------------------------------------------
    def in_view(self, x: float, y: float, yaw: float) -> np.ndarray:
        """(N,) bool: which of the scene's sample points are in view from pose (x, y, yaw)."""
        h = self.sensor_height
        d = self.points - np.array([x, y, h])
        horiz = np.hypot(d[:, 0], d[:, 1])
        bearing = wrap(np.arctan2(d[:, 1], d[:, 0]) - yaw)
        elevation = np.arctan2(d[:, 2], horiz)
        dist = np.sqrt(horiz * horiz + d[:, 2] * d[:, 2])
        ok = (
            (np.abs(bearing) <= self.half_hfov + _ANGLE_EPS)
            & (np.abs(elevation) <= self.half_vfov + _ANGLE_EPS)
            & (dist >= self.min_range)
            & (dist <= self.reach)
        )
        idx = np.flatnonzero(ok)
        if idx.size:
            q = self.points[idx]
            hidden = self._wall_blocked(x, y, q[:, :2])
            keep = ~hidden
            hidden[keep] = self._box_blocked(x, y, h, q[keep], self.owner[idx[keep]])
            ok[idx[hidden]] = False
        return ok

    def _wall_blocked(self, x: float, y: float, q: np.ndarray) -> np.ndarray:
        """(M,) bool: segment (x, y) -> q[m] shares a point with some wall (closed segments)."""
        if len(self.wall_a) == 0 or len(q) == 0:
            return np.zeros(len(q), bool)
        a, b = self.wall_a[None, :, :], self.wall_b[None, :, :]  # (1, W, 2)
        p = np.array([x, y])[None, None, :]
        qq = q[:, None, :]  # (M, 1, 2)

        def orient(o: np.ndarray, u: np.ndarray, v: np.ndarray) -> np.ndarray:
            return (u[..., 0] - o[..., 0]) * (v[..., 1] - o[..., 1]) - (u[..., 1] - o[..., 1]) * (
                v[..., 0] - o[..., 0]
            )

        d1, d2 = orient(a, b, p), orient(a, b, qq)  # (1, W), (M, W)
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

    def _box_blocked(
        self, x: float, y: float, h: float, q: np.ndarray, owner: np.ndarray
    ) -> np.ndarray:
        """(M,) bool: the sight line to q[m] passes through some footprint below its height."""
        if len(self.box_lo) == 0 or len(q) == 0:
            return np.zeros(len(q), bool)
        t0 = np.zeros((len(q), len(self.box_lo)))
        t1 = np.ones_like(t0)
        for axis, origin in ((0, x), (1, y)):
            dv = (q[:, axis] - origin)[:, None]  # (M, 1)
            lo, hi = self.box_lo[None, :, axis], self.box_hi[None, :, axis]  # (1, F)
            flat = np.abs(dv) < _PARALLEL_EPS
            safe = np.where(flat, 1.0, dv)
            ta, tb = (lo - origin) / safe, (hi - origin) / safe
            t_enter, t_leave = np.minimum(ta, tb), np.maximum(ta, tb)
            inside = (lo <= origin) & (origin <= hi)  # (1, F): for segments parallel to the slab
            t_enter = np.where(flat, np.where(inside, -np.inf, np.inf), t_enter)
            t_leave = np.where(flat, np.where(inside, np.inf, -np.inf), t_leave)
            t0, t1 = np.maximum(t0, t_enter), np.minimum(t1, t_leave)
        dz = (q[:, 2] - h)[:, None]
        z_low = np.minimum(h + t0 * dz, h + t1 * dz)
        blocked = (t0 <= t1) & (z_low < self.box_height[None, :] - HEIGHT_EPS_M)
        blocked &= owner[:, None] != np.arange(len(self.box_lo))[None, :]  # not its own top
        return blocked.any(axis=1)

    # --- per item ------------------------------------------------------------------------
    def view(self, x: float, y: float, yaw: float) -> View:
        ok = self.in_view(x, y, yaw)
        nf = self.n_furniture_points
        seen_counts = np.bincount(self.furniture_owner[ok[:nf]], minlength=len(self.box_lo))
        fraction = seen_counts / np.maximum(self.sample_counts, 1.0)
        objects = ok[nf:].reshape(-1, 2).any(axis=1)
        return View(
            furniture_fraction=fraction,
            furniture_seen=fraction >= FURNITURE_VISIBLE_FRACTION - 1e-12,
            objects_seen=objects,
        )

    def perceive(
        self, x: float, y: float, yaw: float
    ) -> tuple[list[FurniturePercept], list[ObjectPercept]]:
        v = self.view(x, y, yaw)
        furniture = []
        for i in np.flatnonzero(v.furniture_seen):
            f = self.world.furniture[i]
            cx, cy = f.center_m
            furniture.append(
                FurniturePercept(
                    id=f.id,
                    category=f.category,
                    names=list(f.names),
                    table_like=f.table_like,
                    has_top=f.has_top,
                    center_x_m=cx,
                    center_y_m=cy,
                    size_x_m=f.size_m[0],
                    size_y_m=f.size_m[1],
                    height_m=f.height_m,
                    front_yaw_rad=f.front_yaw_rad,
                    bearing_rad=float(wrap(math.atan2(cy - y, cx - x) - yaw)),
                    range_m=math.hypot(cx - x, cy - y),
                )
            )
        objects = []
        for k in np.flatnonzero(v.objects_seen):
            ox, oy, oz = self.object_xyz[k]
            objects.append(
                ObjectPercept(
                    name=self.placements[k].object,
                    x_m=ox,
                    y_m=oy,
                    z_m=oz,
                    bearing_rad=float(wrap(math.atan2(oy - y, ox - x) - yaw)),
                    range_m=math.hypot(ox - x, oy - y),
                )
            )
        return furniture, objects


_SCENES: dict[tuple[int, str], tuple[World, Scene]] = {}
_MAX_SCENES = 32


def scene_for(world: World, scenario_id: str) -> Scene:
    """The cached :class:`Scene` of (world, scenario); KeyError for an unknown scenario."""
    k = (id(world), scenario_id)
    hit = _SCENES.get(k)
    if hit is not None and hit[0] is world:
        return hit[1]
    scene = Scene(world, scenario_id)
    if len(_SCENES) >= _MAX_SCENES:
        _SCENES.clear()
    _SCENES[k] = (world, scene)
    return scene


def perceive(
    world: World, scenario_id: str, x: float, y: float, yaw: float
) -> tuple[list[FurniturePercept], list[ObjectPercept]]:
    """Furniture and small objects perceived from pose (x, y, yaw) under the oracle's rule."""
    return scene_for(world, scenario_id).perceive(x, y, yaw)
