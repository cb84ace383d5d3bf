"""Sanity checks of a loaded world, and the walls derived from its rooms and doors.

:func:`check_world` refuses, with :class:`~shared.errors.WorldFileError` naming the entry
and the field: a door not on the shared boundary of its two rooms or narrower than the
robot's diameter + ``DOOR_MARGIN_M``; overlapping rooms; furniture outside its room or
overlapping other furniture; a start pose outside every room or inside furniture; an object
on furniture without a top or off its top; a room the robot cannot reach from the start.
"""

from __future__ import annotations

from collections import defaultdict
from pathlib import Path

import numpy as np

from shared.errors import WorldFileError
from shared.geometry import Box, Point
from shared.world_model import SIDE_PROBE_M, Door, Furniture, Room, World

EPS_M = 1e-6
# a door must leave the robot this much room besides its diameter
DOOR_MARGIN_M = 0.2
# rooms are compared on a raster this fine: an overlap thinner than it goes unnoticed
OVERLAP_RES_M = 0.02


# --- walls ----------------------------------------------------------------------------------


def _lines(rooms: list[Room] | tuple[Room, ...]):
    """Room edges grouped by the axis-aligned line they lie on, plus the slanted ones."""
    lines: dict[tuple[str, float], list[tuple[float, float]]] = defaultdict(list)
    slanted: dict[frozenset, tuple[Point, Point]] = {}
    for room in rooms:
        poly = room.polygon_m
        for p, q in zip(poly, poly[1:] + poly[:1], strict=True):
            if abs(p[0] - q[0]) < EPS_M:
                lines[("x", round(p[0], 6))].append((min(p[1], q[1]), max(p[1], q[1])))
            elif abs(p[1] - q[1]) < EPS_M:
                lines[("y", round(p[1], 6))].append((min(p[0], q[0]), max(p[0], q[0])))
            else:
                key = frozenset(
                    {(round(p[0], 6), round(p[1], 6)), (round(q[0], 6), round(q[1], 6))}
                )
                slanted.setdefault(key, (p, q))
    return lines, list(slanted.values())


def _union(spans: list[tuple[float, float]]) -> list[tuple[float, float]]:
    out: list[tuple[float, float]] = []
    for lo, hi in sorted(spans):
        if out and lo <= out[-1][1] + EPS_M:
            out[-1] = (out[-1][0], max(out[-1][1], hi))
        else:
            out.append((lo, hi))
    return out


def _subtract(spans: list[tuple[float, float]], cut: tuple[float, float]):
    out = []
    for lo, hi in spans:
        if cut[1] <= lo or cut[0] >= hi:
            out.append((lo, hi))
            continue
        if cut[0] - lo > EPS_M:
            out.append((lo, cut[0]))
        if hi - cut[1] > EPS_M:
            out.append((cut[1], hi))
    return out


def derive_walls(
    rooms: list[Room] | tuple[Room, ...], doors: list[Door] | tuple[Door, ...]
) -> list[tuple[Point, Point]]:
    """Every room edge minus the door gaps; an edge two rooms share is drawn once."""
    lines, slanted = _lines(rooms)
    walls: list[tuple[Point, Point]] = []
    for (axis, c), spans in sorted(lines.items()):
        merged = _union(spans)
        for d in doors:
            if d.axis == axis and abs(d.wall_m - c) < EPS_M:
                merged = _subtract(merged, d.span_m)
        for lo, hi in merged:
            walls.append(((c, lo), (c, hi)) if axis == "x" else ((lo, c), (hi, c)))
    return walls + slanted


# --- checks ---------------------------------------------------------------------------------


def _inside(poly: tuple[Point, ...], xs: np.ndarray, ys: np.ndarray) -> np.ndarray:
    """Even-odd test of many points (never exactly on the boundary: see the caller)."""
    inside = np.zeros(xs.shape, bool)
    for (x0, y0), (x1, y1) in zip(poly, poly[1:] + poly[:1], strict=True):
        if y0 == y1:
            continue
        crosses = (y0 > ys) != (y1 > ys)
        xc = x0 + (ys - y0) * (x1 - x0) / (y1 - y0)
        inside ^= crosses & (xs < xc)
    return inside


