"""The simulator node: ``trial/start``, ``cmd_vel``, ``trial/end`` in; ``odom`` (and
``trial/end`` on timeout) out.

The logic is :class:`services.simulator.trials.Simulator`. A trial start naming a home or
scenario the mesh does not have is reported as an error event and starts no trial. In
real-time mode a wall-clock timer ticks every running robot every ``TICK_S``; in lock-step
mode (the default) nothing waits on the wall clock.

A start for a robot that runs another trial, or of a trial that has already run, is refused
(an error event; the running trial goes on); an end naming another trial, or stamped later
than the trial has run, is ignored. A robot's body is freed after the idle time.
"""

from __future__ import annotations

import time

from services.simulator.physics import TICK_S
from services.simulator.trials import Simulator
from shared import keys
from shared.errors import UnknownId, WorldFileError
from shared.node import Node, Out
from shared.schema import TrialEnd, TrialStart, VelocityCommand
from shared.trial_guard import TrialGuard
from shared.worlds import Worlds

STAMP_SLACK_S = 0.2  # an end may be stamped this much after the trial's last tick


class SimulatorNode(Node):
    id = "simulator"

    def __init__(self, worlds: Worlds, max_sim_s: float = 300.0, realtime: bool = False) -> None:
        super().__init__()
        self.sim = Simulator(worlds, max_sim_s, lockstep=not realtime)
        self.realtime = realtime
        self.trials = TrialGuard()

    def on_trial_start(self, msg: TrialStart) -> list[Out]:
        key = keys.key(msg.robot, keys.TRIAL_START)
        busy = self.trials.refusal(msg.robot, msg.trial)
        if busy:
            return [self.error(msg.robot, key, "busy", busy, msg.trial)]
        try:
            out = self.sim.start(msg.robot, msg)
        except (UnknownId, WorldFileError) as exc:
            return [self.error(msg.robot, key, "unknown_scenario", str(exc), msg.trial)]
        self.trials.start(msg.robot, msg.trial)
        return out

    def on_cmd_vel(self, msg: VelocityCommand) -> list[Out]:
        out = self.sim.command(msg.robot, msg, time.monotonic() if self.realtime else 0.0)
        self._ended(out)
        return out

    def _ended(self, out: list[Out]) -> None:
        for stream, m in out:
            if stream == keys.TRIAL_END:
                self.trials.end(m.robot, m.trial)

    def on_trial_end(self, msg: TrialEnd) -> list[Out]:
        state = self.sim.robots.get(msg.robot)
        running = state is not None and state.trial == msg.trial and state.running
        if running and msg.stamp_s > self.sim.stamp(state.tick) + STAMP_SLACK_S:
            key = keys.key(msg.robot, keys.TRIAL_END)
            why = (
                f"stamped {msg.stamp_s:g} s, but trial {msg.trial!r} has run "
                f"{self.sim.stamp(state.tick):g} s"
            )
            return [self.error(msg.robot, key, "out_of_bounds", why, msg.trial)]
        self.sim.end(msg.robot, msg)
        self.trials.end(msg.robot, msg.trial)
        return []

    def forget(self, robot: str) -> list[Out]:
        state = self.sim.robots.get(robot)
        if state is not None and state.running and self.realtime:
            self.heard(robot)  # still ticking on the wall clock: not idle
            return []
        self.sim.robots.pop(robot, None)
        self.trials.forget(robot)
        return []

    def timers(self):
        return [(TICK_S, self._tick)] if self.realtime else []

    def _tick(self, now_s: float) -> list[Out]:
        out = [pub for _robot, pub in self.sim.tick_all(now_s)]
        self._ended(out)
        return out
