"""Planner wiring: ``trial/start``, ``rdt`` and ``percepts`` in; ``cmd_vel``, ``behaviour``
and ``trial/end`` out. One behaviour per robot; in lock-step every percept tick is answered
with exactly one velocity command until the trial ends."""

from __future__ import annotations

from dataclasses import dataclass

from services.planner.behaviour import FetchBehaviour, GroundFn
from shared import keys
from shared.bus import QueryError, Service
from shared.grounding import from_reply
from shared.schema import (
    BehaviourState,
    GroundingQuery,
    GroundingReply,
    Percepts,
    RdtChain,
    TrialStart,
    VelocityCommand,
)
from shared.world import World


@dataclass
class RobotTrial:
    trial: str
    mode: str
    behaviour: FetchBehaviour | None = None
    pending: Percepts | None = None  # a tick that arrived before the chain
    ended: bool = False
    last_view: tuple = ()


class PlannerService:
    def __init__(self, service: Service, world: World) -> None:
        self.svc, self.world = service, world
        self.robots: dict[str, RobotTrial] = {}
        # Each subscription is delivered on its own thread, so a trial's chain or first
        # percepts can overtake its trial/start: keep them until the start arrives.
        self.early: dict[str, dict[str, RdtChain | Percepts]] = {}
        service.subscribe(keys.TRIAL_START, TrialStart, self.on_start)
        service.subscribe(keys.RDT, RdtChain, self.on_rdt)
        service.subscribe(keys.PERCEPTS, Percepts, self.on_percepts)

    def on_start(self, robot: str, msg: TrialStart) -> None:
        self.robots[robot] = RobotTrial(trial=msg.trial, mode=msg.mode)
        early = {k: m for k, m in self.early.pop(robot, {}).items() if m.trial == msg.trial}
        if "rdt" in early:
            self.on_rdt(robot, early["rdt"])
        if "percepts" in early:
            self.on_percepts(robot, early["percepts"])

    def _keep_early(self, robot: str, kind: str, msg: RdtChain | Percepts) -> None:
        self.early.setdefault(robot, {})[kind] = msg

    def on_rdt(self, robot: str, chain: RdtChain) -> None:
        rt = self.robots.get(robot)
        if rt is None or rt.trial != chain.trial:
            self._keep_early(robot, "rdt", chain)
            return
        rt.behaviour = FetchBehaviour(
            self.world, chain, rt.mode, self._ground_over_bus(robot, chain.trial)
        )
        if rt.pending is not None:
            pending, rt.pending = rt.pending, None
            self.on_percepts(robot, pending)

    def _ground_over_bus(self, robot: str, trial: str) -> GroundFn:
        """Grounding asked of the reasoner's queryable."""

        def fn(target, nodes, furniture, entry, room_id, current, probes=None):
            q = GroundingQuery(
                robot=robot,
                trial=trial,
                target=target,
                room=room_id,
                nodes=nodes,
                furniture=furniture,
                entry=entry,
                current=current,
                probe_x_m=[] if probes is None else [float(v) for v in probes[:, 0]],
                probe_y_m=[] if probes is None else [float(v) for v in probes[:, 1]],
            )
            try:
                return from_reply(self.svc.query(robot, keys.GROUND, q, GroundingReply))
            except QueryError as exc:
                self.svc.report_error(
                    robot, keys.key(robot, keys.GROUND), "query_failed", str(exc), trial
                )
                raise

        return fn

    def on_percepts(self, robot: str, p: Percepts) -> None:
        rt = self.robots.get(robot)
        if rt is None or rt.trial != p.trial:
            self._keep_early(robot, "percepts", p)
            return
        if rt.ended:
            return
        if rt.behaviour is None:
            rt.pending = p
            return
        b = rt.behaviour
        v, w = b.step(p)
        view = (b.view.subtask, b.view.behaviour, b.view.node_index, b.view.detail)
        if view != rt.last_view:
            rt.last_view = view
            self.svc.publish(
                robot,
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
        if b.outcome is not None:
            rt.ended = True
            o = b.outcome
            self.svc.publish(
                robot,
                keys.TRIAL_END,
                o.trial_end(robot, p.trial, p.stamp_s),
            )
            return
        self.svc.publish(
            robot,
            keys.CMD_VEL,
            VelocityCommand(
                robot=robot, trial=p.trial, stamp_s=p.stamp_s, tick=p.tick, v_mps=v, w_radps=w
            ),
        )
