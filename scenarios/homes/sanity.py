"""The physical sanity of a home, checked on the loaded world (``shared.world.load_world``).

:func:`problems` lists what is wrong (an empty list: the home is sane):

* 2 to 6 rooms, 3 to 6 scenarios;
* no two furniture footprints overlap, each inside its room;
* every door at least :data:`MIN_DOOR_M` wide, and no furniture within
  :data:`scenarios.homes.placing.DOOR_CLEAR_M` of its middle;
* every target on a top (``has_top``) no higher than ``MAX_TOP_M``;
* the start free, and every room reachable from it: a cell of the room connected to the
  start's cell on ``shared.occupancy.world_grid(world, inflation_m=radius + 0.1,
  furniture=True)``; so is every door's entry pose on both sides (``World.entry_pose``,
  where a robot stands after walking through it);
* every scenario's object perceivable from some reachable pose
  (``services.experiment.shortest.shortest_to_view_m`` is finite).
"""

from __future__ import annotations

import math

import cv2
import numpy as np

from scenarios.homes.placing import DOOR_CLEAR_M, gap
from scenarios.homes.scenes import MAX_TOP_M
from services.experiment.shortest import shortest_to_view_m
from shared.occupancy import world_grid
from shared.world import World

MIN_DOOR_M = 0.8
INFLATION_MARGIN_M = 0.1
"""The reachability grid keeps the robot this far beyond its radius from obstacles."""


def _overlap(a, b) -> bool:
    return min(a.xmax, b.xmax) - max(a.xmin, b.xmin) > 1e-9 and (
        min(a.ymax, b.ymax) - max(a.ymin, b.ymin) > 1e-9
    )


def layout_problems(world: World) -> list[str]:
    """What is wrong with the rooms, doors, furniture and targets (no path planning)."""
    out = []
    if not 2 <= len(world.rooms) <= 6:
        out.append(f"{len(world.rooms)} rooms (expected 2 to 6)")
    if not 3 <= len(world.scenarios) <= 6:
        out.append(f"{len(world.scenarios)} scenarios (expected 3 to 6)")
    items = list(world.furniture)
    for i, f in enumerate(items):
        rb = world.room(f.room).bounds
        b = f.box
        if b.xmin < rb.xmin or b.ymin < rb.ymin or b.xmax > rb.xmax or b.ymax > rb.ymax:
            out.append(f"{f.id} is not inside its room {f.room}")
        for g in items[i + 1 :]:
            if _overlap(b, g.box):
                out.append(f"{f.id} overlaps {g.id}")
    for d in world.doors:
        if d.width_m < MIN_DOOR_M - 1e-9:
            out.append(f"door {d.id} is {d.width_m:.2f} m wide (at least {MIN_DOOR_M})")
        for f in items:
            if f.box.distance(*d.center) < DOOR_CLEAR_M - 1e-9:
                out.append(f"{f.id} is within {DOOR_CLEAR_M} m of door {d.id}'s middle")
    for s in world.scenarios:
        top = world.furniture_by_id(s.target.on)
        if not top.has_top or top.height_m > MAX_TOP_M:
            out.append(f"scenario {s.id}: {top.id} has no top an object can be found on")
    return out


def reach_problems(world: World, resolution_m: float = 0.1) -> list[str]:
    """Rooms the robot cannot reach from its start, objects it cannot see from anywhere."""
    r = world.robot
    grid = world_grid(
        world,
        inflation_m=r.radius_m + INFLATION_MARGIN_M,
        resolution_m=resolution_m,
        furniture=True,
    )
    if grid.blocked[grid.cell(r.start_x_m, r.start_y_m)]:
        return [f"the start ({r.start_x_m}, {r.start_y_m}) is not free"]
    free = (~grid.blocked).astype(np.uint8)
    _, labels = cv2.connectedComponents(free, connectivity=8)
    reached = labels == labels[grid.cell(r.start_x_m, r.start_y_m)]
    out = []
    rows, cols = np.indices(reached.shape)
    xs = grid.x0 + (cols + 0.5) * grid.res
    ys = grid.y0 + (rows + 0.5) * grid.res
    for d in world.doors:
        for room_id in d.between:
            e = world.entry_pose(room_id, d.id)
            if not reached[grid.cell(e.x_m, e.y_m)]:
                out.append(f"the entry pose of door {d.id} into {room_id} is blocked or cut off")
    for room in world.rooms:
        b = room.bounds
        inside = (xs > b.xmin) & (xs < b.xmax) & (ys > b.ymin) & (ys < b.ymax)
        if not (inside & reached).any():
            out.append(f"room {room.id} cannot be reached from the start")
    for s in world.scenarios:
        if not math.isfinite(shortest_to_view_m(world, s.id)):
            out.append(f"scenario {s.id}: the {s.target.object} is seen from no reachable pose")
    return out


def problems(world: World, resolution_m: float = 0.1) -> list[str]:
    """Everything wrong with a home; empty when it is sane."""
    return layout_problems(world) or reach_problems(world, resolution_m)


def min_furniture_gap_m(world: World, a: str, b: str) -> float:
    """The distance between two furniture footprints (0 when they touch)."""
    return gap(world.furniture_by_id(a).box, world.furniture_by_id(b).box)
