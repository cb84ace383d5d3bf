"""A room named for the side of this room that faces it ("the kitchen side of the bed",
"near the lounge wall", "the wall between the bedroom and the hall"): a WALL node with
direction ``shared`` whose ``reference_object`` (or ``second_reference_object``, when the
first is this room) names that room.

The wall is the stretch of this room's boundary that touches the other room; for a room
that does not touch this one, the whole side of this room that faces it. A candidate's
degree falls off with its footprint's distance from that wall: full within
``regions.WALL_NEAR_M``, then over ``SHARED_FALLOFF_M`` (a side, not only what stands
against the wall). Works on perceived items and on probes alike.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from services.reasoner.regions import WALL_NEAR_M
from services.reasoner.relations import Probes
from shared.geometry import Box
from shared.schema import FurniturePercept, RdtNode

SHARED_FALLOFF_M = 1.0
TOUCH_M = 0.35  # two rooms' outlines this close share a wall (its thickness)

# (axis, at_max): a side of a box, as the axis its wall is fixed on and which end of it
SIDES = (("x", False), ("x", True), ("y", False), ("y", True))


def _value(c, v):
    return np.broadcast_to(np.asarray(v, float), c.x_m.shape) if isinstance(c, Probes) else float(v)


def other_room(node: RdtNode, room: Box, rooms: Mapping[str, Box]) -> Box | None:
    """The room the node names for a side of ``room`` (not ``room`` itself), if known."""
    for name in (node.reference_object, node.second_reference_object):
        box = rooms.get(name)
        if box is not None and box != room:
            return box
    return None


def shared_wall(room: Box, other: Box) -> tuple[str, float, float, float]:
    """(axis, position, span from, span to) of the wall of ``room`` facing ``other``: the
    stretch they share when they touch, else the whole side of ``room`` toward it."""
    for axis, at_max in SIDES:
        lo, hi = (room.xmin, room.xmax) if axis == "x" else (room.ymin, room.ymax)
        olo, ohi = (other.xmin, other.xmax) if axis == "x" else (other.ymin, other.ymax)
        pos, facing = (hi, olo) if at_max else (lo, ohi)
        span = (room.ymin, room.ymax) if axis == "x" else (room.xmin, room.xmax)
        ospan = (other.ymin, other.ymax) if axis == "x" else (other.xmin, other.xmax)
        a, b = max(span[0], ospan[0]), min(span[1], ospan[1])
        if abs(pos - facing) <= TOUCH_M and b > a:
            return axis, pos, a, b
    (cx, cy), (ox, oy) = room.center, other.center
    dx, dy = ox - cx, oy - cy
    if abs(dx) >= abs(dy):
        return "x", room.xmax if dx > 0 else room.xmin, room.ymin, room.ymax
    return "y", room.ymax if dy > 0 else room.ymin, room.xmin, room.xmax


def shared_wall_degree(
    c: FurniturePercept | Probes, node: RdtNode, room: Box, rooms: Mapping[str, Box]
):
    """How close the candidate's footprint is to the wall of ``room`` facing the room the
    node names; 0.5 (no preference) when that room is not known."""
    other = other_room(node, room, rooms)
    if other is None:
        return _value(c, 0.5)
    axis, pos, a, b = shared_wall(room, other)
    if axis == "x":
        across, half, along, half_along = c.center_x_m, c.size_x_m / 2, c.center_y_m, c.size_y_m / 2
    else:
        across, half, along, half_along = c.center_y_m, c.size_y_m / 2, c.center_x_m, c.size_x_m / 2
    gap = np.maximum(np.abs(np.asarray(across, float) - pos) - half, 0.0)
    beside = np.maximum(np.maximum(a - (along + half_along), (along - half_along) - b), 0.0)
    dist = np.hypot(gap, beside)
    return _value(c, np.exp(-np.maximum(dist - WALL_NEAR_M, 0.0) / SHARED_FALLOFF_M))
