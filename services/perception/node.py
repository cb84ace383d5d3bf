"""The perception node: ``trial/start``, ``odom``, ``trial/end`` in; ``percepts`` and
``trial/snapshot`` out. The logic is in :mod:`services.perception.oracle`.

On Zenoh a trial's first odometry can overtake its ``trial/start`` (they come from different
publishers): odometry of a trial not started yet is held, a bounded number per robot, until
the start names its home; what is still held after ``HOLD_S`` is dropped with an error event.

A start for a robot that runs another trial, or of a trial that has already run, is refused.
Odometry of the running trial must lie on the map of its home and move forward in ticks; an
end must name the running trial and not be stamped after its last tick. Once a trial's
snapshot is sent, the robot's state is freed (and any robot's after the idle time).
"""

from __future__ import annotations

from services.perception.oracle import Oracle
from shared import bounds, keys
from shared.errors import OutOfBounds, UnknownId, WorldFileError
from shared.node import Node, Out
from shared.schema import Odometry, TrialEnd, TrialStart
from shared.trial_guard import TrialGuard
from shared.worlds import Worlds

STAMP_SLACK_S = 0.2  # an end may be stamped this much after the trial's last odometry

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
        self.trials = TrialGuard()
        self.last_odom: dict[str, Odometry] = {}

    def on_trial_start(self, msg: TrialStart) -> list[Out]:
        robot = msg.robot
        busy = self.trials.refusal(robot, msg.trial)
        if busy:
            return [self.error(robot, keys.key(robot, keys.TRIAL_START), "busy", busy, msg.trial)]
        try:
            self.oracle.start_trial(robot, msg)
        except (UnknownId, WorldFileError) as exc:
            self.held.pop(robot, None)
            key = keys.key(robot, keys.TRIAL_START)
            return [self.error(robot, key, "unknown_scenario", str(exc), msg.trial)]
        self.trials.start(robot, msg.trial)
        self.last_odom.pop(robot, None)
        self.log.info("%s: trial %s in %s, scenario %s", robot, msg.trial, msg.world, msg.scenario)
        held = [o for _, o in self.held.pop(robot, []) if o.trial == msg.trial]
        return [out for odom in held for out in self.on_odom(odom)]

    def on_odom(self, msg: Odometry) -> list[Out]:
        st = self.oracle.state(msg.robot)
        if st is None or msg.trial != st.trial:
            if self.trials.has_run(msg.robot, msg.trial):
                return []  # a late or replayed sample of a trial that is over
            held = self.held.setdefault(msg.robot, [])
            held.append((self.checks, msg))
            del held[:-MAX_HELD]
            return []
        last = self.last_odom.get(msg.robot)
        key = keys.key(msg.robot, keys.ODOM)
        if last is not None and msg.tick <= last.tick:
            why = f"tick {msg.tick} after tick {last.tick} of trial {msg.trial!r}"
            return [self.error(msg.robot, key, "out_of_bounds", why, msg.trial)]
        try:
            bounds.check_pose(st.world, msg.x_m, msg.y_m, "odometry pose")
        except OutOfBounds as exc:
            return [self.error(msg.robot, key, "out_of_bounds", exc.reason, msg.trial)]
        self.last_odom[msg.robot] = msg
        return [(keys.PERCEPTS, self.oracle.percepts(msg.robot, msg))]

    def on_trial_end(self, msg: TrialEnd) -> list[Out]:
        st = self.oracle.state(msg.robot)
        if st is None or st.trial != msg.trial or not self.trials.running(msg.robot, msg.trial):
            return []  # not this node's running trial (or one refused at its start)
        last = self.last_odom.get(msg.robot)
        ran = last.stamp_s if last is not None else 0.0
        if msg.stamp_s > ran + STAMP_SLACK_S:
            why = f"stamped {msg.stamp_s:g} s, but trial {msg.trial!r} has run {ran:g} s"
            key = keys.key(msg.robot, keys.TRIAL_END)
            return [self.error(msg.robot, key, "out_of_bounds", why, msg.trial)]
        self.trials.end(msg.robot, msg.trial)
        snap = self.oracle.snapshot(msg.robot, msg)
        self.log.info(
            "%s: trial %s ended: %s (%s)", msg.robot, msg.trial, snap.status, snap.message
        )
        self.oracle.robots.pop(msg.robot, None)  # the trial is over: free its state
        self.last_odom.pop(msg.robot, None)
        return [(keys.SNAPSHOT, snap)]

    def forget(self, robot: str) -> list[Out]:
        self.oracle.robots.pop(robot, None)
        self.last_odom.pop(robot, None)
        self.held.pop(robot, None)
        self.trials.forget(robot)
        return []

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