def _room_overlap(a: Room, b: Room) -> Point | None:
    """A point inside both rooms, or None."""
    ba, bb = a.bounds, b.bounds
    x0, x1 = max(ba.xmin, bb.xmin), min(ba.xmax, bb.xmax)
    y0, y1 = max(ba.ymin, bb.ymin), min(ba.ymax, bb.ymax)
    if x1 - x0 < OVERLAP_RES_M or y1 - y0 < OVERLAP_RES_M:
        return None
    # sample points off any round coordinate, so none lies on a wall
    xs = np.arange(x0 + OVERLAP_RES_M * 0.537, x1, OVERLAP_RES_M)
    ys = np.arange(y0 + OVERLAP_RES_M * 0.461, y1, OVERLAP_RES_M)
    gx, gy = np.meshgrid(xs, ys)
    both = _inside(a.polygon_m, gx, gy) & _inside(b.polygon_m, gx, gy)
    if not both.any():
        return None
    i = np.argwhere(both)[len(np.argwhere(both)) // 2]
    return (round(float(gx[tuple(i)]), 2), round(float(gy[tuple(i)]), 2))


def _covered(room: Room, door: Door) -> bool:
    """Whether ``room``'s boundary runs along the whole of the door's gap."""
    lines, _ = _lines([room])
    spans = _union(lines.get((door.axis, round(door.wall_m, 6)), []))
    lo, hi = door.span_m
    return any(s <= lo + EPS_M and hi <= e + EPS_M for s, e in spans)


def _sides(door: Door) -> tuple[Point, Point]:
    cx, cy = door.center
    if door.axis == "x":
        return (door.wall_m - SIDE_PROBE_M, cy), (door.wall_m + SIDE_PROBE_M, cy)
    return (cx, door.wall_m - SIDE_PROBE_M), (cx, door.wall_m + SIDE_PROBE_M)


def _furniture_in_room(f: Furniture, room: Room) -> bool:
    box = f.box
    if not all(room.contains(x, y) for x, y in box.corners()):
        return False
    # a corner of the room poking into the footprint (an L-shaped room's inner corner)
    return not any(
        box.xmin + EPS_M < x < box.xmax - EPS_M and box.ymin + EPS_M < y < box.ymax - EPS_M
        for x, y in room.polygon_m
    )


def _boxes_overlap(a: Box, b: Box) -> bool:
    return (
        min(a.xmax, b.xmax) - max(a.xmin, b.xmin) > 1e-3
        and min(a.ymax, b.ymax) - max(a.ymin, b.ymin) > 1e-3
    )


def check_world(path: Path | str, world: World) -> None:
    """Raise :class:`WorldFileError` for the first insane thing in ``world`` (module doc)."""
    for check in (
        _check_rooms,
        _check_doors,
        _check_furniture,
        _check_start,
        _check_placements,
        _check_reachable,
    ):
        problem = check(world)
        if problem is not None:
            raise WorldFileError(path, *problem)


Problem = tuple[str, str, str] | None  # (entry, field, reason)


def _check_rooms(world: World) -> Problem:
    for j, b in enumerate(world.rooms):
        for i, a in enumerate(world.rooms[:j]):
            at = _room_overlap(a, b)
            if at is not None:
                return (f"rooms[{j}]", "polygon_m", f"overlaps room {a.id!r} (rooms[{i}]) at {at}")
    return None


def _check_doors(world: World) -> Problem:
    rooms = {r.id: r for r in world.rooms}
    min_width = 2 * world.robot.radius_m + DOOR_MARGIN_M
    for i, d in enumerate(world.doors):
        entry = f"doors[{i}]"
        wall, span_to = ("wall_x_m", "y_to_m") if d.axis == "x" else ("wall_y_m", "x_to_m")
        if d.width_m < min_width - EPS_M:
            return (
                entry,
                span_to,
                f"the door is {d.width_m:.2f} m wide, narrower than the "
                f"robot's diameter + {DOOR_MARGIN_M} m ({min_width:.2f} m)",
            )
        for rid in d.between:
            if not _covered(rooms[rid], d):
                return (entry, wall, f"the gap {d.a} to {d.b} is not on a wall of room {rid!r}")
        p, q = _sides(d)
        a, b = (rooms[r] for r in d.between)
        if not ((a.contains(*p) and b.contains(*q)) or (a.contains(*q) and b.contains(*p))):
            return (
                entry,
                wall,
                f"rooms {d.between[0]!r} and {d.between[1]!r} are not on the "
                "two sides of this wall",
            )
    return None


def _check_furniture(world: World) -> Problem:
    rooms = {r.id: r for r in world.rooms}
    for j, f in enumerate(world.furniture):
        if not _furniture_in_room(f, rooms[f.room]):
            return (
                f"furniture[{j}]",
                "center_m",
                f"the footprint {_box_text(f.box)} is not inside its room {f.room!r}",
            )
        for i, g in enumerate(world.furniture[:j]):
            if _boxes_overlap(f.box, g.box):
                return (
                    f"furniture[{j}]",
                    "center_m",
                    f"the footprint {_box_text(f.box)} "
                    f"overlaps furniture {g.id!r} (furniture[{i}]) {_box_text(g.box)}",
                )
    return None


def _check_start(world: World) -> Problem:
    r = world.robot
    sx, sy = r.start_x_m, r.start_y_m
    if world.room_at(sx, sy) is None:
        return ("(top).robot", "start", f"({sx}, {sy}) is outside every room")
    for f in world.furniture:
        if f.box.distance(sx, sy) < r.radius_m - EPS_M:
            return (
                "(top).robot",
                "start",
                f"a robot at ({sx}, {sy}) stands inside furniture {f.id!r}",
            )
    return None


def _check_placements(world: World) -> Problem:
    placed = [(f"scenarios[{i}]", s.target) for i, s in enumerate(world.scenarios)]
    placed += [(f"distractors[{i}]", p) for i, p in enumerate(world.distractors)]
    for entry, p in placed:
        f = world.furniture_by_id(p.on)
        if not f.has_top:
            return (
                entry,
                "on",
                f"furniture {p.on!r} (kind {f.category!r}) has no top to hold an object",
            )
        (ox, oy), (hx, hy) = p.offset_m, (f.size_m[0] / 2, f.size_m[1] / 2)
        if abs(ox) > hx + EPS_M or abs(oy) > hy + EPS_M:
            return (
                entry,
                "offset_m",
                f"{list(p.offset_m)} puts the object off the top of "
                f"{p.on!r} (half extents {hx:.2f} x {hy:.2f} m)",
            )
    return None


def _check_reachable(world: World) -> Problem:
    start = world.start_room()
    seen, todo = {start.id}, [start.id]
    while todo:
        here = todo.pop()
        for d in world.doors:
            if here in d.between and d.other(here) not in seen:
                seen.add(d.other(here))
                todo.append(d.other(here))
    for i, r in enumerate(world.rooms):
        if r.id not in seen:
            return (
                f"rooms[{i}]",
                "id",
                f"room {r.id!r} cannot be reached through the doors "
                f"from the start room {start.id!r}",
            )
    return None


def _box_text(b: Box) -> str:
    return f"x {b.xmin:.2f}..{b.xmax:.2f}, y {b.ymin:.2f}..{b.ymax:.2f}"
