"""Sub-task 3: approach the chosen furniture at a spot from which its top can be seen, and
turn the viewing cone on it (stepping back instead when already too close in front of it);
in verified mode, look again from other spots at what of the top is not seen yet.

Mixed into :class:`services.planner.behaviour.FetchBehaviour`.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Generator

import numpy as np

from services.planner.motions import NO_PROGRESS_TICKS
from services.planner.viewpoints import Spot, TopView
from shared.geometry import Point, wrap_angle
from shared.grounding import box_of
from shared.schema import FurniturePercept, ObjectPercept

Command = tuple[float, float]
TURN_COST_M = 0.4  # choosing a viewpoint: a radian of turning costs as much as 0.4 m
GOOD_SHARE = 0.9  # a spot is good when it shows this share of what the best spot shows
BACK_OFF_M, BACK_OFF_MPS = 0.8, 0.25  # the most the robot steps back to see a top, and how fast
BACK_OFF_RAD = 0.6  # ... when the top is within this bearing of its heading
MAX_LOOKS = 3  # verified mode: spots looked from after the first, at what is still unseen
LEFT_SHARE = 0.05  # ... while more than this share of the top is unseen
MAX_TRIES = 6  # spots tried in turn when the robot cannot reach one
FAILED_NEAR_M = 0.5  # ... a spot it could not reach rules out those this near it


class Approach:
    """Approach and face a furniture item (needs the behaviour's state)."""

    def _top_view(self, f: FurniturePercept, place: Point | None = None) -> TopView:
        boxes = [(box_of(g), g.height_m) for g in self.memory.furniture.values()]
        walls = list(self.world.walls)
        view = TopView(box_of(f), f.height_m, self.r.sensor, walls, boxes, focus=place)
        view.observe(*self.pose)
        self.top_view = view  # every tick's pose marks what it shows (``step``)
        return view

    def _approach(
        self, f: FurniturePercept, until=None, place: Point | None = None
    ) -> Generator[Command, None, bool]:
        """Go to the cheapest good spot to see the top from (above all ``place``, the part
        the description names), and face it, or stop as soon as ``until()`` (verified mode:
        the object is in view on it). False when no spot shows any of it, or none can be
        reached."""
        view = self._top_view(f, place)
        spots = view.spots(self.grid.reachable_from(self.pose[:2]))
        if not spots:
            return False
        best = max(s.shows for s in spots)
        if until is not None and until():
            return True
        backed = yield from self._back_off(view, GOOD_SHARE * best)
        if backed:
            self._set(behaviour="face", detail=f"turning the viewing cone on {f.id}")
            yield from self._face(view.aim(*self.pose[:2]), until=until)
            return True
        version = self.map_version
        ok = yield from self._visit(view, spots, f.id, until=until)
        done = until is not None and until()
        if ok and not done and self.map_version != version:  # seen on the way: may hide it
            spots = view.spots(self.grid.reachable_from(self.pose[:2]))
            here = view.spot_at(*self.pose[:2])
            if spots and here.shows < GOOD_SHARE * max(s.shows for s in spots):
                ok = yield from self._visit(view, spots, f.id, until=until)
        return ok

    def _visit(
        self, view: TopView, spots: list[Spot], fid: str, until=None
    ) -> Generator[Command, None, bool]:
        """Drive to the cheapest of the spots that show nearly the most (then to the others),
        and face as it says. A spot that cannot be reached rules out those near it, and the
        rest are checked again on the map as it is then."""
        best = max(s.shows for s in spots)
        order = sorted(spots, key=lambda s: (s.shows < GOOD_SHARE * best, self._spot_cost(s)))
        failed: list[Spot] = []
        for _ in range(MAX_TRIES):
            reach = self.grid.reachable_from(self.pose[:2])
            left = [
                s
                for s in order
                if reach(s.x_m, s.y_m)
                and all(math.hypot(s.x_m - f.x_m, s.y_m - f.y_m) > FAILED_NEAR_M for f in failed)
            ]
            if not left:
                return False
            s = left[0]
            facing = s.yaw_rad
            pre = (s.x_m - 0.35 * math.cos(facing), s.y_m - 0.35 * math.sin(facing))
            goal = (s.x_m, s.y_m)
            lead = pre if self.grid.free(*pre) and self.grid.segment_free(pre, goal) else None
            ok = yield from self._goto(goal, tolerance_m=0.12, via=lead, until=until)
            if ok or (until is not None and until()):
                break
            failed.append(s)
        else:
            return False
        self._set(behaviour="face", detail=f"turning the viewing cone on {fid}")
        yield from self._face(s.yaw_rad, until=until)
        return True

    def _spot_cost(self, s: Spot) -> float:
        """Metres to drive plus the turning it takes (``TURN_COST_M`` per radian): toward the
        spot, then at it toward the top; a spot next to the robot is a turn on the spot."""
        x, y, yaw = self.pose
        d = math.hypot(s.x_m - x, s.y_m - y)
        if d < 0.2:
            return d + TURN_COST_M * abs(wrap_angle(s.yaw_rad - yaw))
        travel = math.atan2(s.y_m - y, s.x_m - x)
        turns = abs(wrap_angle(travel - yaw)) + abs(wrap_angle(s.yaw_rad - travel))
        return d + TURN_COST_M * turns

    def _look_again(self, f: FurniturePercept, seen) -> Generator[Command, None, None]:
        """Verified mode, the object not seen on the top yet: look from the spots that show
        most of what is still unseen (the far end of a long counter, the other side of a
        bed), as a person walks round a table, until ``seen()`` or little is left unseen."""
        view = self.top_view if self.top_view is not None else self._top_view(f)
        for _ in range(MAX_LOOKS):
            if seen() or view.unseen_share <= LEFT_SHARE:
                return
            here = view.spot_at(*self.pose[:2], fresh=True)
            spots = view.spots(self.grid.reachable_from(self.pose[:2]), fresh=True)
            if here.shows:
                spots.append(here)
            if not spots:
                return
            self._set(behaviour="look_again", detail=f"looking at the rest of {f.id}")
            ok = yield from self._visit(view, spots, f.id, until=seen)
            if not ok:
                return

    def _back_off(self, view: TopView, enough: float) -> Generator[Command, None, bool]:
        """Too close to a top the robot already faces: step straight back until it is in
        view (a person steps back rather than turning around to walk to a spot behind).
        False, without moving, when backing up cannot give a view."""
        x, y, yaw = self.pose
        cx, cy = view.top.center
        if abs(wrap_angle(math.atan2(cy - y, cx - x) - yaw)) > BACK_OFF_RAD:
            return False
        detail = "stepping back to bring the top into view"
        return (
            yield from self._step_back(lambda px, py: view.spot_at(px, py).shows >= enough, detail)
        )

    def _bring_into_view(self, o: ObjectPercept) -> Generator[Command, None, bool]:
        """Facing an object seen before that is out of view now (too close: below the
        cone): step back until the sensor model shows it."""
        if self.top_view is None:
            return False
        point = np.array([[o.x_m, o.y_m, o.z_m]], float)
        sight, reach = self.top_view.sight, self.top_view.reach_m
        yaw = self.pose[2]
        detail = f"stepping back to bring the {o.name} into view"
        return (
            yield from self._step_back(
                lambda px, py: bool(sight.in_view(point, reach, px, py, yaw)[0]), detail
            )
        )

    def _step_back(
        self, shows: Callable[[float, float], bool], detail: str
    ) -> Generator[Command, None, bool]:
        """Step straight back (at most ``BACK_OFF_M``) to the first place where ``shows``;
        True when already there, False without moving when no place backing up reaches
        does."""
        x, y, yaw = self.pose
        if shows(x, y):
            return True  # already in view: only the facing is left
        goal = None
        for k in range(1, int(BACK_OFF_M / 0.05) + 1):
            d = 0.05 * k
            p = (x - d * math.cos(yaw), y - d * math.sin(yaw))
            if not self.grid.free(*p) or not self.grid.segment_free((x, y), p):
                return False
            if shows(*p):
                goal = p
                break
        if goal is None:
            return False
        self._set(behaviour="back_off", detail=detail)
        want = math.hypot(goal[0] - x, goal[1] - y)
        for _ in range(NO_PROGRESS_TICKS):  # bounded: a bump not on the map stops it
            if math.hypot(self.pose[0] - x, self.pose[1] - y) >= want:
                return True
            yield (-BACK_OFF_MPS, 0.0)
        return False
