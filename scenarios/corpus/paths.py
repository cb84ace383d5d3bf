"""Which doors a route takes: the shortest way from a pose to a room through the doors.

A route leaves the start room by one of its doors and passes whole rooms until it enters
the goal room; of all door sequences it takes the shortest, measured from the start along
straight legs between door middles, then to the goal point (the target furniture's centre,
or the room's centre). A room may have any number of doors, in any wall.
"""

from __future__ import annotations

import heapq
import math
from dataclasses import dataclass

from shared.errors import UnknownRoom
from shared.geometry import Point
from shared.schema import Pose
from shared.world import ENTRY_DEPTH_M, Door, World


@dataclass(frozen=True, kw_only=True)
class DoorPath:
    """The rooms a route passes (start room first, goal room last) and the doors between."""

    rooms: tuple[str, ...]
    doors: tuple[Door, ...]
    length_m: float


def doors_of(world: World, room_id: str) -> tuple[Door, ...]:
    """Every door of ``room_id``, in world order."""
    world.room(room_id)
    return tuple(d for d in world.doors if room_id in d.between)


def other_side(door: Door, room_id: str) -> str:
    """The room on the far side of ``door`` from ``room_id``."""
    a, b = door.between
    return b if a == room_id else a


def door_wall(door: Door) -> tuple[str, float]:
    """(axis, wall coordinate): ``"x"`` for a gap in a north-south wall at x = wall,
    ``"y"`` for a gap in an east-west wall at y = wall."""
    axis = getattr(door, "axis", None)
    if axis is not None:
        return axis, float(door.wall_m)
    return "x", float(door.wall_x_m)


def entry_pose(world: World, room_id: str, door: Door) -> Pose:
    """Just inside ``room_id`` through ``door``, facing in (the view on walking in)."""
    if door_wall(door)[0] == "x" and doors_of(world, room_id)[0].id == door.id:
        return world.entry_pose(room_id)  # the world's own, for a room's first door
    return world.entry_pose(room_id, door.id)


def start_pose(world: World) -> Pose:
    r = world.robot
    return Pose(x_m=r.start_x_m, y_m=r.start_y_m, yaw_rad=r.start_yaw_rad)


def start_room(world: World, start: Pose | None = None) -> str:
    p = start or start_pose(world)
    room = world.room_at(p.x_m, p.y_m)
    if room is None:
        raise UnknownRoom(f"({p.x_m:.2f}, {p.y_m:.2f})", [r.id for r in world.rooms])
    return room.id


def door_path(
    world: World, room_id: str, goal: Point | None = None, start: Pose | None = None
) -> DoorPath | None:
    """The shortest door sequence from ``start`` (default: the robot's start) into
    ``room_id``; no doors when the start is in that room; None when it cannot be reached."""
    p = start or start_pose(world)
    first = start_room(world, p)
    if first == room_id:
        return DoorPath(rooms=(first,), doors=(), length_m=0.0)
    target = goal or world.room(room_id).bounds.center
    # states: (cost, order, room entered, door ids so far); the order breaks ties stably
    here = (p.x_m, p.y_m)
    heap: list[tuple[float, int, str, tuple[str, ...], Point]] = [(0.0, 0, first, (), here)]
    by_id = {d.id: d for d in world.doors}
    order = 0
    best: tuple[float, tuple[str, ...]] | None = None
    done: set[tuple[str, str]] = set()
    while heap:
        cost, _, room, ids, at = heapq.heappop(heap)
        if best is not None and cost >= best[0]:
            break
        if room == room_id:
            total = cost + math.dist(at, target)
            if best is None or total < best[0] - 1e-9:
                best = (total, ids)
            continue
        key = (room, ids[-1] if ids else "")
        if key in done:
            continue
        done.add(key)
        for d in doors_of(world, room):
            if d.id in ids:
                continue
            order += 1
            nxt = other_side(d, room)
            heapq.heappush(
                heap, (cost + math.dist(at, d.center), order, nxt, (*ids, d.id), d.center)
            )
    if best is None:
        return None
    doors = tuple(by_id[i] for i in best[1])
    rooms = [first]
    for d in doors:
        rooms.append(other_side(d, rooms[-1]))
    return DoorPath(rooms=tuple(rooms), doors=doors, length_m=best[0])


__all__ = ["ENTRY_DEPTH_M", "DoorPath", "door_path", "door_wall", "doors_of", "entry_pose"]
