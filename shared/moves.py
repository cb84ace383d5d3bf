"""How far a dynamic step goes: the reading of "go forward" and "walk towards the dresser"
the planner and the reasoner's evaluation share (pure geometry)."""

from __future__ import annotations

import math
from collections.abc import Callable

from shared.geometry import wrap_angle
from shared.schema import RdtNode
from shared.world import Room

LOOK_AHEAD_M = 0.45  # "go forward" stops when this point ahead is blocked or leaves the room
OPEN_ENDED_M = 30.0
TOWARD_STOP_M = 1.2  # "walk towards the dresser" ends this far from its centre, or blocked
TURNS = {"left": math.pi / 2, "right": -math.pi / 2, "around": math.pi}  # a turning move
WALL_DETOUR_MIN_M = 0.5  # a walk to the wall goes round furniture only to a point this far on

Locate = Callable[[str], "tuple[float, float] | None"]  # a furniture name -> its centre


def toward_heading(
    node: RdtNode, x: float, y: float, yaw: float, locate: Locate
) -> tuple[float, float]:
    """(heading, metres to go) of a move toward a landmark, or the current heading and 0
    when the landmark is not known (the move is then skipped)."""
    at = locate(node.reference_object)
    if at is None:
        return yaw, 0.0
    d = math.hypot(at[0] - x, at[1] - y)
    limit = max(0.0, d - TOWARD_STOP_M)
    if node.distance_m > 0:
        limit = min(limit, node.distance_m)
    return math.atan2(at[1] - y, at[0] - x), limit


def step_limit_m(node: RdtNode, x: float, y: float, yaw: float, room: Room) -> float:
    """The most a forward step may go: its distance, to the room's middle ("walk to the
    middle of the room", "halfway in"), or open-ended (until an obstacle or the wall)."""
    if node.until == "middle":
        cx, cy = room.bounds.center
        return max(0.0, (cx - x) * math.cos(yaw) + (cy - y) * math.sin(yaw))
    return node.distance_m if node.distance_m > 0 else OPEN_ENDED_M


def wall_ahead(
    x: float,
    y: float,
    yaw: float,
    room: Room,
    free: Callable[[float, float], bool],
    step_m: float = 0.05,
) -> tuple[float, float] | None:
    """Where a walk "across to the wall" ahead ends when furniture stands in the straight
    way: the farthest free point along the heading that a forward walk could stop at (the
    point ``LOOK_AHEAD_M`` beyond it still in the room). A person walks round the coffee
    table to get there. None when no such point lies ``WALL_DETOUR_MIN_M`` or more ahead."""
    best, d = None, WALL_DETOUR_MIN_M
    while d < OPEN_ENDED_M:
        px, py = x + d * math.cos(yaw), y + d * math.sin(yaw)
        ax, ay = px + LOOK_AHEAD_M * math.cos(yaw), py + LOOK_AHEAD_M * math.sin(yaw)
        if not room.contains(ax, ay):
            break
        if free(px, py):
            best = (px, py)
        d += step_m
    return best


def predict_pose(
    nodes: list[RdtNode],
    x: float,
    y: float,
    yaw: float,
    room: Room,
    free: Callable[[float, float], bool],
    step_m: float = 0.05,
    locate: Locate = lambda name: None,
) -> tuple[float, float, float]:
    """Where a dynamic description's moves lead, walked on a map (``free`` tells which
    points the robot's centre may occupy): turns (``TURNS``), forward steps as far as
    :func:`step_limit_m` allows or until the point ``LOOK_AHEAD_M`` ahead is blocked (a walk
    to the wall goes round what blocks it: :func:`wall_ahead`), moves toward a landmark
    ``locate`` knows (:func:`toward_heading`)."""
    for n in nodes:
        if n.reference != "NONE":
            continue
        if n.direction in TURNS:
            yaw = wrap_angle(yaw + TURNS[n.direction])
            continue
        if n.direction == "toward":
            yaw, limit = toward_heading(n, x, y, yaw, locate)
        else:
            limit = step_limit_m(n, x, y, yaw, room)
        moved = 0.0
        while moved < limit:
            ax, ay = x + LOOK_AHEAD_M * math.cos(yaw), y + LOOK_AHEAD_M * math.sin(yaw)
            if not free(ax, ay) or not room.contains(ax, ay):
                break
            x, y, moved = x + step_m * math.cos(yaw), y + step_m * math.sin(yaw), moved + step_m
        if n.until == "wall" and n.direction != "toward" and moved < limit:
            x, y = wall_ahead(x, y, yaw, room, free, step_m) or (x, y)  # round what is in the way
    return x, y, yaw
