"""Sub-task 3: approach the chosen furniture at a spot from which its top can be seen, and
turn the viewing cone on it (stepping back instead when already too close in front of it).

Mixed into :class:`services.planner.behaviour.FetchBehaviour`.
"""

from __future__ import annotations

import math
from collections.abc import Generator

from services.planner.motions import NO_PROGRESS_TICKS
from services.planner.viewpoints import sees_top, viewpoints
from shared.geometry import Box, wrap_angle
from shared.grounding import box_of
from shared.schema import FurniturePercept

Command = tuple[float, float]
TURN_COST_M = 0.4  # choosing a viewpoint: a radian of turning costs as much as 0.4 m
BACK_OFF_M, BACK_OFF_MPS = 0.8, 0.25  # the most the robot steps back to see a top, and how fast
BACK_OFF_RAD = 0.6  # ... when the top is within this bearing of its heading
LONG_TOP_M = 1.2  # a top at least this long is looked along, end to end, in verified mode
END_SHARE = 0.8  # ... at points this share of its half-length from the middle
ALONG_M = 1.0  # ... from this far in front of an end it cannot make out from where it is


class Approach:
    """Approach and face a furniture item (needs the behaviour's state)."""

    def _approach(self, f: FurniturePercept) -> Generator[Command, None, bool]:
        top = box_of(f)
        boxes = [(box_of(g), g.height_m) for g in self.memory.furniture.values()]
        spots = viewpoints(
            top, f.height_m, self.r.sensor, list(self.world.walls), boxes, free=self.grid.free
        )
        if not spots:
            return False
        x, y, yaw = self.pose
        cx, cy = top.center
        backed = yield from self._back_off(top, f.height_m, boxes)
        if backed:
            self._set(behaviour="face", detail=f"turning the viewing cone on {f.id}")
            yield from self._face(math.atan2(cy - self.pose[1], cx - self.pose[0]))
            return True

        def cost(spot):
            """Metres to drive plus the turning it takes (``TURN_COST_M`` per radian):
            toward the spot, then at it toward the furniture; a spot next to the robot is
            a turn on the spot."""
            (sx, sy), _ = spot
            d = math.hypot(sx - x, sy - y)
            facing = math.atan2(cy - sy, cx - sx)
            if d < 0.2:
                return d + TURN_COST_M * abs(wrap_angle(facing - yaw))
            travel = math.atan2(sy - y, sx - x)
            turns = abs(wrap_angle(travel - yaw)) + abs(wrap_angle(facing - travel))
            return d + TURN_COST_M * turns

        spots.sort(key=cost)
        for (gx, gy), _ in spots[:6]:
            facing = math.atan2(cy - gy, cx - gx)
            pre = (gx - 0.35 * math.cos(facing), gy - 0.35 * math.sin(facing))
            lead = pre if self.grid.free(*pre) and self.grid.segment_free(pre, (gx, gy)) else None
            ok = yield from self._goto((gx, gy), tolerance_m=0.12, via=lead)
            if ok:
                break
        else:
            return False
        self._set(behaviour="face", detail=f"turning the viewing cone on {f.id}")
        yield from self._face(math.atan2(cy - self.pose[1], cx - self.pose[0]))
        return True

    def _look_along(self, f: FurniturePercept, seen) -> Generator[Command, None, None]:
        """Turn the cone on each end of a long top in turn (nearer end first), stopping as
        soon as ``seen()``: from one spot facing its middle, a long counter's ends can lie
        outside the viewing cone, as a person looks along it."""
        top = box_of(f)
        hx, hy = (top.xmax - top.xmin) / 2, (top.ymax - top.ymin) / 2
        if 2 * max(hx, hy) < LONG_TOP_M:
            return
        cx, cy = top.center
        if hx >= hy:
            ends = [(cx - END_SHARE * hx, cy), (cx + END_SHARE * hx, cy)]
        else:
            ends = [(cx, cy - END_SHARE * hy), (cx, cy + END_SHARE * hy)]
        x, y, _ = self.pose
        reach = self.r.sensor.small_object_recognition_range_m - 0.5
        for ex, ey in sorted(ends, key=lambda e: math.hypot(e[0] - x, e[1] - y)):
            self._set(behaviour="look_along", detail=f"looking along {f.id}")
            if math.hypot(ex - self.pose[0], ey - self.pose[1]) > reach:
                # too far to make out a small object: walk up to that end, in front of it
                front = f.front_yaw_rad
                spot = (ex + ALONG_M * math.cos(front), ey + ALONG_M * math.sin(front))
                if self.grid.free(*spot):
                    yield from self._goto(spot, tolerance_m=0.25, until=seen)
            yield from self._face(math.atan2(ey - self.pose[1], ex - self.pose[0]), until=seen)
            if seen():
                return

    def _back_off(self, top: Box, height_m: float, boxes) -> Generator[Command, None, bool]:
        """Too close to a top the robot already faces: step straight back until it is in
        view (a person steps back rather than turning around to walk to a spot behind).
        False, without moving, when backing up cannot give a view."""
        x, y, yaw = self.pose
        cx, cy = top.center
        if abs(wrap_angle(math.atan2(cy - y, cx - x) - yaw)) > BACK_OFF_RAD:
            return False
        walls = list(self.world.walls)
        if sees_top((x, y), top, height_m, self.r.sensor, walls, boxes):
            return True  # already in view: only the facing is left
        goal = None
        for k in range(1, int(BACK_OFF_M / 0.05) + 1):
            d = 0.05 * k
            p = (x - d * math.cos(yaw), y - d * math.sin(yaw))
            if not self.grid.free(*p) or not self.grid.segment_free((x, y), p):
                return False
            if sees_top(p, top, height_m, self.r.sensor, walls, boxes):
                goal = p
                break
        if goal is None:
            return False
        self._set(behaviour="back_off", detail="stepping back to bring the top into view")
        want = math.hypot(goal[0] - x, goal[1] - y)
        for _ in range(NO_PROGRESS_TICKS):  # bounded: a bump not on the map stops it
            if math.hypot(self.pose[0] - x, self.pose[1] - y) >= want:
                return True
            yield (-BACK_OFF_MPS, 0.0)
        return False
