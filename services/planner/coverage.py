"""Which parts of a room the robot has looked at: the basis of active search.

Cells of ``cell_m`` over the room; a cell counts as seen once an item of table height
there (``probe_height_m``) would have been in the viewing cone, beyond the sensor's near
limit (``near_limit_m``: its minimum range, or the cone's lower edge) and within furniture
recognition range, and hidden neither by a wall (the known structure) nor by furniture the
robot has perceived (2.5-D: the sight line passes below that furniture's top). A cell none
of whose points can hold a small table's centre (one at least ``min_item_half_m`` from every
wall and perceived item) is seen from the start: under furniture, or within a few
centimetres of it (the 10 cm gap between a couch and the table behind it hides nothing). A
cell whose centre is nearer than that half-size may still hold one in its other points: the
nightstand in the half-metre gap between a bed and a wall. Each cell may carry a weight (how
promising it is, from the grounding); headings and lookouts are chosen to show the most
weight not yet seen.
"""

from __future__ import annotations

import math

import numpy as np

from shared.geometry import Box, Point


def near_limit_m(drop_m: float, min_range_m: float, vfov_rad: float) -> float:
    """The horizontal distance inside which a point ``drop_m`` below (or above) the sensor
    is out of sight: nearer than the minimum range, or outside the vertical field of view."""
    dz = abs(drop_m)
    by_range = math.sqrt(max(min_range_m * min_range_m - dz * dz, 0.0))
    half = vfov_rad / 2
    by_cone = dz / math.tan(half) if half < math.pi / 2 else 0.0
    return max(by_range, by_cone)


