"""The perception node: ``trial/start``, ``odom``, ``trial/end`` in; ``percepts`` and
``trial/snapshot`` out. The logic is in :mod:`services.perception.oracle`.

On Zenoh a trial's first odometry can overtake its ``trial/start`` (they come from different
publishers): odometry of a trial not started yet is held, a bounded number per robot, until
the start names its home; what is still held after ``HOLD_S`` is dropped with an error event.
"""

from __future__ import annotations

from services.perception.oracle import Oracle
from shared import keys
from shared.errors import UnknownId, WorldFileError
from shared.node import Node, Out
from shared.schema import Odometry, TrialEnd, TrialStart
from shared.worlds import Worlds

HOLD_S = 5.0  # wall time an early odometry waits for its trial's start (about)
CHECK_S = 0.5  # how often held odometry is checked
MAX_HELD = 64  # per robot


class PerceptionNode(Node):
    id = "perception"

    def __init__(self, worlds: Worlds) -> None:
        super().__init__()
        self.oracle = Oracle(worlds)
        self.held: dict[str, list[tuple[int, Odometry]]] = {}
        self.checks = 0  # timer ticks so far (none on a lock-step bus)

    def on_trial_start(self, msg: TrialStart) -> list[Out]:
        robot = msg.robot
        try:
            self.oracle.start_trial(robot, msg)
        except (UnknownId, WorldFileError) as exc:
            self.held.pop(robot, None)
            key = keys.key(robot, keys.TRIAL_START)
            return [self.error(robot, key, "unknown_scenario", str(exc), msg.trial)]
        self.log.info("%s: trial %s in %s, scenario %s", robot, msg.trial, msg.world, msg.scenario)
        held = [o for _, o in self.held.pop(robot, []) if o.trial == msg.trial]
        return [out for odom in held for out in self.on_odom(odom)]

    def on_odom(self, msg: Odometry) -> list[Out]:
        st = self.oracle.state(msg.robot)
        if st is None or msg.trial != st.trial:
            held = self.held.setdefault(msg.robot, [])
            held.append((self.checks, msg))
            del held[:-MAX_HELD]
            return []
        return [(keys.PERCEPTS, self.oracle.percepts(msg.robot, msg))]

    def on_trial_end(self, msg: TrialEnd) -> list[Out]:
        st = self.oracle.state(msg.robot)
        if st is None or st.trial != msg.trial:
            return []  # not this node's trial (or one refused at its start)
        snap = self.oracle.snapshot(msg.robot, msg)
        self.log.info(
            "%s: trial %s ended: %s (%s)", msg.robot, msg.trial, snap.status, snap.message
        )
        return [(keys.SNAPSHOT, snap)]

    def timers(self):
        return [(CHECK_S, self.drop_stale)]

    def drop_stale(self, _now_s: float) -> list[Out]:
        self.checks += 1
        out: list[Out] = []
        for robot in list(self.held):
            held = self.held[robot]
            fresh = [(t, o) for t, o in held if (self.checks - t) * CHECK_S <= HOLD_S]
            if len(fresh) < len(held):
                last = held[-1][1]
                out.append(
                    self.error(
                        robot,
                        keys.key(robot, keys.ODOM),
                        "no_trial",
                        f"{len(held) - len(fresh)} odometry sample(s) of trial {last.trial!r}, "
                        "which never started, dropped",
                        last.trial,
                    )
                )
            if fresh:
                self.held[robot] = fresh
            else:
                del self.held[robot]
        return out
