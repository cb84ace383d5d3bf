"""Floor plans: axis-aligned rectangular rooms and the doors between them.

Two layouts:

* **hallway**: a hallway 1.5-2 m wide with rooms strung along both of its long sides, each
  room with a door into the hallway and, sometimes, a second door into its neighbour on the
  same side; built east-west and turned north-south by swapping x and y.
* **open**: one to three columns of rooms, one or two rooms per column, the rooms opening
  into each other: a door on every edge of a random spanning tree of the rooms' shared
  walls, plus some extra doors (rooms with two or three doors).

Doors are 0.8-1.0 m wide, in whichever wall two rooms share, at least
:data:`DOOR_JAMB_M` from that wall's ends. The plan has no walls: the loader derives them
(every room edge minus the door gaps).
"""

from __future__ import annotations

import random
from dataclasses import dataclass

from scenarios.homes.parts import Parts
from shared.geometry import Box, Point

DOOR_WIDTHS_M = (0.8, 0.85, 0.9, 0.95, 1.0)
DOOR_JAMB_M = 0.15
"""A door's edge stays at least this far from the end of its wall."""
SECOND_DOOR_P = 0.4
"""Chance that two neighbouring rooms get a door between them besides the tree's."""
ROOM_TYPES = ("living room", "bedroom", "kitchen", "dining room", "study", "guest room")


@dataclass(frozen=True, kw_only=True)
class PlanRoom:
    id: str
    kind: str
    names: tuple[str, ...]
    box: Box


@dataclass(frozen=True, kw_only=True)
class PlanDoor:
    """A gap in the wall at ``axis`` = ``wall_m`` ("x": a north-south wall) from lo to hi."""

    id: str
    between: tuple[str, str]
    axis: str
    wall_m: float
    lo_m: float
    hi_m: float

    @property
    def center(self) -> Point:
        mid = (self.lo_m + self.hi_m) / 2
        return (self.wall_m, mid) if self.axis == "x" else (mid, self.wall_m)


@dataclass(frozen=True, kw_only=True)
class FloorPlan:
    layout: str
    rooms: tuple[PlanRoom, ...]
    doors: tuple[PlanDoor, ...]

    def doors_of(self, room_id: str) -> list[PlanDoor]:
        return [d for d in self.doors if room_id in d.between]


def step(rng: random.Random, lo: float, hi: float, res: float = 0.05) -> float:
    """A uniform draw from [lo, hi] on a ``res`` lattice (so files hold short numbers)."""
    n = int(round((hi - lo) / res))
    return round(lo + res * rng.randint(0, max(n, 0)), 3)


def _room_kinds(rng: random.Random, n: int) -> list[str]:
    first = rng.choice(ROOM_TYPES[:2])
    rest = [k for k in ROOM_TYPES if k != first]
    return [first, *rng.sample(rest, n - 1)]


def _rooms(rng: random.Random, parts: Parts, kinds: list[str], boxes: list[Box]) -> list[PlanRoom]:
    out = []
    for kind, box in zip(kinds, boxes, strict=True):
        out.append(
            PlanRoom(
                id=kind.replace(" ", "_"),
                kind=kind,
                names=rng.choice(parts.room(kind).name_sets),
                box=box,
            )
        )
    return out


def _shared_wall(a: Box, b: Box) -> tuple[str, float, float, float] | None:
    """(axis, wall_m, lo, hi) of the wall two touching rooms share, or None."""
    for axis, a_hi, a_lo, b_lo, b_hi, span in (
        ("x", a.xmax, a.xmin, b.xmin, b.xmax, (a.ymin, a.ymax, b.ymin, b.ymax)),
        ("y", a.ymax, a.ymin, b.ymin, b.ymax, (a.xmin, a.xmax, b.xmin, b.xmax)),
    ):
        wall = a_hi if abs(a_hi - b_lo) < 1e-9 else a_lo if abs(a_lo - b_hi) < 1e-9 else None
        if wall is None:
            continue
        lo, hi = max(span[0], span[2]), min(span[1], span[3])
        if hi - lo > 1e-9:
            return axis, wall, lo, hi
    return None


def _door(rng: random.Random, a: PlanRoom, b: PlanRoom, ident: str) -> PlanDoor | None:
    wall = _shared_wall(a.box, b.box)
    if wall is None:
        return None
    axis, wall_m, lo, hi = wall
    widths = [w for w in DOOR_WIDTHS_M if w + 2 * DOOR_JAMB_M <= hi - lo]
    if not widths:
        return None
    width = rng.choice(widths)
    start = step(rng, lo + DOOR_JAMB_M, hi - DOOR_JAMB_M - width)
    return PlanDoor(
        id=ident,
        between=(a.id, b.id),
        axis=axis,
        wall_m=round(wall_m, 3),
        lo_m=start,
        hi_m=round(start + width, 3),
    )