class Coverage:
    def __init__(
        self,
        room: Box,
        walls: list[tuple[Point, Point]],
        fov_rad: float,
        range_m: float,
        sensor_height_m: float,
        cell_m: float = 0.25,
        probe_height_m: float = 0.6,
        min_item_half_m: float = 0.2,
        inside=None,
        min_range_m: float = 0.0,
        vfov_rad: float = math.pi,
    ) -> None:
        """``inside(x, y)``: whether a point is in the room (an L-shaped room's bounds hold
        other space: nothing there to look for). ``min_range_m`` and ``vfov_rad`` are the
        sensor's: a probe too close, or below the cone's lower edge, is not seen."""
        self.room, self.fov, self.range = room, fov_rad, range_m
        self.h_sensor, self.h_probe = sensor_height_m, probe_height_m
        self.near_m = near_limit_m(sensor_height_m - probe_height_m, min_range_m, vfov_rad)
        xs = np.arange(room.xmin + cell_m / 2, room.xmax, cell_m)
        ys = np.arange(room.ymin + cell_m / 2, room.ymax, cell_m)
        gx, gy = np.meshgrid(xs, ys)
        self.pts = np.stack([gx.ravel(), gy.ravel()], axis=1)
        self.walls = np.array([[p[0], p[1], q[0], q[1]] for p, q in walls], float)
        # no table's centre can be this close to a wall: nothing to look for in a cell none
        # of whose points can hold one
        self.clear_m = max(min_item_half_m - cell_m / 2, 0.0)
        self.seen = self._wall_distance(self.pts) < self.clear_m
        if inside is not None:
            self.seen |= ~np.array([inside(px, py) for px, py in self.pts], bool)
        self.inside = inside
        self.min_item_half_m = min_item_half_m
        self.boxes: list[tuple[Box, float]] = []

    def _wall_distance(self, pts: np.ndarray) -> np.ndarray:
        px, py = pts[:, 0], pts[:, 1]
        best = np.full(len(pts), np.inf)
        for x0, y0, x1, y1 in self.walls:
            dx, dy = x1 - x0, y1 - y0
            t = np.clip(((px - x0) * dx + (py - y0) * dy) / max(dx * dx + dy * dy, 1e-12), 0, 1)
            best = np.minimum(best, np.hypot(px - (x0 + t * dx), py - (y0 + t * dy)))
        return best

    def add_furniture(self, box: Box, height_m: float) -> None:
        """A perceived item: it can hide what is behind it, and its footprint is known."""
        self.boxes.append((box, height_m))
        m = self.clear_m
        taken = (
            (self.pts[:, 0] >= box.xmin - m)
            & (self.pts[:, 0] <= box.xmax + m)
            & (self.pts[:, 1] >= box.ymin - m)
            & (self.pts[:, 1] <= box.ymax + m)
        )
        self.seen |= taken

    def _visible(self, x: float, y: float, pts: np.ndarray) -> np.ndarray:
        """Points whose sight line from (x, y) crosses no wall and passes over every
        perceived item (vectorised segment and slab tests)."""
        ok = np.ones(len(pts), bool)
        px, py = pts[:, 0], pts[:, 1]
        for x0, y0, x1, y1 in self.walls:
            d1 = (x1 - x0) * (y - y0) - (y1 - y0) * (x - x0)
            d2 = (x1 - x0) * (py - y0) - (y1 - y0) * (px - x0)
            d3 = (px - x) * (y0 - y) - (py - y) * (x0 - x)
            d4 = (px - x) * (y1 - y) - (py - y) * (x1 - x)
            ok &= ~((d1 * d2 < 0) & (d3 * d4 < 0))
        dx, dy = px - x, py - y
        for box, height in self.boxes:
            if box.contains(x, y):
                continue
            with np.errstate(divide="ignore", invalid="ignore"):
                tx0, tx1 = (box.xmin - x) / dx, (box.xmax - x) / dx
                ty0, ty1 = (box.ymin - y) / dy, (box.ymax - y) / dy
            tx0, tx1 = (
                np.where(dx == 0, -np.inf, np.minimum(tx0, tx1)),
                np.where(dx == 0, np.inf, np.maximum(tx0, tx1)),
            )
            ty0, ty1 = (
                np.where(dy == 0, -np.inf, np.minimum(ty0, ty1)),
                np.where(dy == 0, np.inf, np.maximum(ty0, ty1)),
            )
            inside_x = (dx != 0) | ((x >= box.xmin) & (x <= box.xmax))
            inside_y = (dy != 0) | ((y >= box.ymin) & (y <= box.ymax))
            t0 = np.maximum(np.maximum(tx0, ty0), 0.0)
            t1 = np.minimum(np.minimum(tx1, ty1), 1.0)
            crosses = inside_x & inside_y & (t0 < t1) & (t1 < 0.999)
            z_exit = self.h_sensor + t1 * (self.h_probe - self.h_sensor)
            ok &= ~(crosses & (z_exit < height))
        return ok

    def observe(self, x: float, y: float, yaw: float) -> int:
        """Mark what the cone shows from this pose; the number of newly seen cells."""
        d = self.pts - (x, y)
        dist = np.hypot(d[:, 0], d[:, 1])
        bearing = np.abs((np.arctan2(d[:, 1], d[:, 0]) - yaw + math.pi) % (2 * math.pi) - math.pi)
        cand = ~self.seen & (dist >= self.near_m) & (dist <= self.range) & (bearing <= self.fov / 2)
        if not cand.any():
            return 0
        idx = np.flatnonzero(cand)
        vis = self._visible(x, y, self.pts[idx])
        self.seen[idx[vis]] = True
        return int(vis.sum())

    @property
    def fraction_seen(self) -> float:
        return float(self.seen.mean()) if len(self.seen) else 1.0

    def best_heading(self, x: float, y: float, weight: np.ndarray) -> tuple[float, float]:
        """The heading whose cone would show the most unseen weight from here, and it."""
        live = ~self.seen & (weight > 0)
        d = self.pts - (x, y)
        dist = np.hypot(d[:, 0], d[:, 1])
        live &= (dist >= self.near_m) & (dist <= self.range)
        if not live.any():
            return 0.0, 0.0
        idx = np.flatnonzero(live)
        idx = idx[self._visible(x, y, self.pts[idx])]
        if not len(idx):
            return 0.0, 0.0
        bearings = np.arctan2(d[idx, 1], d[idx, 0])
        w = weight[idx]
        best = (0.0, 0.0)
        for h in np.linspace(-math.pi, math.pi, 36, endpoint=False):
            diff = np.abs((bearings - h + math.pi) % (2 * math.pi) - math.pi)
            value = float(w[diff <= self.fov / 2].sum())
            if value > best[1]:
                best = (float(h), value)
        return best

    def best_lookout(
        self,
        x: float,
        y: float,
        free,
        weight: np.ndarray,
        step_m: float = 0.5,
        min_away_m: float = 0.75,
    ) -> Point | None:
        """The free point (at least ``min_away_m`` away) whose all-round view shows the most
        unseen weight per metre of travel."""
        live = ~self.seen & (weight > 0)
        if not live.any():
            return None
        pts, w = self.pts[live], weight[live]
        best, best_value = None, 0.0
        r = self.room
        for gx in np.arange(r.xmin + 0.4, r.xmax - 0.3, step_m):
            for gy in np.arange(r.ymin + 0.4, r.ymax - 0.3, step_m):
                if not free(gx, gy) or math.hypot(gx - x, gy - y) < min_away_m:
                    continue
                if self.inside is not None and not self.inside(gx, gy):
                    continue
                d = np.hypot(pts[:, 0] - gx, pts[:, 1] - gy)
                near = (d <= self.range * 0.9) & (d >= max(0.6, self.near_m))
                if not near.any():
                    continue
                vis = self._visible(gx, gy, pts[near])
                value = float(w[near][vis].sum()) / (1.0 + 0.5 * math.hypot(gx - x, gy - y))
                if value > best_value:
                    best, best_value = (float(gx), float(gy)), value
        return best
