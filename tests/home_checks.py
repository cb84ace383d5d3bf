"""Checks of a home that tests of several home folders share."""

from __future__ import annotations

import math

import numpy as np

from services.perception.visibility import Scene
from shared.occupancy import world_grid
from shared.world import World

MIN_VIEWING_PLACES = 5
"""An object must be seen from at least this many places of a 0.2 m grid (0.2 m^2), at 0.8
to 2.4 m, not from one lucky spot."""


def poorly_seen(world: World) -> list[str]:
    """Every scenario object and distractor seen from fewer than ``MIN_VIEWING_PLACES``
    places the robot can drive to from its start, facing it (empty: all are well seen)."""
    r = world.robot
    grid = world_grid(world, inflation_m=0.35, furniture=True)  # as the planner keeps
    assert not grid.blocked[grid.cell(r.start_x_m, r.start_y_m)], "the start is blocked"
    reach = grid.reachable_from((r.start_x_m, r.start_y_m))
    scenes = {s.id: Scene(world, s.id) for s in world.scenarios}
    placed = [(s.id, s.target) for s in world.scenarios]
    placed += [(world.scenarios[0].id, p) for p in world.distractors]
    out = []
    for sid, p in placed:
        ox, oy, _ = world.object_position(p)
        room = world.room(world.furniture_by_id(p.on).room)
        b = room.bounds
        places = 0
        for x in np.arange(b.xmin + 0.15, b.xmax, 0.2):
            for y in np.arange(b.ymin + 0.15, b.ymax, 0.2):
                if not (room.contains(x, y) and reach(x, y)):
                    continue
                if not 0.8 <= math.hypot(ox - x, oy - y) <= 2.4:
                    continue
                _, objects = scenes[sid].perceive(x, y, math.atan2(oy - y, ox - x))
                places += any(o.name == p.object for o in objects)
            if places >= MIN_VIEWING_PLACES:
                break
        if places < MIN_VIEWING_PLACES:
            out.append(
                f"{world.name}: the {p.object} on {p.on} is seen from {places} reachable places"
            )
    return out
