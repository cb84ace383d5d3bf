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
from shared.world import Door, World


@dataclass(frozen=True, kw_only=True)
class DoorPath:
    """The rooms a route passes (start room first, goal room last) and the doors between."""

    rooms: tuple[str, ...]
    doors: tuple[Door, ...]
    length_m: float


def entry_pose(world: World, room_id: str, door: Door) -> Pose:
    """Just inside ``room_id`` through ``door``, facing in (the view on walking in)."""
    return world.entry_pose(room_id, door.id)


def start_pose(world: World) -> Pose:
    r = world.robot
    return Pose(x_m=r.start_x_m, y_m=r.start_y_m, yaw_rad=r.start_yaw_rad)


def start_room(world: World, start: Pose | None = None) -> str:
    """The room of ``start`` (default: the robot's start pose)."""
    if start is None:
        return world.start_room().id
    room = world.room_at(start.x_m, start.y_m)
    if room is None:
        raise UnknownRoom(f"({start.x_m:.2f}, {start.y_m:.2f})", [r.id for r in world.rooms])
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
        for d in world.doors_of(room):
            if d.id in ids:
                continue
            order += 1
            nxt = d.other(room)
            heapq.heappush(
                heap, (cost + math.dist(at, d.center), order, nxt, (*ids, d.id), d.center)
            )
    if best is None:
        return None
    doors = tuple(by_id[i] for i in best[1])
    rooms = [first]
    for d in doors:
        rooms.append(d.other(rooms[-1]))
    return DoorPath(rooms=tuple(rooms), doors=doors, length_m=best[0])
