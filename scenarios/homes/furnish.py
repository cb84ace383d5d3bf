"""Furnishing a room the way people do, by room type.

Beds stand with their head against a wall and a nightstand at one or both sides; couches
against a wall with a coffee table in front (0.4 m off) and end tables beside; the TV
stand on the wall across from the couch when it fits there; kitchen units (counters, the
stove, the sink, the fridge) in a row along a wall, sometimes a second row on another wall, and an
island in the middle of a big kitchen (a small table with chairs in a smaller one);
a dining table in the open with chairs around it and a sideboard against a wall; desks
against a wall with their chair in front; dressers, bookshelves, console tables and
sideboards against walls. Every front looks into the room. A required group that finds no
place (a bedroom without its bed) makes the room fail: the generator then tries the next
sub-seed.
"""

from __future__ import annotations

import math
import random

from scenarios.homes.parts import Parts
from scenarios.homes.placing import PASS_M, SIDES, WALL_GAP_M, Local, Piece, RoomFloor, opposite
from scenarios.homes.plan import step
from shared.geometry import Box

G = WALL_GAP_M
COFFEE_TABLE_GAP_M = 0.4
"""How far a coffee table stands in front of its couch."""
BESIDE_M = 0.05
"""Gap between a piece and the one it stands beside (nightstand and bed, chair and table)."""
ISLAND_CLEAR_M = 0.9
"""Work space kept around a kitchen island."""
BIG_KITCHEN_SIDE_M = 3.6
KITCHEN_UNITS = frozenset({"counter", "stove", "sink", "fridge"})


