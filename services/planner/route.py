"""Sub-task 1 and a dynamic description's moves: enter the goal room through the door on
the shortest path (or stay, when the robot is already in it), then walk the moves in order
(turns, forward steps, moves toward a landmark).

Mixed into :class:`services.planner.behaviour.FetchBehaviour`.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Generator

from shared.geometry import pose_of
from shared.grounding import matches
from shared.moves import TURNS, predict_pose, toward_heading
from shared.schema import Pose, RdtNode
from shared.world import Room

Command = tuple[float, float]


class Route:
    """Entering the room and the route's moves (needs the behaviour's state)."""

    def _enter(self, room: Room) -> Generator[Command, None, Pose | None]:
        """Walk in through the door on the shortest planned path and face into the room;
        the pose there is the viewpoint the description takes. A robot already in the room
        stays: its pose now is that viewpoint. None when no door can be reached."""
        x, y, yaw = self.pose
        if room.contains(x, y):
            return pose_of(x, y, yaw)
        best: tuple[float, Pose] | None = None
        for door in self.world.doors_of(room.id):
            entry = self.world.entry_pose(room.id, door.id)
            path = self.grid.plan((x, y), (entry.x_m, entry.y_m))
            if path is None:
                continue
            length = sum(math.dist(a, b) for a, b in zip(path, path[1:], strict=False))
            if best is None or length < best[0]:
                best = (length, entry)
        if best is None:
            return None
        entry = best[1]
        ok = yield from self._goto((entry.x_m, entry.y_m), tolerance_m=0.25)
        if not ok:
            return None
        return pose_of(self.pose[0], self.pose[1], entry.yaw_rad)

    def _moves(self, room: Room, stop: Callable[[], bool]) -> Generator[Command, None, bool]:
        """Execute the moves in order; True when ``stop`` cut them short."""
        for i, node in enumerate(self.chain.nodes):
            if node.reference != "NONE":
                continue
            if node.direction in ("left", "right", "around"):
                self._set(behaviour="turn", detail=node.phrase, node=i)
                move = self._turn(TURNS[node.direction])
            elif node.direction == "toward":
                self._set(behaviour="move_toward", detail=node.phrase, node=i)
                move = self._toward(node, room)
            else:
                self._set(behaviour="move_forward", detail=node.phrase, node=i)
                move = self._forward(node, room)
            for cmd in move:
                if stop():
                    move.close()
                    return True
                yield cmd
        return False

    def _predicted(self, room: Room, entry: Pose) -> Pose:
        """Where the moves lead from the entry, on what the robot knows now (cached)."""
        if self._prediction is None or self._prediction[0] != self.map_version:
            pose = pose_of(
                *predict_pose(
                    self.chain.nodes,
                    entry.x_m,
                    entry.y_m,
                    entry.yaw_rad,
                    room,
                    self.grid.free,
                    locate=self._locate,
                )
            )
            self._prediction = (self.map_version, pose)
        return self._prediction[1]

    def _locate(self, name: str) -> tuple[float, float] | None:
        """The centre of the nearest perceived item answering to ``name``."""
        x, y, _ = self.pose
        found = [
            (f.center_x_m, f.center_y_m) for f in self.memory.furniture.values() if matches(f, name)
        ]
        return min(found, key=lambda c: math.hypot(c[0] - x, c[1] - y)) if found else None

    def _toward(self, node: RdtNode, room: Room) -> Generator[Command, None, None]:
        """Face the landmark and walk toward it until near it or blocked. Not seen yet: look
        around for it, then walk toward the room's middle until it comes into view; skipped if
        it never does."""

        def found() -> bool:
            return self._locate(node.reference_object) is not None

        if not found():
            start = self.pose[2]
            for k in range(1, 5):  # a look around, a quarter turn at a time
                yield from self._face(start + k * math.pi / 2, until=found)
                if found():
                    break
        if not found():  # farther than the sensor reaches: toward the room's middle
            cx, cy = room.bounds.center
            yield from self._goto((cx, cy), tolerance_m=0.5, until=found)
        x0, y0, yaw = self.pose
        heading, limit = toward_heading(node, x0, y0, yaw, self._locate)
        if limit <= 0.0:
            return
        yield from self._face(heading)
        yield from self._forward(node, room, limit)
