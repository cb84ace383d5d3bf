"""Where to stand to see what may lie on a furniture top, from the robot's own sensor model.

The planner knows the structure's walls, the furniture it has perceived and its own sensor
(:class:`shared.sensing.Sight`, the rule the perception oracle applies to the true world). A
small object lying anywhere on a top has its middle at least :data:`PROBE_DZ_M` above it, so
a :class:`TopView` samples the top at that height and keeps which samples the robot has had
in view. A spot is worth how many still-unseen samples it shows while facing the middle of
what is unseen, judged with room to spare (:data:`MARGIN_RAD`, :data:`MARGIN_M`): the robot
stops near a chosen spot, not exactly on it. When the description says where on the top the
object lies ("the left end", "near the pillows"), the samples of that part count
:data:`FOCUS_WEIGHT` times, and the robot faces their middle: the one view of paper mode
shows the part named, and verified mode looks there first.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from shared.geometry import Box, Point
from shared.sensing import Sight, top_samples
from shared.world import SensorSpec

PROBE_DZ_M = 0.02
"""The least height of a small object's middle above the top it lies on."""
SPACING_M = 0.10
"""Spacing of the samples on a top."""
MARGIN_RAD = math.radians(3.0)
"""The cone is judged this much narrower on each side than it is."""
MARGIN_M = 0.10
"""... and its ranges this much shorter at either end."""
DIRECTIONS = 48
"""Candidate spots lie on rays in this many directions around the top ..."""
RING_STEP_M = 0.10
"""... every this far from its edge."""
NEAREST_M = 0.30
"""The nearest candidate to a top's edge (closer, the robot cannot stand in front of it)."""
BATCH = 64
"""Candidate spots judged at once (bounds the arrays of one evaluation)."""
FOCUS_WEIGHT = 10
"""A sample of the part of the top the description names counts as this many others ..."""
FOCUS_SHARE = 0.5
"""... the samples within this share of the top's longer side of the part's point."""


@dataclass(frozen=True, kw_only=True)
class Spot:
    """A place to look from: stand at (x_m, y_m) facing yaw_rad; it shows ``shows`` samples
    of the top not seen yet (those of a part named counted :data:`FOCUS_WEIGHT` times)."""

    x_m: float
    y_m: float
    yaw_rad: float
    shows: int


class TopView:
    """One furniture top as the robot's sensor would see it, and what of it has been seen."""

    def __init__(
        self,
        top: Box,
        height_m: float,
        sensor: SensorSpec,
        walls: list[tuple[Point, Point]],
        boxes: list[tuple[Box, float]],
        focus: Point | None = None,
    ) -> None:
        self.top, self.sensor, self.walls = top, sensor, walls
        self.others = [(b, h) for b, h in boxes if b != top]
        self.sight = Sight(sensor, walls, self.others, MARGIN_RAD, MARGIN_M)
        self.poses: list[tuple[float, float, float]] = []
        self.reach_m = min(sensor.max_range_m, sensor.small_object_recognition_range_m)
        cx, cy = top.center
        self.points = top_samples(
            cx, cy, top.xmax - top.xmin, top.ymax - top.ymin, height_m + PROBE_DZ_M, SPACING_M
        )
        self.seen = np.zeros(len(self.points), bool)
        self.weights = np.ones(len(self.points), np.int64)
        if focus is not None:
            near = np.hypot(self.points[:, 0] - focus[0], self.points[:, 1] - focus[1])
            longer = max(top.xmax - top.xmin, top.ymax - top.ymin)
            self.weights[near <= FOCUS_SHARE * longer] += FOCUS_WEIGHT - 1

    def shown(self, x: float, y: float, yaw: float) -> np.ndarray:
        """(n,) bool: the samples in view from pose (x, y, yaw)."""
        return self.sight.in_view(self.points, self.reach_m, x, y, yaw)

    def observe(self, x: float, y: float, yaw: float) -> None:
        self.poses.append((x, y, yaw))
        self.seen |= self.shown(x, y, yaw)

    def add_box(self, box: Box, height_m: float) -> None:
        """Furniture perceived since: it may hide part of the top, so what was seen is
        judged again from every pose looked from."""
        if box == self.top:
            return
        self.others.append((box, height_m))
        self.sight = Sight(self.sensor, self.walls, self.others, MARGIN_RAD, MARGIN_M)
        self.seen[:] = False
        poses = np.array(self.poses, float).reshape(-1, 3)
        for i in range(0, len(poses), BATCH):
            batch = poses[i : i + BATCH]
            self.seen |= self.sight.in_view_from(self.points, self.reach_m, batch).any(axis=0)

    @property
    def unseen_share(self) -> float:
        return float(np.count_nonzero(~self.seen)) / len(self.seen)

    def aim(self, x: float, y: float, fresh: bool = False) -> float:
        """The heading from (x, y) toward the top's middle (with ``fresh``, the middle of
        what is not seen yet)."""
        keep = ~self.seen if fresh and not self.seen.all() else np.ones(len(self.seen), bool)
        rest, w = self.points[keep], self.weights[keep]
        mx, my = np.average(rest[:, 0], weights=w), np.average(rest[:, 1], weights=w)
        return math.atan2(my - y, mx - x)

    def spot_at(self, x: float, y: float, fresh: bool = False) -> Spot:
        """Looking from (x, y): facing the middle of the top (with ``fresh``, of what is not
        seen yet), how many of its samples (not seen yet) are in view."""
        yaw = self.aim(x, y, fresh)
        shown = self.shown(x, y, yaw)
        if fresh:
            shown &= ~self.seen
        return Spot(x_m=x, y_m=y, yaw_rad=yaw, shows=int(self.weights[shown].sum()))

    def spots(
        self, free: Callable[[float, float], bool] = lambda x, y: True, fresh: bool = False
    ) -> list[Spot]:
        """Free places around the top that show some of it (with ``fresh``: some of it not
        seen yet), judged :data:`BATCH` places at a time."""
        cx, cy = self.top.center
        places = []
        for k in range(DIRECTIONS):
            a = 2 * math.pi * k / DIRECTIONS
            ux, uy = math.cos(a), math.sin(a)
            edge = _exit_distance(self.top, ux, uy)
            for extra in np.arange(NEAREST_M, self.reach_m + 1e-9, RING_STEP_M):
                x, y = cx + ux * (edge + extra), cy + uy * (edge + extra)
                if free(x, y):
                    places.append((x, y, self.aim(x, y, fresh)))
        out = []
        for i in range(0, len(places), BATCH):
            batch = places[i : i + BATCH]
            shown = self.sight.in_view_from(self.points, self.reach_m, np.array(batch, float))
            if fresh:
                shown &= ~self.seen[None, :]
            for (x, y, yaw), n in zip(batch, shown.astype(np.int64) @ self.weights, strict=True):
                if n:
                    out.append(Spot(x_m=x, y_m=y, yaw_rad=yaw, shows=int(n)))
        return out


def _exit_distance(box: Box, ux: float, uy: float) -> float:
    """Distance from the box centre to its boundary along unit direction (ux, uy)."""
    hx, hy = (box.xmax - box.xmin) / 2, (box.ymax - box.ymin) / 2
    tx = hx / abs(ux) if abs(ux) > 1e-9 else math.inf
    ty = hy / abs(uy) if abs(uy) > 1e-9 else math.inf
    return min(tx, ty)