class Furnisher:
    def __init__(self, parts: Parts, rng: random.Random) -> None:
        self.parts, self.rng = parts, rng

    def dims(self, kind: str) -> tuple[float, float]:
        spec = self.parts.item(kind)
        return step(self.rng, *spec.width_m), step(self.rng, *spec.depth_m)

    def chance(self, p: float) -> bool:
        return self.rng.random() < p

    # --- wall groups (in a wall's frame) -------------------------------------------------
    def single(self, kind: str) -> list[Local]:
        w, d = self.dims(kind)
        return [Local(kind=kind, u0=-w / 2, u1=w / 2, v0=G, v1=G + d)]

    def bed(self, narrow: bool) -> list[Local]:
        w, d = self.dims("bed")
        if narrow:
            w = step(self.rng, 0.9, 1.0)
        items = [Local(kind="bed", u0=-w / 2, u1=w / 2, v0=G, v1=G + d)]
        nw, nd = self.dims("nightstand")
        ends = (1, -1) if self.chance(0.75) else (self.rng.choice((1, -1)),)
        for s in ends:
            near, far = s * (w / 2 + BESIDE_M), s * (w / 2 + BESIDE_M + nw)
            items.append(
                Local(kind="nightstand", u0=min(near, far), u1=max(near, far), v0=G, v1=G + nd)
            )
        return items

    def couch(self) -> list[Local]:
        cw, cd = self.dims("couch")
        tw, td = self.dims("coffee table")
        v = G + cd + COFFEE_TABLE_GAP_M
        items = [
            Local(kind="couch", u0=-cw / 2, u1=cw / 2, v0=G, v1=G + cd),
            Local(kind="coffee table", u0=-tw / 2, u1=tw / 2, v0=v, v1=v + td),
        ]
        n_end = self.rng.choice((0, 1, 1, 2))
        ends = (1, -1)[:n_end] if n_end != 1 else (self.rng.choice((1, -1)),)
        for s in ends:
            ew, ed = self.dims("end table")
            near, far = s * (cw / 2 + BESIDE_M), s * (cw / 2 + BESIDE_M + ew)
            items.append(
                Local(kind="end table", u0=min(near, far), u1=max(near, far), v0=G, v1=G + ed)
            )
        return items

    def seat_with(self, seat: str, kind: str) -> list[Local]:
        """``seat`` against the wall with ``kind`` (a desk's chair: in front of it)."""
        dw, dd = self.dims(kind)
        cw, cd = self.dims(seat)
        v = G + dd + 0.1
        return [
            Local(kind=kind, u0=-dw / 2, u1=dw / 2, v0=G, v1=G + dd),
            Local(kind=seat, u0=-cw / 2, u1=cw / 2, v0=v, v1=v + cd, front="out"),
        ]

    def armchair(self) -> list[Local]:
        aw, ad = self.dims("armchair")
        items = [Local(kind="armchair", u0=-aw / 2, u1=aw / 2, v0=G, v1=G + ad)]
        if self.chance(0.7):
            sw, sd = self.dims("side table")
            u = aw / 2 + BESIDE_M
            items.append(Local(kind="side table", u0=u, u1=u + sw, v0=G, v1=G + sd))
        return items

    def kitchen_row(self, appliances: bool, counters: int) -> list[Local]:
        kinds = ["counter"] * counters
        if appliances:
            kinds.insert(self.rng.randint(0, len(kinds)), "stove")
            if self.chance(0.7):
                kinds.insert(self.rng.randint(0, len(kinds)), "sink")
            kinds.insert(self.rng.choice((0, len(kinds))), "fridge")
        items, u = [], 0.0
        for kind in kinds:
            w, d = self.dims(kind)
            items.append(Local(kind=kind, u0=u, u1=u + w, v0=G, v1=G + d))
            u += w + G
        shift = (u - G) / 2
        return [
            Local(kind=i.kind, u0=i.u0 - shift, u1=i.u1 - shift, v0=i.v0, v1=i.v1) for i in items
        ]

    def table_at_wall(self) -> list[Local]:
        tw, td = self.dims("table")
        items = [Local(kind="table", u0=-tw / 2, u1=tw / 2, v0=G, v1=G + td)]
        for s, front in ((1, "-u"), (-1, "+u")):
            cw, cd = self.dims("chair")
            near, far = s * (tw / 2 + BESIDE_M), s * (tw / 2 + BESIDE_M + cd)
            v = G + (td - cw) / 2
            items.append(
                Local(
                    kind="chair", u0=min(near, far), u1=max(near, far), v0=v, v1=v + cw, front=front
                )
            )
        return items

    # --- free-standing groups (in the room's frame) --------------------------------------
    def dining(self, small: bool = False):
        tw, td = self.dims("dining table")
        if small:  # a table for four: the shortest of its kind, no chairs at the ends
            tw = self.parts.item("dining table").width_m[0]
        along_x = self.chance(0.5)
        per_side = 3 if tw >= 1.7 else 2
        ends = not small and self.chance(0.4)
        cw, cd = self.dims("chair")

        def build(cx: float, cy: float) -> list[Piece]:
            sx, sy = (tw, td) if along_x else (td, tw)
            table = Box.from_center(cx, cy, sx, sy)
            # its front is a long side
            front = round(math.pi / 2, 4) if along_x else 0.0
            out = [Piece(kind="dining table", box=_rounded(table), front_yaw_rad=front)]
            slots = [(i + 0.5) / per_side - 0.5 for i in range(per_side)]
            reach = BESIDE_M + cd / 2
            seats = []  # (x, y, yaw of the chair's front: toward the table)
            for f in slots:
                if along_x:
                    seats += [(cx + f * tw, table.ymin - reach, math.pi / 2)]
                    seats += [(cx + f * tw, table.ymax + reach, -math.pi / 2)]
                else:
                    seats += [(table.xmin - reach, cy + f * tw, 0.0)]
                    seats += [(table.xmax + reach, cy + f * tw, math.pi)]
            if ends:
                if along_x:
                    seats += [(table.xmin - reach, cy, 0.0), (table.xmax + reach, cy, math.pi)]
                else:
                    seats += [
                        (cx, table.ymin - reach, math.pi / 2),
                        (cx, table.ymax + reach, -math.pi / 2),
                    ]
            for x, y, yaw in seats:
                facing_x = abs(math.sin(yaw)) < 0.5
                box = Box.from_center(x, y, cd, cw) if facing_x else Box.from_center(x, y, cw, cd)
                out.append(Piece(kind="chair", box=_rounded(box), front_yaw_rad=round(yaw, 4)))
            return out

        return build

    def island(self):
        w, d = self.dims("island")
        along_x = self.chance(0.5)

        def build(cx: float, cy: float) -> list[Piece]:
            sx, sy = (w, d) if along_x else (d, w)
            yaw = round(math.pi / 2, 4) if along_x else 0.0  # a long side
            box = _rounded(Box.from_center(cx, cy, sx, sy))
            return [Piece(kind="island", box=box, front_yaw_rad=yaw)]

        return build

    # --- rooms ---------------------------------------------------------------------------
    def furnish(self, kind: str, floor: RoomFloor) -> bool:
        """Furnish one room of type ``kind``; False when a piece it must have found no place."""
        wall = floor.place_on_wall
        if kind == "living room":
            side = wall(self.couch())
            if side is None:
                return False
            if self.chance(0.85):
                tv = self.single("tv stand")
                if wall(tv, sides=(opposite(side),)) is None:
                    wall(tv)
            self._maybe(floor, 0.6, self.armchair)
            self._maybe(floor, 0.5, lambda: self.single("bookshelf"))
            self._maybe(floor, 0.35, lambda: self.single("console table"))
        elif kind in ("bedroom", "guest room"):
            if wall(self.bed(narrow=kind == "guest room" and self.chance(0.5))) is None:
                return False
            self._maybe(floor, 0.9 if kind == "bedroom" else 0.6, lambda: self.single("dresser"))
            self._maybe(floor, 0.35, lambda: self.seat_with("chair", "desk"))
            self._maybe(floor, 0.25, self.armchair)
            self._maybe(floor, 0.3, lambda: self.single("bookshelf"))
        elif kind == "kitchen":
            # the longest row of units that fits: two counters, one, none besides the appliances
            if not any(wall(self.kitchen_row(True, n), beside=KITCHEN_UNITS) for n in (2, 1, 0)):
                return False
            if self.chance(0.5):
                wall(self.kitchen_row(False, self.rng.randint(1, 2)), beside=KITCHEN_UNITS)
            b = floor.box
            big = min(b.xmax - b.xmin, b.ymax - b.ymin) >= BIG_KITCHEN_SIDE_M
            if big and self.chance(0.9):
                floor.place_free(self.island(), margin_m=ISLAND_CLEAR_M)
            elif self.chance(0.6):
                wall(self.table_at_wall())
        elif kind == "dining room":
            if not any(floor.place_free(self.dining(small), margin_m=PASS_M) for small in (0, 1)):
                return False
            self._maybe(floor, 0.8, lambda: self.single("sideboard"))
            self._maybe(floor, 0.3, lambda: self.single("bookshelf"))
        elif kind == "study":
            if wall(self.seat_with("chair", "desk")) is None:
                return False
            self._maybe(floor, 0.9, lambda: self.single("bookshelf"))
            self._maybe(floor, 0.4, lambda: self.single("bookshelf"))
            self._maybe(floor, 0.5, self.armchair)
        elif kind == "hallway":
            self._maybe(floor, 0.6, lambda: self.single("console table"))
            self._maybe(floor, 0.25, lambda: self.single("bookshelf"))
        else:
            raise ValueError(f"no furnishing rule for a room of type {kind!r}")
        return True

    def _maybe(self, floor: RoomFloor, p: float, group) -> None:
        if self.chance(p):
            floor.place_on_wall(group(), sides=SIDES)


def _rounded(box: Box) -> Box:
    return Box(*(round(c, 3) for c in (box.xmin, box.ymin, box.xmax, box.ymax)))
