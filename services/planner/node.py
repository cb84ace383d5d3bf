"""The planner node: ``trial/start``, ``rdt`` and ``percepts`` in; ``cmd_vel``, ``behaviour``
and ``trial/end`` out. One behaviour per robot; in lock-step every percept tick is answered
with exactly one velocity command until the trial ends.

Grounding is asked of the reasoner's ``ground`` queryable. When it does not answer, the
trial ends ``aborted`` saying so; only with an explicit ``local`` grounder (the planner's
``--local-grounding``) does the planner answer the same query in its own process, and the
trial's end says it did (``TrialEnd.local_grounding``).

A start for a robot that runs another trial, or of a trial that has already run, is refused;
percepts of the running trial must place the robot and every item on the map of its home,
no item larger than the home. A trial's state is freed when it ends (its own outcome or a
``trial/end`` from elsewhere), and any robot's after the idle time.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from dataclasses import dataclass

from services.planner.behaviour import FetchBehaviour, GroundFn
from shared import bounds, keys
from shared.errors import GroundingRefused, OutOfBounds, QueryError, UnknownId, WorldFileError
from shared.grounding import from_reply
from shared.node import Node, Out
from shared.schema import (
    BehaviourState,
    GroundingQuery,
    GroundingReply,
    Percepts,
    RdtChain,
    TrialEnd,
    TrialStart,
    VelocityCommand,
)
from shared.trial_guard import TrialGuard
from shared.world import World
from shared.worlds import Worlds

LocalGrounder = Callable[[GroundingQuery], GroundingReply]
STAMP_SLACK_S = 0.2  # an end may be stamped this much after the trial's last percepts


@dataclass
class RobotTrial:
    trial: str
    mode: str
    world: World
    world_id: str
    behaviour: FetchBehaviour | None = None
    pending: Percepts | None = None  # a tick that arrived before the chain
    ended: bool = False
    last_view: tuple = ()
    local_grounding: bool = False
    requested: str = ""  # the object the request names apart from the description
    stamp_s: float = 0.0  # of the last percepts


class PlannerNode(Node):
    id = "planner"

    def __init__(self, worlds: Worlds, local: LocalGrounder | None = None) -> None:
        super().__init__()
        self.worlds, self.local = worlds, local
        self.robots: dict[str, RobotTrial] = {}
        # On Zenoh, samples from different publishers may overtake each other: a trial's
        # chain or first percepts can arrive before its trial/start; keep them until then.
        self.early: dict[str, dict[str, RdtChain | Percepts]] = {}
        self.trials = TrialGuard()

    def on_trial_start(self, msg: TrialStart) -> list[Out]:
        robot = msg.robot
        busy = self.trials.refusal(robot, msg.trial)
        if busy:
            return [self.error(robot, keys.key(robot, keys.TRIAL_START), "busy", busy, msg.trial)]
        try:
            world = self.worlds.get(msg.world)
        except (UnknownId, WorldFileError) as exc:
            self.robots.pop(robot, None)
            return [
                self.error(
                    robot, keys.key(robot, keys.TRIAL_START), "unknown_world", str(exc), msg.trial
                )
            ]
        self.robots[robot] = RobotTrial(
            trial=msg.trial, mode=msg.mode, world=world, world_id=msg.world, requested=msg.object
        )
        self.trials.start(robot, msg.trial)
        early = {k: m for k, m in self.early.pop(robot, {}).items() if m.trial == msg.trial}
        out: list[Out] = []
        if "rdt" in early:
            out += self.on_rdt(early["rdt"])
        if "percepts" in early:
            out += self.on_percepts(early["percepts"])
        return out

    def _keep_early(self, kind: str, msg: RdtChain | Percepts) -> None:
        if self.trials.has_run(msg.robot, msg.trial):
            return  # a late or replayed sample of a trial that is over
        self.early.setdefault(msg.robot, {})[kind] = msg

    def on_trial_end(self, msg: TrialEnd) -> list[Out]:
        rt = self.robots.get(msg.robot)
        if rt is not None and rt.trial == msg.trial:
            if msg.stamp_s > rt.stamp_s + STAMP_SLACK_S:
                why = f"stamped {msg.stamp_s:g} s, but trial {msg.trial!r} has run {rt.stamp_s:g} s"
                key = keys.key(msg.robot, keys.TRIAL_END)
                return [self.error(msg.robot, key, "out_of_bounds", why, msg.trial)]
            self._free(msg.robot, msg.trial)
        return []

    def _free(self, robot: str, trial: str) -> None:
        self.trials.end(robot, trial)
        self.robots.pop(robot, None)
        self.early.pop(robot, None)

    def forget(self, robot: str) -> list[Out]:
        self.robots.pop(robot, None)
        self.early.pop(robot, None)
        self.trials.forget(robot)
        return []

    def _out_of_bounds(self, rt: RobotTrial, p: Percepts) -> str:
        try:
            bounds.check_pose(rt.world, p.x_m, p.y_m, "percepts pose")
            for i, f in enumerate(p.furniture):
                bounds.check_footprint(
                    rt.world, f.center_x_m, f.center_y_m, f.size_x_m, f.size_y_m, f"furniture[{i}]"
                )
            for i, o in enumerate(p.objects):
                bounds.check_pose(rt.world, o.x_m, o.y_m, f"objects[{i}]")
        except OutOfBounds as exc:
            return f"{exc.field}: {exc.reason}"
        return ""

    def on_rdt(self, chain: RdtChain) -> list[Out]:
        rt = self.robots.get(chain.robot)
        if rt is None or rt.trial != chain.trial:
            self._keep_early("rdt", chain)
            return []
        rt.behaviour = FetchBehaviour(
            rt.world, chain, rt.mode, self._grounder(rt, chain), rt.requested
        )
        if rt.pending is not None:
            pending, rt.pending = rt.pending, None
            return self.on_percepts(pending)
        return []

    def _grounder(self, rt: RobotTrial, chain: RdtChain) -> GroundFn:
        """Grounding asked of the reasoner's queryable (``local`` only when it fails), with
        the chain's place and telling cues and the small objects seen so far."""
        robot = chain.robot

        def fn(target, nodes, furniture, entry, room_id, current, probes=None, objects=()):
            q = GroundingQuery(
                robot=robot,
                trial=rt.trial,
                world=rt.world_id,
                target=target,
                room=room_id,
                nodes=nodes,
                furniture=furniture,
                entry=entry,
                current=current,
                probe_x_m=[] if probes is None else [float(v) for v in probes[:, 0]],
                probe_y_m=[] if probes is None else [float(v) for v in probes[:, 1]],
                place=chain.place,
                telling=chain.telling,
                objects=list(objects),
            )
            try:
                reply = self.ctx.query(robot, keys.GROUND, q, GroundingReply)
            except QueryError:
                if self.local is None:
                    raise
                self.log.warning("%s: the reasoner did not answer; grounding locally", robot)
                reply, rt.local_grounding = self.local(q), True
            if reply.status != "ok":
                raise GroundingRefused(reply.message or reply.status)
            return from_reply(reply)

        return fn

    def on_percepts(self, p: Percepts) -> list[Out]:
        robot = p.robot
        rt = self.robots.get(robot)
        if rt is None or rt.trial != p.trial:
            self._keep_early("percepts", p)
            return []
        if rt.ended:
            return []
        why = self._out_of_bounds(rt, p)
        if why:
            key = keys.key(robot, keys.PERCEPTS)
            return [self.error(robot, key, "out_of_bounds", why, p.trial)]
        rt.stamp_s = max(rt.stamp_s, p.stamp_s)
        if rt.behaviour is None:
            rt.pending = p
            return []
        b = rt.behaviour
        v, w = b.step(p)
        out: list[Out] = []
        view = (b.view.subtask, b.view.behaviour, b.view.node_index, b.view.detail)
        if view != rt.last_view:
            rt.last_view = view
            out.append(
                (
                    keys.BEHAVIOUR,
                    BehaviourState(
                        robot=robot,
                        trial=p.trial,
                        stamp_s=p.stamp_s,
                        subtask=view[0],
                        behaviour=view[1],
                        node_index=view[2],
                        detail=view[3],
                    ),
                )
            )
        if b.outcome is not None:
            rt.ended = True
            end = b.outcome.trial_end(robot, p.trial, p.stamp_s)
            if rt.local_grounding:
                end = dataclasses.replace(end, local_grounding=True)
            out.append((keys.TRIAL_END, end))
            self._free(robot, p.trial)
            return out
        out.append(
            (
                keys.CMD_VEL,
                VelocityCommand(
                    robot=robot, trial=p.trial, stamp_s=p.stamp_s, tick=p.tick, v_mps=v, w_radps=w
                ),
            )
        )
        return out
