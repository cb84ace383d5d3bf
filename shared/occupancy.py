"""The robot's map: known structure (walls) plus furniture it has perceived, on a grid.

Cells are ``resolution_m`` wide; ``blocked`` marks cells whose centre is closer than the
inflation radius to an obstacle, so a point robot planned on it keeps the real robot clear.
``plan()`` is A* (8-connected, octile heuristic) with a soft clearance cost, followed by
line-of-sight shortcutting, so paths are short and straight.
"""

from __future__ import annotations

import heapq
import math

import cv2
import numpy as np

from shared.geometry import Box, Point
from shared.world import World

SQRT2 = math.sqrt(2.0)


class OccupancyGrid:
    def __init__(
        self,
        bounds: Box,
        walls: list[tuple[Point, Point]],
        resolution_m: float = 0.1,
        inflation_m: float = 0.3,
        comfort_m: float = 0.6,
        tight_m: float | None = None,
    ) -> None:
        """``tight_m`` (at most ``inflation_m``): the clearance a path may squeeze down to
        where no path keeps ``inflation_m`` (a gap between a bed and a dresser a robot fits
        through, slowly); None keeps every path ``inflation_m`` clear."""
        self.res = resolution_m
        self.tight_m = inflation_m if tight_m is None else min(tight_m, inflation_m)
        pad = 2 * resolution_m  # walls on the bounds must fall inside the raster
        self.x0, self.y0 = bounds.xmin - pad, bounds.ymin - pad
        self.w = int(math.ceil((bounds.xmax - bounds.xmin + 2 * pad) / resolution_m))
        self.h = int(math.ceil((bounds.ymax - bounds.ymin + 2 * pad) / resolution_m))
        self.inflation_m, self.comfort_m = inflation_m, comfort_m
        # obstacles are drawn at 4x resolution so thin walls and door edges are exact
        self._k = 4
        self._fine = np.zeros((self.h * self._k, self.w * self._k), np.uint8)
        for p, q in walls:
            cv2.line(self._fine, self._fine_px(p), self._fine_px(q), 255, 1)
        self.boxes: dict[str, Box] = {}
        self._update()

    # --- coordinates -------------------------------------------------------------------
    def _fine_px(self, p: Point) -> tuple[int, int]:
        f = self.res / self._k
        return (int(round((p[0] - self.x0) / f)), int(round((p[1] - self.y0) / f)))

    def cell(self, x: float, y: float) -> tuple[int, int]:
        """(row, col) of a point; row grows with y."""
        return (
            min(max(int((y - self.y0) / self.res), 0), self.h - 1),
            min(max(int((x - self.x0) / self.res), 0), self.w - 1),
        )

    def center(self, rc: tuple[int, int]) -> Point:
        return (self.x0 + (rc[1] + 0.5) * self.res, self.y0 + (rc[0] + 0.5) * self.res)

    # --- obstacles ---------------------------------------------------------------------
    def add_box(self, key: str, box: Box) -> bool:
        """Add a perceived footprint; True when the map changed."""
        if self.boxes.get(key) == box:
            return False
        self.boxes[key] = box
        a, b = self._fine_px((box.xmin, box.ymin)), self._fine_px((box.xmax, box.ymax))
        cv2.rectangle(self._fine, a, b, 255, -1)
        self._update()
        return True

    def _update(self) -> None:
        free = (self._fine == 0).astype(np.uint8)
        dist_fine = cv2.distanceTransform(free, cv2.DIST_L2, 5) * (self.res / self._k)
        # distance at each coarse cell centre
        k = self._k
        self.clearance = dist_fine[k // 2 :: k, k // 2 :: k][: self.h, : self.w].astype(np.float32)
        self.blocked = self.clearance < self.inflation_m
        self.impassable = self.clearance < self.tight_m
        comfort = np.clip((self.comfort_m - self.clearance) / self.comfort_m, 0.0, 1.0)
        self.extra_cost = (2.0 * comfort**2).astype(np.float32)
        self._labels: np.ndarray | None = None  # connected free space, labelled when asked

    def clearance_at(self, x: float, y: float) -> float:
        return float(self.clearance[self.cell(x, y)])

    def free(self, x: float, y: float) -> bool:
        return not self.blocked[self.cell(x, y)]

    def reachable_from(self, start: Point):
        """A test ``(x, y) -> bool``: is the point's cell free and joined to ``start``'s
        (the nearest free cell to it) by cells a path may take (squeezing to ``tight_m``
        where it must), on the map as it is now."""
        s = self.nearest_free(self.cell(*start))
        if s is None:
            return lambda x, y: False
        if self._labels is None:  # 4-connected, as A* cuts no blocked corner
            passable = (~self.impassable).astype(np.uint8)
            self._labels = cv2.connectedComponents(passable, connectivity=4)[1]
        mine = (self._labels == self._labels[s]) & ~self.blocked
        return lambda x, y: bool(mine[self.cell(x, y)])

    # --- planning ----------------------------------------------------------------------
    def nearest_free(self, rc: tuple[int, int], max_r: int = 6) -> tuple[int, int] | None:
        if not self.blocked[rc]:
            return rc
        best = None
        for r in range(1, max_r + 1):
            for dr in range(-r, r + 1):
                for dc in range(-r, r + 1):
                    q = (rc[0] + dr, rc[1] + dc)
                    if 0 <= q[0] < self.h and 0 <= q[1] < self.w and not self.blocked[q]:
                        d = dr * dr + dc * dc
                        if best is None or d < best[0]:
                            best = (d, q)
            if best:
                return best[1]
        return None

    def plan(self, start: Point, goal: Point) -> list[Point] | None:
        """A collision-free path of waypoints from ``start`` to ``goal`` (None if none)."""
        s = self.nearest_free(self.cell(*start))
        g = self.nearest_free(self.cell(*goal))
        if s is None or g is None:
            return None
        came = self._astar(s, g, self.blocked)
        if came is None and self.tight_m < self.inflation_m:
            came = self._astar(s, g, self.impassable)  # only through a tight gap
        if came is None:
            return None
        cells = [g]
        while cells[-1] != s:
            cells.append(came[cells[-1]])
        cells.reverse()
        pts = [self.center(c) for c in self._shortcut(cells)]
        pts[0] = start
        if self.free(*goal):
            pts[-1] = goal
        return pts

    def _astar(self, s: tuple[int, int], g: tuple[int, int], blocked: np.ndarray) -> dict | None:
        extra, h, w = self.extra_cost, self.h, self.w
        gr, gc = g
        best = {s: 0.0}
        came: dict[tuple[int, int], tuple[int, int]] = {}
        heap = [(0.0, 0.0, s)]
        steps = (
            (1, 0, 1.0),
            (-1, 0, 1.0),
            (0, 1, 1.0),
            (0, -1, 1.0),
            (1, 1, SQRT2),
            (1, -1, SQRT2),
            (-1, 1, SQRT2),
            (-1, -1, SQRT2),
        )
        closed = set()
        while heap:
            _, cost, cur = heapq.heappop(heap)
            if cur == g:
                return came
            if cur in closed:
                continue
            closed.add(cur)
            r, c = cur
            for dr, dc, step in steps:
                nr, nc = r + dr, c + dc
                if not (0 <= nr < h and 0 <= nc < w) or blocked[nr, nc]:
                    continue
                if dr and dc and (blocked[r, nc] or blocked[nr, c]):
                    continue
                nxt = (nr, nc)
                ncost = cost + step * (1.0 + extra[nr, nc])
                if ncost < best.get(nxt, math.inf):
                    best[nxt] = ncost
                    came[nxt] = cur
                    dy, dx = abs(nr - gr), abs(nc - gc)
                    hcost = (dx + dy) + (SQRT2 - 2.0) * min(dx, dy)
                    heapq.heappush(heap, (ncost + hcost, ncost, nxt))
        return None

    def line_free(self, a: tuple[int, int], b: tuple[int, int]) -> bool:
        n = max(abs(b[0] - a[0]), abs(b[1] - a[1])) * 2 + 1
        rows = np.rint(np.linspace(a[0], b[0], n)).astype(int)
        cols = np.rint(np.linspace(a[1], b[1], n)).astype(int)
        return not self.blocked[rows, cols].any()

    def segment_free(self, p: Point, q: Point) -> bool:
        return self.line_free(self.cell(*p), self.cell(*q))

    def _shortcut(self, cells: list[tuple[int, int]]) -> list[tuple[int, int]]:
        out = [cells[0]]
        i = 0
        while i < len(cells) - 1:
            j = len(cells) - 1
            while j > i + 1 and not self.line_free(cells[i], cells[j]):
                j -= 1
            out.append(cells[j])
            i = j
        return out


def world_grid(
    world: World,
    inflation_m: float,
    resolution_m: float = 0.1,
    furniture: bool = False,
    pad_m: float = 0.0,
    tight_m: float | None = None,
) -> OccupancyGrid:
    """The grid of a world's walls (and, with ``furniture``, every footprint), covering
    every room plus ``pad_m``: the one place a world's map is built."""
    xs = [p[0] for rm in world.rooms for p in rm.polygon_m]
    ys = [p[1] for rm in world.rooms for p in rm.polygon_m]
    grid = OccupancyGrid(
        Box(min(xs) - pad_m, min(ys) - pad_m, max(xs) + pad_m, max(ys) + pad_m),
        list(world.walls),
        resolution_m=resolution_m,
        inflation_m=inflation_m,
        tight_m=tight_m,
    )
    if furniture:
        for f in world.furniture:
            grid.add_box(f.id, f.box)
    return grid