LAYOUTS = ("hallway east-west", "hallway north-south", "open")


def draw_plan(rng: random.Random, parts: Parts, n_rooms: int, layout: str) -> FloorPlan:
    """A plan of ``n_rooms`` rooms in one of :data:`LAYOUTS`."""
    if layout == "open":
        return open_plan(rng, parts, n_rooms)
    plan = hallway_plan(rng, parts, n_rooms)
    return _transposed(plan) if layout == "hallway north-south" else plan


def hallway_plan(rng: random.Random, parts: Parts, n_rooms: int) -> FloorPlan:
    """A hallway (east-west) plus ``n_rooms - 1`` rooms along its two long sides."""
    kinds = _room_kinds(rng, n_rooms - 1)
    width = step(rng, *parts.room("hallway").side_m)
    sides: dict[str, list[int]] = {"south": [], "north": []}
    for i in range(len(kinds)):
        side = "south" if i == 0 else rng.choice(("south", "north"))
        sides[side].append(i)
    boxes: list[Box | None] = [None] * len(kinds)
    length = 0.0
    for side, members in sides.items():
        x = 0.0
        for i in members:
            along = step(rng, *parts.room(kinds[i]).side_m)
            depth = step(rng, *parts.room(kinds[i]).side_m)
            boxes[i] = (
                Box(x, -depth, x + along, 0.0)
                if side == "south"
                else Box(x, width, x + along, width + depth)
            )
            x = round(x + along, 3)
        length = max(length, x)
    hall = _rooms(rng, parts, ["hallway"], [Box(0.0, 0.0, length, width)])[0]
    rooms = _rooms(rng, parts, kinds, [b for b in boxes if b is not None])
    doors = []
    for r in rooms:
        d = _door(rng, hall, r, f"{r.id}_door")
        if d is not None:
            doors.append(d)
    for members in sides.values():
        for i, j in zip(members, members[1:], strict=False):
            if rng.random() < SECOND_DOOR_P:
                d = _door(rng, rooms[i], rooms[j], f"{rooms[i].id}_{rooms[j].id}_door")
                if d is not None:
                    doors.append(d)
    plan = FloorPlan(layout="hallway east-west", rooms=(hall, *rooms), doors=tuple(doors))
    return plan


def _transposed(plan: FloorPlan) -> FloorPlan:
    """The plan mirrored in the line y = x: an east-west hallway becomes north-south."""
    rooms = tuple(
        PlanRoom(
            id=r.id,
            kind=r.kind,
            names=r.names,
            box=Box(r.box.ymin, r.box.xmin, r.box.ymax, r.box.xmax),
        )
        for r in plan.rooms
    )
    doors = tuple(
        PlanDoor(
            id=d.id,
            between=d.between,
            axis="y" if d.axis == "x" else "x",
            wall_m=d.wall_m,
            lo_m=d.lo_m,
            hi_m=d.hi_m,
        )
        for d in plan.doors
    )
    return FloorPlan(layout="hallway north-south", rooms=rooms, doors=doors)


def open_plan(rng: random.Random, parts: Parts, n_rooms: int) -> FloorPlan:
    """``n_rooms`` rooms in columns of one or two, opening into each other."""
    n_cols = rng.randint((n_rooms + 1) // 2, min(n_rooms, 3))
    per_col = [1] * n_cols
    for _ in range(n_rooms - n_cols):
        per_col[rng.choice([c for c in range(n_cols) if per_col[c] == 1])] = 2
    height = step(rng, 6.4, 8.4) if 2 in per_col else step(rng, 3.6, 5.0)
    kinds = _room_kinds(rng, n_rooms)
    boxes, x = [], 0.0
    for count in per_col:
        width = step(rng, 3.2, 5.0)
        if count == 1:
            boxes.append(Box(x, 0.0, x + width, height))
        else:
            split = step(rng, 0.4 * height, 0.6 * height)
            boxes += [Box(x, 0.0, x + width, split), Box(x, split, x + width, height)]
        x = round(x + width, 3)
    rooms = _rooms(rng, parts, kinds, boxes)
    pairs = [
        (i, j)
        for i in range(len(rooms))
        for j in range(i + 1, len(rooms))
        if _shared_wall(rooms[i].box, rooms[j].box)
    ]
    rng.shuffle(pairs)
    group = list(range(len(rooms)))

    def root(i: int) -> int:
        while group[i] != i:
            i = group[i]
        return i

    doors = []
    for i, j in pairs:
        joins = root(i) != root(j)
        if joins or rng.random() < SECOND_DOOR_P / 2:
            d = _door(rng, rooms[i], rooms[j], f"{rooms[i].id}_{rooms[j].id}_door")
            if d is not None:
                doors.append(d)
                group[root(i)] = root(j)
    return FloorPlan(layout="open", rooms=tuple(rooms), doors=tuple(doors))
