"""Placing furniture in one rectangular room: pieces, wall frames and the spacing rules.

A piece against a wall is built in the wall's frame: ``u`` runs along the wall, ``v`` is
the distance from it into the room. Its intrinsic front is named in that frame too: "in"
(away from the wall, into the room), "out" (toward the wall), "+u" or "-u" (along it).

The rules every placed piece keeps (:meth:`RoomFloor.fits`):

* inside the room, at least :data:`WALL_GAP_M` off every wall;
* no closer than :data:`DOOR_CLEAR_M` to the middle of any door, and clear of each door's
  corridor (:func:`door_corridor`: the door's width plus 0.1 m each side, straight in as
  far as where a robot stands after walking through it, with room around it);
* at least :data:`PASS_M` from every piece of another group (where the robot passes),
  except pieces of kinds the group may stand next to (kitchen units in a row);
* a free-standing group (dining table and chairs, an island) at least :data:`PASS_M` off
  every wall as well.
"""

from __future__ import annotations

import math
import random
from dataclasses import dataclass

from shared.geometry import Box, Point

WALL_GAP_M = 0.02
"""What is against a wall stands this far from it."""
DOOR_CLEAR_M = 1.0
"""No furniture nearer than this to a door's middle: the way through the door stays open."""
PASS_M = 0.6
"""Free space kept between groups of furniture and around free-standing ones."""
SIDES = ("south", "north", "west", "east")
_INWARD_YAW = {"south": math.pi / 2, "north": -math.pi / 2, "west": 0.0, "east": math.pi}
_OPPOSITE = {"south": "north", "north": "south", "west": "east", "east": "west"}


@dataclass(frozen=True, kw_only=True)
class Piece:
    kind: str
    box: Box
    front_yaw_rad: float


@dataclass(frozen=True, kw_only=True)
class Local:
    """A piece in a wall's frame: u from ``u0`` to ``u1`` along it, v from ``v0`` to ``v1``."""

    kind: str
    u0: float
    u1: float
    v0: float
    v1: float
    front: str = "in"


def door_corridor(axis: str, wall_m: float, lo_m: float, hi_m: float, depth_m: float) -> Box:
    """The box kept free around a door: its gap plus 0.1 m each side, ``depth_m`` into both
    rooms."""
    if axis == "x":
        return Box(wall_m - depth_m, lo_m - 0.1, wall_m + depth_m, hi_m + 0.1)
    return Box(lo_m - 0.1, wall_m - depth_m, hi_m + 0.1, wall_m + depth_m)


def opposite(side: str) -> str:
    return _OPPOSITE[side]


def gap(a: Box, b: Box) -> float:
    """The Euclidean distance between two boxes (0 when they touch or overlap)."""
    dx = max(a.xmin - b.xmax, b.xmin - a.xmax, 0.0)
    dy = max(a.ymin - b.ymax, b.ymin - a.ymax, 0.0)
    return math.hypot(dx, dy)


def yaw_of(side: str, front: str) -> float:
    inward = _INWARD_YAW[side]
    along = 0.0 if side in ("south", "north") else math.pi / 2
    return {
        "in": inward,
        "out": inward + math.pi if inward <= 0 else inward - math.pi,
        "+u": along,
        "-u": along - math.pi if along > 0 else math.pi,
    }[front]


class RoomFloor:
    """The pieces placed so far in one room, and where a new group may go."""

    def __init__(
        self, box: Box, door_centers: list[Point], corridors: list[Box], rng: random.Random
    ) -> None:
        self.box, self.doors, self.corridors, self.rng = box, door_centers, corridors, rng
        self.groups: list[list[Piece]] = []

    @property
    def pieces(self) -> list[Piece]:
        return [p for g in self.groups for p in g]

    def wall_length(self, side: str) -> float:
        b = self.box
        return b.xmax - b.xmin if side in ("south", "north") else b.ymax - b.ymin

    def to_world(self, side: str, u_center: float, item: Local) -> Piece:
        """A wall-frame piece at ``u_center`` (metres from the wall's low end) in the room."""
        b = self.box
        u0, u1 = u_center + item.u0, u_center + item.u1
        if side == "south":
            box = Box(b.xmin + u0, b.ymin + item.v0, b.xmin + u1, b.ymin + item.v1)
        elif side == "north":
            box = Box(b.xmin + u0, b.ymax - item.v1, b.xmin + u1, b.ymax - item.v0)
        elif side == "west":
            box = Box(b.xmin + item.v0, b.ymin + u0, b.xmin + item.v1, b.ymin + u1)
        else:
            box = Box(b.xmax - item.v1, b.ymin + u0, b.xmax - item.v0, b.ymin + u1)
        box = Box(*(round(c, 3) for c in (box.xmin, box.ymin, box.xmax, box.ymax)))
        return Piece(kind=item.kind, box=box, front_yaw_rad=round(yaw_of(side, item.front), 4))

    def fits(
        self,
        pieces: list[Piece],
        free_standing: bool = False,
        beside: frozenset[str] = frozenset(),
        clear_m: float = PASS_M,
    ) -> bool:
        b = self.box
        wall_m = clear_m if free_standing else WALL_GAP_M
        for p in pieces:
            q = p.box
            if (
                q.xmin < b.xmin + wall_m - 1e-9
                or q.ymin < b.ymin + wall_m - 1e-9
                or q.xmax > b.xmax - wall_m + 1e-9
                or q.ymax > b.ymax - wall_m + 1e-9
            ):
                return False
            if any(q.distance(*c) < DOOR_CLEAR_M for c in self.doors):
                return False
            if any(gap(q, c) <= 0.0 for c in self.corridors):
                return False
            for other in self.pieces:
                need = WALL_GAP_M if other.kind in beside and p.kind in beside else clear_m
                if gap(q, other.box) < need - 1e-9:
                    return False
        return True

    def place_on_wall(
        self,
        items: list[Local],
        sides: tuple[str, ...] = SIDES,
        tries: int = 60,
        beside: frozenset[str] = frozenset(),
    ) -> str | None:
        """Put a wall group somewhere along one of ``sides``; the side used, or None."""
        lo = min(i.u0 for i in items)
        hi = max(i.u1 for i in items)
        for _ in range(tries):
            side = self.rng.choice(sides)
            room_u = self.wall_length(side)
            first, last = WALL_GAP_M - lo, room_u - WALL_GAP_M - hi
            if last < first:
                continue
            u = round(first + (last - first) * self.rng.random(), 2)
            pieces = [self.to_world(side, u, i) for i in items]
            if self.fits(pieces, beside=beside):
                self.groups.append(pieces)
                return side
        return None

    def place_free(self, build, tries: int = 60, margin_m: float = PASS_M) -> bool:
        """Put a free-standing group ``build(cx, cy) -> pieces`` in the middle of the room,
        or, when the middle is taken, as near it as it fits (the spread of the tries grows)."""
        b = self.box
        mx, my = (b.xmin + b.xmax) / 2, (b.ymin + b.ymax) / 2
        for i in range(tries):
            spread = i / tries
            cx = mx + spread * (b.xmax - b.xmin) * (self.rng.random() - 0.5)
            cy = my + spread * (b.ymax - b.ymin) * (self.rng.random() - 0.5)
            pieces = build(round(cx, 2), round(cy, 2))
            if self.fits(pieces, free_standing=True, clear_m=margin_m):
                self.groups.append(pieces)
                return True
        return False
