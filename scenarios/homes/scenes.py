"""What a furnished home is used for: the small objects of its scenarios, the distractors
lying about, and where the robot starts.

Targets go on tops that can hold them (``has_top``) no higher than :data:`MAX_TOP_M`, one
object kind per scenario and, while there are enough, one top per scenario; distractors go
on the other tops. The robot starts in a random room (the hallway more often than not), at
a spot at least :data:`START_CLEAR_M` from every wall and piece of furniture, facing any way.
"""

from __future__ import annotations

import math
import random
from dataclasses import dataclass

from scenarios.homes.parts import Parts
from scenarios.homes.plan import FloorPlan
from shared.geometry import Box

MAX_TOP_M = 1.1
"""The highest top an object is put on (the sensor sits at 1 m)."""
EDGE_M = 0.08
"""An object's middle stays this far inside its top's edge."""
START_CLEAR_M = 0.45
"""Free space around the robot's start (robot radius 0.25 m plus a margin)."""
HALLWAY_START_P = 0.6


@dataclass(frozen=True, kw_only=True)
class Placed:
    id: str
    room: str
    kind: str
    box: Box
    front_yaw_rad: float

    @property
    def center(self) -> tuple[float, float]:
        return (
            round((self.box.xmin + self.box.xmax) / 2, 3),
            round((self.box.ymin + self.box.ymax) / 2, 3),
        )

    @property
    def size(self) -> tuple[float, float]:
        return (round(self.box.xmax - self.box.xmin, 3), round(self.box.ymax - self.box.ymin, 3))


def _offset(rng: random.Random, item: Placed) -> list[float]:
    out = []
    for extent in item.size:
        room = max(extent / 2 - EDGE_M, 0.0)
        out.append(round(rng.uniform(-room, room) / 0.05) * 0.05 if room > 0 else 0.0)
    return [round(v, 2) for v in out]


def objects(
    rng: random.Random, parts: Parts, items: list[Placed], n_scenarios: int
) -> tuple[list[dict], list[dict]] | None:
    """(scenarios, distractors) as world-file entries, or None when the home has too few tops."""
    tops = [
        f for f in items if parts.item(f.kind).has_top and parts.item(f.kind).height_m <= MAX_TOP_M
    ]
    if not tops:
        return None
    kinds = rng.sample(list(parts.targets), min(n_scenarios, len(parts.targets)))
    order = rng.sample(tops, len(tops))
    scenarios, used = [], set()
    for i, spec in enumerate(kinds):
        top = order[i % len(order)]
        used.add(top.id)
        scenarios.append(
            {
                "id": spec.name.replace(" ", "_"),
                "object": spec.name,
                "names": list(spec.names),
                "on": top.id,
                "offset_m": _offset(rng, top),
                "object_height_m": spec.height_m,
            }
        )
    free = [f for f in order if f.id not in used]
    n_distractors = min(len(free), rng.randint(2, 4), len(parts.distractors))
    distractors = []
    for spec, top in zip(rng.sample(list(parts.distractors), n_distractors), free, strict=False):
        distractors.append(
            {
                "object": spec.name,
                "on": top.id,
                "offset_m": _offset(rng, top),
                "object_height_m": spec.height_m,
            }
        )
    return scenarios, distractors


def start_pose(rng: random.Random, plan: FloorPlan, items: list[Placed]) -> dict | None:
    """A free spot in a random room, any heading: ``{x_m, y_m, yaw_rad}``, or None."""
    halls = [r for r in plan.rooms if r.kind == "hallway"]
    rooms = list(plan.rooms)
    rng.shuffle(rooms)
    if halls and rng.random() < HALLWAY_START_P:
        rooms = halls + [r for r in rooms if r.kind != "hallway"]
    for room in rooms:
        b = room.box
        spots = []
        nx, ny = int((b.xmax - b.xmin) / 0.1), int((b.ymax - b.ymin) / 0.1)
        for i in range(nx + 1):
            for j in range(ny + 1):
                x, y = round(b.xmin + 0.1 * i, 2), round(b.ymin + 0.1 * j, 2)
                wall = min(x - b.xmin, b.xmax - x, y - b.ymin, b.ymax - y)
                if wall >= START_CLEAR_M and all(
                    f.box.distance(x, y) >= START_CLEAR_M for f in items
                ):
                    spots.append((x, y))
        if spots:
            x, y = rng.choice(spots)
            yaw = round(rng.uniform(-math.pi, math.pi), 4)
            return {"x_m": x, "y_m": y, "yaw_rad": yaw}
    return None
