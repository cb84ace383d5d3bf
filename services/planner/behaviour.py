"""The two-tier behaviour model (paper section III.E) as one coroutine per trial.

Higher tier, three sub-tasks: (1) choose the target room and enter it through its door,
planning on the known structure map; (2) follow the description: a dynamic one move by move
(turn; go forward until the next cue or an obstacle), a static one by looking around until
the chain grounds in what was seen; (3) approach the chosen furniture at a spot from which
its top can be seen, and turn the viewing cone on it. In verified mode the named object
must then be in view; when it is not, the robot tries the next candidate (the other
reference frame's choice first, then the other table-like items of the room).

Lower tier: spin, move forward, move to a goal, look out (active search), approach, face.
The robot learns furniture and objects only from percepts and remembers them; it plans on
the structure plus what it has perceived, and replans when that changes.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Generator
from dataclasses import dataclass, field

import numpy as np

from services.planner import control
from services.planner.coverage import Coverage
from services.planner.viewpoints import sees_top, viewpoints
from shared.errors import GroundingRefused, QueryError, UnknownId
from shared.geometry import Box, pose_of, wrap_angle
from shared.grounding import Candidate, Grounding, box_of, candidate_order, matches
from shared.moves import LOOK_AHEAD_M, predict_pose, step_limit_m, toward_heading
from shared.occupancy import world_grid
from shared.schema import (
    FurniturePercept,
    ObjectPercept,
    Percepts,
    Pose,
    RdtChain,
    RdtNode,
    Status,
    Subtask,
    TrialEnd,
)
from shared.world import Room, World

Command = tuple[float, float]
# (target, nodes, furniture, entry, room id, current pose, probe points) -> Grounding
GroundFn = Callable[
    [str, list[RdtNode], list[FurniturePercept], Pose, str, Pose | None, np.ndarray | None],
    Grounding,
]
MAX_LOOKOUTS = 8
NO_PROGRESS_TICKS = 150  # a drive that gets no closer for this long (15 s) gives up
INFLATION_MARGIN_M = 0.1  # planned paths keep this much clearance beyond the robot's radius
MIN_GAIN = 0.5  # turn toward unseen places only when they promise this much
PROMISE_MARGIN = 1.3  # an unseen place must promise this much more than the best seen
MIN_PROMISING_CELLS = 3  # fewer unseen promising cells than this cannot hide a table
SHORTCUT = 0.3  # a route's goal seen with this score ends the moves early
SWEEP_MPS = 0.2  # walking speed while looking around
TURN_COST_M = 0.4  # choosing a viewpoint: a radian of turning costs as much as 0.4 m
BACK_OFF_M, BACK_OFF_MPS = 0.8, 0.25  # the most the robot steps back to see a top, and how fast
BACK_OFF_RAD = 0.6  # ... when the top is within this bearing of its heading
OPEN_SPACE_M = 0.8  # clearance from anything known above which sharp turns are arcs
TIGHT_M = 0.5  # clearance below which the robot turns on the spot before driving on


@dataclass
class Outcome:
    status: str
    message: str
    target_room: str = ""
    target_furniture: str = ""

    def trial_end(self, robot: str, trial: str, stamp_s: float) -> TrialEnd:
        """The outcome as the message that ends the trial."""
        return TrialEnd(
            robot=robot,
            trial=trial,
            stamp_s=stamp_s,
            status=self.status,
            message=self.message,
            target_room=self.target_room,
            target_furniture=self.target_furniture,
        )


@dataclass
class BehaviourView:
    subtask: str = Subtask.IDLE
    behaviour: str = "wait"
    node_index: int = -1
    detail: str = ""


@dataclass
class Memory:
    furniture: dict[str, FurniturePercept] = field(default_factory=dict)
    objects: dict[str, ObjectPercept] = field(default_factory=dict)


class FetchBehaviour:
    """Feed ``step(percepts)`` once per tick; it returns a command until ``outcome`` is set."""

    def __init__(self, world: World, chain: RdtChain, mode: str, ground_fn: GroundFn) -> None:
        # verified mode confirms the named object; with none named it cannot, as in paper mode
        self.world, self.chain = world, chain
        self.mode = mode if chain.object else "paper"
        self.ground_fn = ground_fn
        self.r = world.robot
        self.v_max, self.w_max = self.r.max_linear_speed_mps, self.r.max_angular_speed_radps
        self.grid = world_grid(world, inflation_m=self.r.radius_m + INFLATION_MARGIN_M)
        self.memory = Memory()
        self.view = BehaviourView()
        self.outcome: Outcome | None = None
        self.pose = (self.r.start_x_m, self.r.start_y_m, self.r.start_yaw_rad)
        self.map_version = 0
        self.coverage: Coverage | None = None
        self._grounding: tuple[tuple, Grounding] | None = None
        self._prediction: tuple[int, Pose] | None = None
        self._script = self._run()

    # --- per tick ----------------------------------------------------------------------
    def step(self, p: Percepts) -> Command:
        self.pose = (p.x_m, p.y_m, p.yaw_rad)
        for f in p.furniture:
            if f.id not in self.memory.furniture:
                self.memory.furniture[f.id] = f
                self.grid.add_box(f.id, box_of(f))
                if self.coverage is not None:
                    self.coverage.add_furniture(box_of(f), f.height_m)
                self.map_version += 1
        for o in p.objects:
            self.memory.objects[o.name] = o
        if self.coverage is not None:
            self.coverage.observe(*self.pose)
        if self.outcome is not None:
            return (0.0, 0.0)
        try:
            return next(self._script)
        except StopIteration as stop:
            self.outcome = stop.value
        except QueryError as exc:  # the reasoner did not answer: say so, never guess
            self.outcome = Outcome(Status.ABORTED, f"grounding failed: {exc}")
        except (UnknownId, GroundingRefused) as exc:  # the chain names what this home lacks
            self.outcome = Outcome(Status.UNGROUNDED, f"this home has no such place: {exc}")
        self.view.subtask, self.view.behaviour = Subtask.DONE, "stopped"
        return (0.0, 0.0)

    def _set(
        self,
        subtask: str | None = None,
        behaviour: str | None = None,
        detail: str | None = None,
        node: int | None = None,
    ) -> None:
        if subtask is not None:
            self.view.subtask = subtask
        if behaviour is not None:
            self.view.behaviour = behaviour
        if detail is not None:
            self.view.detail = detail
        if node is not None:
            self.view.node_index = node

    # --- the higher tier ---------------------------------------------------------------
    def _run(self) -> Generator[Command, None, Outcome]:
        chain = self.chain
        if chain.status != Status.RUNNING:
            return Outcome(chain.status, chain.message or "the description was not understood")
        room = self.world.room(chain.room)
        self._set(Subtask.ENTER_ROOM, "move_to", f"door of {room.id}")
        entry = yield from self._enter(room)
        if entry is None:
            return Outcome(Status.UNREACHABLE, f"no path into the {room.id}", room.id)
        self.coverage = Coverage(
            room.bounds,
            list(self.world.walls),
            math.radians(self.r.sensor.horizontal_fov_deg),
            self.r.sensor.furniture_recognition_range_m,
            self.r.sensor.height_m,
        )
        for f in self.memory.furniture.values():
            self.coverage.add_furniture(box_of(f), f.height_m)
        self.coverage.observe(*self.pose)
        self._set(Subtask.FOLLOW_DESCRIPTION)
        target = chain.target
        current = None
        if chain.instruction_kind == "dynamic":
            # A person shortcuts a route once they see where it leads: when what is seen
            # already grounds the description from the pose the moves would reach, go there.
            landmarks = [n.reference_object for n in chain.nodes if n.direction == "toward"]

            def seen_the_goal() -> bool:
                if any(self._locate(name) is None for name in landmarks):
                    return False  # where the moves lead is not known yet
                predicted = self._predicted(room, entry)
                g = self._grounded(room, target, entry, predicted)
                sure, _ = self._promise(g, set(), room)
                best = g.ranked("intrinsic")
                return sure and bool(best) and best[0].named and best[0].score >= SHORTCUT

            cut = yield from self._moves(room, seen_the_goal)
            current = self._predicted(room, entry) if cut else pose_of(*self.pose)
            if cut:
                self._set(behaviour="shortcut", detail="the route's goal is already in sight")
        tried: set[str] = set()
        while True:
            self._set(Subtask.FOLLOW_DESCRIPTION if not tried else Subtask.SEARCH_TARGET)
            g = yield from self._find(room, target, entry, current, tried)
            if g is None:
                what = f"the {chain.object}" if chain.object else f"a {target}"
                seen = f" (tried {', '.join(sorted(tried))})" if tried else ""
                return Outcome(
                    Status.NO_TARGET_FOUND,
                    f"no {target} holding {what} matching "
                    f"the description was found in the {room.id}{seen}",
                    room.id,
                )
            order = [c for c in self._order(g, room) if c.id not in tried]
            if not order:
                return Outcome(
                    Status.NO_TARGET_FOUND,
                    f"the {chain.object} was on none of {', '.join(sorted(tried))}",
                    room.id,
                )
            best = order[0]
            note = " (reference frames disagree)" if g.ambiguous else ""
            self._set(Subtask.SEARCH_TARGET, "approach", f"{best.id} ({best.score:.2f}){note}")
            ok = yield from self._approach(self.memory.furniture[best.id])
            tried.add(best.id)
            if not ok:
                if self.mode == "verified":
                    continue
                return Outcome(
                    Status.UNREACHABLE,
                    f"no viewpoint of {best.id} could be reached",
                    room.id,
                    best.id,
                )
            why = f"facing {best.id}: " + "; ".join(best.reasons) + note
            if self.mode != "verified":
                return Outcome(Status.ARRIVED, why, room.id, best.id)
            if self._object_on(best.id):
                return Outcome(
                    Status.ARRIVED,
                    f"{chain.object} confirmed on {best.id}; {why}",
                    room.id,
                    best.id,
                )

    def _order(self, g: Grounding, room: Room) -> list[Candidate]:
        """Paper mode: the intrinsic frame's best; verified mode: both frames, then the rest;
        an object already seen on a candidate goes first."""
        pos = {fid: (f.center_x_m, f.center_y_m) for fid, f in self.memory.furniture.items()}
        order = candidate_order(g, self.mode, pose_of(*self.pose), pos)
        if self.mode == "verified":
            holder = self._holder_of_object(room)
            if holder is not None:
                hit = [c for c in g.ranked("intrinsic") if c.id == holder]
                order = hit + [c for c in order if c.id != holder]
        return order

    def _holder_of_object(self, room: Room) -> str | None:
        """The perceived furniture under the named object, once the object has been seen."""
        o = self.memory.objects.get(self.chain.object) if self.chain.object else None
        if o is None:
            return None
        for f in self.memory.furniture.values():
            if box_of(f).contains(o.x_m, o.y_m, margin=0.05) and room.contains(o.x_m, o.y_m):
                return f.id
        return None

    def _object_on(self, fid: str) -> bool:
        o = self.memory.objects.get(self.chain.object)
        return o is not None and box_of(self.memory.furniture[fid]).contains(o.x_m, o.y_m, 0.05)

    # --- sub-task 1 --------------------------------------------------------------------
    def _enter(self, room: Room) -> Generator[Command, None, Pose | None]:
        entry = self.world.entry_pose(room.id)
        ok = yield from self._goto((entry.x_m, entry.y_m), tolerance_m=0.25)
        if not ok:
            return None
        return pose_of(self.pose[0], self.pose[1], entry.yaw_rad)

    # --- sub-task 2 --------------------------------------------------------------------
    def _moves(self, room: Room, stop: Callable[[], bool]) -> Generator[Command, None, bool]:
        """Execute the moves in order; True when ``stop`` cut them short."""
        for i, node in enumerate(self.chain.nodes):
            if node.reference != "NONE":
                continue
            if node.direction in ("left", "right"):
                self._set(behaviour="turn", detail=node.phrase, node=i)
                move = self._turn(math.pi / 2 if node.direction == "left" else -math.pi / 2)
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

    def _forward(
        self, node: RdtNode, room: Room, limit: float | None = None
    ) -> Generator[Command, None, None]:
        """Straight ahead as far as the step says (with no distance: until an obstacle or
        the room's end, as a person takes "go forward")."""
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

    def _grounded(self, room: Room, target: str, entry: Pose, current: Pose | None) -> Grounding:
        key = (self.map_version, current)
        if self._grounding is None or self._grounding[0] != key:
            g = self.ground_fn(
                target,
                self.chain.nodes,
                list(self.memory.furniture.values()),
                entry,
                room.id,
                current,
                self.coverage.pts if self.coverage is not None else None,
            )
            self._grounding = (key, g)
        return self._grounding[1]

    def _promise(self, g: Grounding, tried: set[str], room: Room) -> tuple[bool, np.ndarray]:
        """(sure, weight): sure when nothing still unseen could hold a better candidate than
        the best one seen; weight = how promising each unseen cell still is (0 = not)."""
        assert self.coverage is not None
        unseen = ~self.coverage.seen
        if self.mode == "verified" and self._holder_of_object(room) not in (None, *tried):
            return True, np.zeros(len(unseen))
        left = [c for c in g.ranked("intrinsic") if c.id not in tried]
        if not g.references_seen:  # look for the reference itself, anywhere unseen
            return False, unseen.astype(float)
        bar = max((c.approx for c in left), default=0.0)
        hope = np.asarray(g.probe_scores, float) if g.probe_scores else np.ones(len(unseen))
        weight = np.where(unseen & (hope > PROMISE_MARGIN * bar + 1e-3), hope, 0.0)
        if np.count_nonzero(weight) < MIN_PROMISING_CELLS:  # too small to hide a table
            weight[:] = 0.0
        sure = bool(left) and left[0].named and not weight.any()
        return sure, weight

    def _find(
        self, room: Room, target: str, entry: Pose, current: Pose | None, tried: set[str]
    ) -> Generator[Command, None, Grounding | None]:
        """Active search: look where a better candidate could still be, until none could
        (the best place is then known), turning toward or going to the most promising
        unseen places."""

        def sure() -> bool:
            return self._promise(self._grounded(room, target, entry, current), tried, room)[0]

        scans, failed = 0, []
        for _ in range(3 * MAX_LOOKOUTS):
            g = self._grounded(room, target, entry, current)
            done, weight = self._promise(g, tried, room)
            if done or not weight.any():
                break
            heading, gain = self.coverage.best_heading(*self.pose[:2], weight)
            if gain >= MIN_GAIN and scans < 2:  # a look around, then move on
                scans += 1
                self._set(behaviour="scan", detail="turning toward what is not yet seen")
                yield from self._sweep(heading, room, until=sure)
                continue
            scans = 0
            spot = self.coverage.best_lookout(
                *self.pose[:2],
                lambda x, y: (
                    self.grid.free(x, y)
                    and not any(math.hypot(x - fx, y - fy) < 0.5 for fx, fy in failed)
                ),
                weight,
            )
            if spot is None:
                break
            self._set(behaviour="look_out", detail=f"to ({spot[0]:.1f}, {spot[1]:.1f})")
            ok = yield from self._goto(spot, tolerance_m=0.3, until=sure)
            if not ok:
                failed.append(spot)
        g = self._grounded(room, target, entry, current)
        left = [c for c in g.ranked("intrinsic") if c.id not in tried]
        return g if left else None

    # --- sub-task 3 --------------------------------------------------------------------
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

    # --- lower tier --------------------------------------------------------------------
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
