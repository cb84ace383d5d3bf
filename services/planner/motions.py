"""The lower tier of the behaviour model: spin, turn, move forward, move to a goal, face.

Mixed into :class:`services.planner.behaviour.FetchBehaviour`; every method is a generator of
``(v_mps, w_radps)`` commands, one per tick, reading the pose the behaviour keeps.
"""

from __future__ import annotations

import math
from collections.abc import Generator

from services.planner import control
from shared.geometry import wrap_angle
from shared.moves import LOOK_AHEAD_M, step_limit_m, wall_ahead
from shared.schema import RdtNode
from shared.world import Room

Command = tuple[float, float]
NO_PROGRESS_TICKS = 150  # a drive that gets no closer for this long (15 s) gives up
SWEEP_MPS = 0.2  # walking speed while looking around
OPEN_SPACE_M = 0.8  # clearance from anything known above which sharp turns are arcs
TIGHT_M = 0.5  # clearance below which the robot turns on the spot before driving on


class Motions:
    """Lower-tier motions (needs ``pose``, ``grid``, ``v_max``, ``w_max``)."""

    def _forward(
        self, node: RdtNode, room: Room, limit: float | None = None
    ) -> Generator[Command, None, None]:
        """Straight ahead as far as the step says (with no distance: until an obstacle or
        the room's end, as a person takes "go forward"); a walk to the wall goes round the
        furniture that stops it (:func:`shared.moves.wall_ahead`)."""
        x0, y0, yaw = self.pose
        if limit is None:
            limit = step_limit_m(node, x0, y0, yaw, room)
        while math.hypot(self.pose[0] - x0, self.pose[1] - y0) < limit:
            x, y, _ = self.pose
            ahead = (x + LOOK_AHEAD_M * math.cos(yaw), y + LOOK_AHEAD_M * math.sin(yaw))
            if not self.grid.free(*ahead) or not room.contains(*ahead):
                break
            err = wrap_angle(yaw - self.pose[2])
            yield (self.v_max, max(-self.w_max, min(self.w_max, 2.0 * err)))
        else:
            return
        if node.until == "wall" and room.contains(*ahead):  # furniture in the way: round it
            goal = wall_ahead(*self.pose[:2], yaw, room, self.grid.free)
            if goal is not None:
                yield from self._goto(goal, tolerance_m=0.2)
                yield from self._face(yaw)

    def _face(self, goal_yaw: float, until=None) -> Generator[Command, None, None]:
        while True:
            w, done = control.turn_to(self.pose[2], goal_yaw, self.w_max)
            if done or (until is not None and until()):
                return
            yield (0.0, w)

    def _sweep(self, goal_yaw: float, room: Room, until=None) -> Generator[Command, None, None]:
        """Turn to look at ``goal_yaw``, walking slowly on while there is room ahead (a
        person looks around as they walk in), in place otherwise."""
        while True:
            w, done = control.turn_to(self.pose[2], goal_yaw, self.w_max)
            if done or (until is not None and until()):
                return
            x, y, yaw = self.pose
            ahead = (x + 0.6 * math.cos(yaw), y + 0.6 * math.sin(yaw))
            room_ahead = (
                self.grid.clearance_at(x, y) > OPEN_SPACE_M / 2
                and self.grid.segment_free((x, y), ahead)
                and room.contains(*ahead)
            )
            yield (SWEEP_MPS if room_ahead else 0.0, w)

    def _turn(self, angle: float) -> Generator[Command, None, None]:
        """Turn by ``angle``: on a tight arc when there is room (as a person walks a turn),
        else in place."""
        x, y, yaw = self.pose
        radius = 0.3
        sign = 1.0 if angle > 0 else -1.0
        cxy = (x - sign * radius * math.sin(yaw), y + sign * radius * math.cos(yaw))
        arc_free = all(
            self.grid.free(
                cxy[0] + sign * radius * math.sin(yaw + sign * a),
                cxy[1] - sign * radius * math.cos(yaw + sign * a),
            )
            for a in (0.4, 0.8, 1.2, abs(angle))
        )
        goal = yaw + angle
        if arc_free:
            while abs(wrap_angle(goal - self.pose[2])) > 0.15:
                yield (self.w_max * radius, sign * self.w_max)
        yield from self._face(goal)

    def _goto(
        self, goal, tolerance_m: float = 0.15, via=None, until=None
    ) -> Generator[Command, None, bool]:
        """Drive to ``goal`` on a planned path (through ``via`` last, when given); replans
        when the map changes."""
        version, path, seg, stuck = -1, None, 0, 0
        best_left, since_progress = math.inf, 0
        while True:
            x, y, yaw = self.pose
            if math.hypot(goal[0] - x, goal[1] - y) <= tolerance_m:
                return True
            if until is not None and until():
                return True
            since_progress += 1
            if since_progress > NO_PROGRESS_TICKS:  # blocked by something not yet perceived
                return False
            if version != self.map_version or path is None:
                path = self.grid.plan((x, y), via or goal)
                if path is not None and via is not None:
                    path = [*path, goal]
                version, seg = self.map_version, 0
                if path is None or len(path) < 2:
                    stuck += 1
                    if stuck > 3:
                        return False
                    yield (0.0, 0.0)
                    continue
            v, w, seg, left = control.track(
                path,
                seg,
                x,
                y,
                yaw,
                self.v_max,
                self.w_max,
                open_space=self.grid.clearance_at(x, y) > OPEN_SPACE_M,
                tight=self.grid.clearance_at(x, y) < TIGHT_M,
            )
            if left <= 0.05:  # the end of the path (the goal itself may be blocked)
                return True
            if left < best_left - 0.1:
                best_left, since_progress = left, 0
            yield (v, w)
