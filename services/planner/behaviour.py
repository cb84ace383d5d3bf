"""The two-tier behaviour model (paper section III.E) as one coroutine per trial.

Higher tier, three sub-tasks: (1) choose the target room and enter it through its door,
planning on the known structure map; (2) follow the description: a dynamic one move by move
(turn; go forward until the next cue or an obstacle), a static one by looking around until
the chain grounds in what was seen; (3) approach the chosen furniture at a spot from which
its top can be seen, and turn the viewing cone on it. In verified mode the named object
must then be in view: the robot stops as soon as it is, looks again from other spots at
what of the top is still unseen, and when the object is not there tries the next candidate
(the other reference frame's choice first, then every other top of the room).

Lower tier: spin, move forward, move to a goal, look out (active search), approach, face.
The robot learns furniture and objects only from percepts and remembers them; it plans on
the structure plus what it has perceived, and replans when that changes.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Generator
from dataclasses import dataclass, field

import numpy as np

from services.planner.approach import Approach
from services.planner.coverage import Coverage
from services.planner.motions import Motions
from services.planner.route import Route
from services.planner.search import Search
from services.planner.viewpoints import TopView
from shared.errors import GroundingRefused, QueryError, UnknownId
from shared.geometry import pose_of
from shared.grounding import TIE_SHARE, Candidate, Grounding, box_of, candidate_order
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
# (target, nodes, furniture, entry, room id, current pose, probe points, objects seen)
# -> Grounding
GroundFn = Callable[
    [
        str,
        list[RdtNode],
        list[FurniturePercept],
        Pose,
        str,
        Pose | None,
        np.ndarray | None,
        list[ObjectPercept],
    ],
    Grounding,
]
INFLATION_MARGIN_M = 0.1  # planned paths keep this much clearance beyond the robot's radius
TIGHT_MARGIN_M = 0.03  # ... or this much, through a gap no path passes otherwise
SHORTCUT = 0.3  # a route's goal seen with this score ends the moves early
TOLD_OFF_SHARE = 0.2  # paper mode: an item whose score falls below this share is told off


@dataclass(frozen=True, kw_only=True)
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
    in_view: set[str] = field(default_factory=set)  # the objects of the latest percepts


class FetchBehaviour(Route, Search, Approach, Motions):
    """Feed ``step(percepts)`` once per tick; it returns a command until ``outcome`` is set."""

    def __init__(
        self, world: World, chain: RdtChain, mode: str, ground_fn: GroundFn, requested: str = ""
    ) -> None:
        # verified mode confirms the object the request (or else the description) names:
        # the request says what the user wants, the description may name other things
        # ("past the table with the fruit bowl on it"); with none named it cannot, as in
        # paper mode
        self.world, self.chain = world, chain
        self.object = requested or chain.object
        self.mode = mode if self.object else "paper"
        self.ground_fn = ground_fn
        self.r = world.robot
        self.v_max, self.w_max = self.r.max_linear_speed_mps, self.r.max_angular_speed_radps
        self.grid = world_grid(
            world,
            inflation_m=self.r.radius_m + INFLATION_MARGIN_M,
            tight_m=self.r.radius_m + TIGHT_MARGIN_M,
        )
        self.memory = Memory()
        self.view = BehaviourView()
        self.outcome: Outcome | None = None
        self.pose = (self.r.start_x_m, self.r.start_y_m, self.r.start_yaw_rad)
        self.map_version = 0
        self.coverage: Coverage | None = None
        self.top_view: TopView | None = None  # the top being looked at, and what of it was seen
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
                if self.top_view is not None:
                    self.top_view.add_box(box_of(f), f.height_m)
                self.map_version += 1
        for o in p.objects:
            self.memory.objects[o.name] = o
        self.memory.in_view = {o.name for o in p.objects}
        if self.coverage is not None:
            self.coverage.observe(*self.pose)
        if self.top_view is not None:
            self.top_view.observe(*self.pose)
        if self.outcome is not None:
            return (0.0, 0.0)
        try:
            return next(self._script)
        except StopIteration as stop:
            self.outcome = stop.value
        except QueryError as exc:  # the reasoner did not answer: say so, never guess
            self.outcome = Outcome(status=Status.ABORTED, message=f"grounding failed: {exc}")
        except (UnknownId, GroundingRefused) as exc:  # the chain names what this home lacks
            self.outcome = Outcome(
                status=Status.UNGROUNDED, message=f"this home has no such place: {exc}"
            )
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
            return Outcome(
                status=chain.status, message=chain.message or "the description was not understood"
            )
        room = self.world.room(chain.room)
        self._set(Subtask.ENTER_ROOM, "move_to", f"door of {room.id}")
        entry = yield from self._enter(room)
        if entry is None:
            return Outcome(
                status=Status.UNREACHABLE,
                message=f"no path into the {room.id}",
                target_room=room.id,
            )
        self.coverage = Coverage(
            room.bounds,
            list(self.world.walls),
            math.radians(self.r.sensor.horizontal_fov_deg),
            self.r.sensor.furniture_recognition_range_m,
            self.r.sensor.height_m,
            inside=room.contains,
            min_range_m=self.r.sensor.min_range_m,
            vfov_rad=math.radians(self.r.sensor.vertical_fov_deg),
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
        explored = False
        while True:
            self._set(Subtask.FOLLOW_DESCRIPTION if not tried else Subtask.SEARCH_TARGET)
            g = yield from self._find(room, target, entry, current, tried)
            order = [] if g is None else [c for c in self._order(g, room) if c.id not in tried]
            chosen = order[0].score if order else 0.0
            seen_at_choice = (self.map_version, len(self.memory.objects))
            if order:
                best, reasons = order[0], order[0].reasons
                note = " (reference frames disagree)" if g.ambiguous else ""
                self._set(Subtask.SEARCH_TARGET, "approach", f"{best.id} ({best.score:.2f}){note}")
                fid = best.id
            else:
                other = self._other_top(room, tried) if self.mode == "verified" else None
                if other is None and self.mode == "verified" and not explored:
                    explored = True  # every top seen tried: look round the rest, once
                    if (yield from self._explore(room)):
                        continue
                if other is None:
                    return self._not_found(g, room, target, tried)
                # verified mode: the object was on no candidate; look on every other top
                fid, reasons, note = other, ("the last place left that can hold it",), ""
                self._set(Subtask.SEARCH_TARGET, "approach", f"{fid} (any top)")
            place = g.places.get(fid) if order else None  # order: g is not None
            in_view = None
            if self.mode == "verified":  # no need to go on once the object is in view on it

                def in_view(fid=fid) -> bool:
                    return self._object_on(fid) and self.object in self.memory.in_view

            ok = yield from self._approach(self.memory.furniture[fid], in_view, place)
            tried.add(fid)
            if not ok:
                if self.mode == "verified":
                    continue
                return Outcome(
                    status=Status.UNREACHABLE,
                    message=f"no viewpoint of {fid} could be reached",
                    target_room=room.id,
                    target_furniture=fid,
                )
            why = f"facing {fid}: " + "; ".join(reasons) + note
            if self.mode != "verified":
                seen_more = (self.map_version, len(self.memory.objects)) != seen_at_choice
                if seen_more and self._outranked(room, target, entry, current, fid, chosen, tried):
                    continue  # what it saw since, on the way or on it, puts another first
                return Outcome(
                    status=Status.ARRIVED, message=why, target_room=room.id, target_furniture=fid
                )
            if not self._object_on(fid):
                item = self.memory.furniture[fid]
                yield from self._look_again(item, lambda fid=fid: self._object_on(fid))
            if self._object_on(fid):
                if self.object not in self.memory.in_view:  # seen on the way: turn to it
                    o = self.memory.objects[self.object]
                    yield from self._face(math.atan2(o.y_m - self.pose[1], o.x_m - self.pose[0]))
                    yield from self._bring_into_view(o)
                return Outcome(
                    status=Status.ARRIVED,
                    message=f"{self.object} confirmed on {fid}; {why}",
                    target_room=room.id,
                    target_furniture=fid,
                )

    def _outranked(
        self, room, target, entry, current, fid: str, score: float, tried: set[str]
    ) -> bool:
        """Paper mode, facing the chosen item: what the robot saw since it chose tells it
        is not the one. Its score fell below ``TOLD_OFF_SHARE`` of what it was chosen with
        (the description tells its item apart by what lies on it: "not the one with the
        tissues on it"), or an item seen on the way fits the words clearly better (it
        scores more than the chosen one over ``TIE_SHARE``). The object itself is never
        looked for."""
        g = self._grounded(room, target, entry, current)
        ranked = g.ranked("intrinsic")
        now = next((c.score for c in ranked if c.id == fid), 0.0)
        if self.chain.telling and now < TOLD_OFF_SHARE * score:
            return True
        best = max((c.score for c in ranked if c.id not in tried), default=0.0)
        return best * TIE_SHARE > now

    def _not_found(self, g: Grounding | None, room: Room, target: str, tried: set[str]) -> Outcome:
        if g is None or not tried:
            what = f"the {self.object}" if self.object else f"a {target}"
            seen = f" (tried {', '.join(sorted(tried))})" if tried else ""
            return Outcome(
                status=Status.NO_TARGET_FOUND,
                message=f"no {target} holding {what} matching "
                f"the description was found in the {room.id}{seen}",
                target_room=room.id,
            )
        return Outcome(
            status=Status.NO_TARGET_FOUND,
            message=f"the {self.object} was on none of {', '.join(sorted(tried))}",
            target_room=room.id,
        )

    def _other_top(self, room: Room, tried: set[str]) -> str | None:
        """The nearest perceived item of the room with a top that can hold the object and
        that has not been looked at yet (verified mode's last resort)."""
        x, y, _ = self.pose
        left = [
            f
            for f in self.memory.furniture.values()
            if f.has_top and f.id not in tried and room.contains(f.center_x_m, f.center_y_m)
        ]
        if not left:
            return None
        return min(left, key=lambda f: math.hypot(f.center_x_m - x, f.center_y_m - y)).id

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
        o = self.memory.objects.get(self.object) if self.object else None
        if o is None:
            return None
        for f in self.memory.furniture.values():
            if box_of(f).contains(o.x_m, o.y_m, margin=0.05) and room.contains(o.x_m, o.y_m):
                return f.id
        return None

    def _object_on(self, fid: str) -> bool:
        o = self.memory.objects.get(self.object)
        return o is not None and box_of(self.memory.furniture[fid]).contains(o.x_m, o.y_m, 0.05)
