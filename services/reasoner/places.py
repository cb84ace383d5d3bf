"""Where on a candidate's top the object lies, from the parser's place cues
(:class:`shared.schema.PlaceCue`): a point on the top for the planner to aim its view at.

A cue picks one of the top's parts (:func:`_parts`): an *end* of a long item, a *side* as
one faces its front, any edge for a *half* or an *edge*, or a *corner*. ``left`` and
``right`` are as one faces the item's front, ``front`` and ``back`` its own (a bed's foot
and head), ``near`` and ``far`` from where the robot is. An anchor takes the part nearest
it (``away``: farthest): another item named so (the nearest one of that name), a door of
the room, a room (the door to it), the room's corner nearest the item, or its walls. Each
cue gives an offset from the top's middle; cues along different axes add up ("the head end,
on the left side"), a later cue along the same axis replaces an earlier one, and a corner
said after other cues is one of the corners they lead to ("the foot end, far corner"). No
cue the home can place: no point. A cue naming another item's end (``PlaceCue.item``) tells
which candidate is meant instead: the one nearest that end (:func:`named_ends`,
:func:`end_degree`),
as does a cue naming a door the item stands by, or away from ("the bedside table nearest
the kitchen door", "not the one by the door": ``PlaceCue.part`` "item", :func:`item_anchors`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from shared.geometry import Box, Point
from shared.grounding import box_of, matches
from shared.schema import FurniturePercept, PlaceCue, Pose
from shared.world import World

SQUARISH = 1.3  # a top whose sides differ less than this has no ends, only sides
INSET = 0.8  # a part's point lies this share of the way from the middle to the edge
REFERENCE_SCALE_M = 0.75  # a candidate this far from another item's end named scores half
DOOR_SCALE_M = 1.5  # ... and this far from a door it is said to stand by


def candidate_places(
    cues: list[PlaceCue],
    ids: set[str],
    furniture: list[FurniturePercept],
    view: Pose,
    world: World,
    room_id: str,
) -> dict[str, Point]:
    """The point each candidate (of ``ids``) has for the cues, where they place one."""
    out = {}
    for f in furniture:
        p = place_point(cues, f, furniture, view, world, room_id) if f.id in ids else None
        if p is not None:
            out[f.id] = p
    return out


@dataclass(frozen=True, kw_only=True)
class Anchor:
    """A point the words say the target stands near ("the little table at the end of the
    sofa, the end by the door": that end; "the nightstand nearest the kitchen door": that
    door), or away from (``away``: "not the one by the door")."""

    name: str  # what the words named: an item's name, a room id or "door"
    point: Point
    away: bool = False
    scale_m: float = REFERENCE_SCALE_M  # this far from the point, "near" is half true


def named_ends(
    cues: list[PlaceCue],
    furniture: list[FurniturePercept],
    view: Pose,
    world: World,
    room_id: str,
) -> list[Anchor]:
    """Each end of another item the cues name ("the little table at the end of the sofa,
    the end by the door"): one per item of that name seen."""
    by_item: dict[str, list[PlaceCue]] = {}
    for c in cues:
        if c.item:
            by_item.setdefault(c.item, []).append(replace(c, item=""))
    out = []
    for name, its in by_item.items():
        for g in furniture:
            p = place_point(its, g, furniture, view, world, room_id) if matches(g, name) else None
            if p is not None:
                out.append(Anchor(name=name, point=p))
    return out


def item_anchors(cues: list[PlaceCue], world: World, room_id: str) -> list[Anchor]:
    """The doors an item-choosing cue (``part`` "item") names: "nearest the door" (each door
    of the room), "closest to the kitchen door", "the door in from the spare room" (the door
    to that room; its middle when no door joins them)."""
    out = []
    for c in cues:
        if c.part != "item":
            continue
        if c.anchor == "door":
            points = [d.center for d in world.doors_of(room_id)]
        elif any(r.id == c.anchor for r in world.rooms) and c.anchor != room_id:
            door = world.door_between(room_id, c.anchor)
            points = [door.center if door is not None else world.room(c.anchor).bounds.center]
        else:
            points = []
        out += [Anchor(name=c.anchor, point=p, away=c.away, scale_m=DOOR_SCALE_M) for p in points]
    return out


def end_degree(points: np.ndarray, anchors: list[Anchor]) -> np.ndarray:
    """(n,) how well each of the points (n x 2) stands where the anchors say: for each name,
    near its nearest point (1 at it, 1/2 at the anchor's ``scale_m``), or away from it (one
    less that); the product over the names. 1 everywhere without an anchor."""
    out = np.ones(len(points))
    groups: dict[tuple[str, bool], list[Anchor]] = {}
    for a in anchors:
        groups.setdefault((a.name, a.away), []).append(a)
    for (_, away), its in groups.items():
        e = np.array([a.point for a in its], float)
        dx = points[:, None, 0] - e[None, :, 0]
        d = np.hypot(dx, points[:, None, 1] - e[None, :, 1]).min(axis=1)
        near = 1.0 / (1.0 + (d / its[0].scale_m) ** 2)
        out *= 1.0 - near if away else near
    return out


def place_point(
    cues: list[PlaceCue],
    f: FurniturePercept,
    furniture: list[FurniturePercept],
    view: Pose,
    world: World,
    room_id: str,
) -> Point | None:
    """The point on ``f``'s top the cues say, seen from ``view``; None when none applies."""
    box = box_of(f)
    cx, cy = box.center
    offsets: list[Point] = []
    for cue in cues:
        if cue.part == "item":
            continue  # which item, not where on it (:func:`item_anchors`)
        parts = _parts(box, cue, f.front_yaw_rad)
        if cue.part == "corner" and offsets:  # "the foot end, far corner": that end's corner
            parts = [
                p
                for p in parts
                if all((p[0] - cx) * o[0] + (p[1] - cy) * o[1] > 0 for o in offsets)
            ] or parts
        want = _wanted(cue, f, furniture, view, world, room_id, box)
        if want is None or not parts:
            continue
        best = max(parts, key=want)
        off = (best[0] - cx, best[1] - cy)
        offsets = [o for o in offsets if abs(o[0] * off[0] + o[1] * off[1]) < 1e-9] + [off]
    if not offsets:
        return None
    return (cx + INSET * sum(o[0] for o in offsets), cy + INSET * sum(o[1] for o in offsets))


def _parts(box: Box, cue: PlaceCue, front_yaw_rad: float) -> list[Point]:
    """The points of the top's parts a cue can mean: the four corners; the two ends of a
    long item (of a squarish one, only a side the cue names as left, right, front or back:
    "the end" of it, by the door, is not its own); the two sides as one faces its front (a
    bed's long sides, a counter's ends); any of the four edges for a half or an edge."""
    cx, cy = box.center
    hx, hy = (box.xmax - box.xmin) / 2, (box.ymax - box.ymin) / 2
    along_x = [(cx - hx, cy), (cx + hx, cy)]
    along_y = [(cx, cy - hy), (cx, cy + hy)]
    if cue.part == "corner":
        return [(cx + sx * hx, cy + sy * hy) for sx in (-1, 1) for sy in (-1, 1)]
    if cue.part == "end":
        if max(hx, hy) >= SQUARISH * min(hx, hy):
            return along_x if hx > hy else along_y
        return along_x + along_y if cue.toward in ("left", "right", "front", "back") else []
    if cue.part == "side":
        front_along_x = abs(math.cos(front_yaw_rad)) >= abs(math.sin(front_yaw_rad))
        return along_y if front_along_x else along_x
    return along_x + along_y


def _wanted(cue, f, furniture, view, world, room_id, box):
    """How much a part point fits the cue (the largest fits best), or None."""
    cx, cy = box.center
    if cue.toward:
        fx, fy = math.cos(f.front_yaw_rad), math.sin(f.front_yaw_rad)
        vx, vy = cx - view.x_m, cy - view.y_m  # from the robot: far is along it
        d = {
            "front": (fx, fy),
            "back": (-fx, -fy),
            "left": (fy, -fx),  # facing the front: the item's right hand is one's left
            "right": (-fy, fx),
            "far": (vx, vy),
            "near": (-vx, -vy),
        }.get(cue.toward)
        if d is None:
            return None
        sign = -1.0 if cue.away else 1.0
        return lambda p: sign * ((p[0] - cx) * d[0] + (p[1] - cy) * d[1])
    room = world.room(room_id)
    if cue.anchor == "wall":
        b, sign = room.bounds, 1.0 if cue.away else -1.0
        return lambda p: sign * min(p[0] - b.xmin, b.xmax - p[0], p[1] - b.ymin, b.ymax - p[1])
    anchors = _anchor_points(cue.anchor, f, furniture, world, room_id)
    if not anchors:
        return None
    a = min(anchors, key=lambda q: math.hypot(q[0] - cx, q[1] - cy))
    sign = 1.0 if cue.away else -1.0
    return lambda p: sign * math.hypot(p[0] - a[0], p[1] - a[1])


def _anchor_points(
    anchor: str, f: FurniturePercept, furniture: list[FurniturePercept], world: World, room: str
) -> list[Point]:
    if anchor == "door":
        return [d.center for d in world.doors_of(room)]
    if anchor == "corner":
        b = world.room(room).bounds
        return [(x, y) for x in (b.xmin, b.xmax) for y in (b.ymin, b.ymax)]
    if any(r.id == anchor for r in world.rooms):
        door = world.door_between(room, anchor)
        return [door.center] if door is not None else [world.room(anchor).bounds.center]
    return [(g.center_x_m, g.center_y_m) for g in furniture if g.id != f.id and matches(g, anchor)]
