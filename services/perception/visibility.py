"""The perception oracle's visibility rule (pure logic, no bus): what the Kinect sees.

The paper's simulation rule: an item is perceived when it is inside the viewing cone, close
enough, and not hidden. Here, exactly:

* The sight rule itself (cone, ranges, walls, 2.5-D furniture) is :class:`shared.sensing.Sight`,
  applied here to the true world with no margins; the class range is
  ``furniture_recognition_range_m`` for furniture samples and
  ``small_object_recognition_range_m`` for small objects.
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
from shared.sensing import Sight, top_samples, wrap
from shared.world import Placement, World

FURNITURE_VISIBLE_FRACTION = 0.20
"""A furniture item is perceived when at least this fraction of its top samples is in view."""
SAMPLE_SPACING_M = 0.10
"""Approximate spacing of the furniture top-surface sample grid."""
SAMPLE_INSET_M = 0.02
"""Distance of the outermost samples from the footprint's edges."""


@dataclass(frozen=True, kw_only=True)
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
        furn_reach = min(s.max_range_m, s.furniture_recognition_range_m)
        obj_reach = min(s.max_range_m, s.small_object_recognition_range_m)
        boxes = [(f.box, f.height_m) for f in world.furniture]
        self.sight = Sight(s, list(world.walls), boxes)
        self.n_boxes = len(boxes)

        points, reach, owner = [], [], []
        for i, f in enumerate(world.furniture):
            pts = top_samples(*f.center_m, *f.size_m, f.height_m, SAMPLE_SPACING_M, SAMPLE_INSET_M)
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
        return self.sight.in_view(self.points, self.reach, x, y, yaw, self.owner)

    # --- per item ------------------------------------------------------------------------
    def view(self, x: float, y: float, yaw: float) -> View:
        ok = self.in_view(x, y, yaw)
        nf = self.n_furniture_points
        seen_counts = np.bincount(self.furniture_owner[ok[:nf]], minlength=self.n_boxes)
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
