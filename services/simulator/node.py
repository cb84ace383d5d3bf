"""The simulator node: ``trial/start``, ``cmd_vel``, ``trial/end`` in; ``odom`` (and
``trial/end`` on timeout) out.

The logic is :class:`services.simulator.trials.Simulator`. A trial start naming a home or
scenario the mesh does not have is reported as an error event and starts no trial. In
real-time mode a wall-clock timer ticks every running robot every ``TICK_S``; in lock-step
mode (the default) nothing waits on the wall clock.
"""

from __future__ import annotations

import time

from services.simulator.physics import TICK_S
from services.simulator.trials import Simulator
from shared import keys
from shared.errors import UnknownId, WorldFileError
from shared.node import Node, Out
from shared.schema import TrialEnd, TrialStart, VelocityCommand
from shared.worlds import Worlds


class SimulatorNode(Node):
    id = "simulator"

    def __init__(self, worlds: Worlds, max_sim_s: float = 300.0, realtime: bool = False) -> None:
        super().__init__()
        self.sim = Simulator(worlds, max_sim_s, lockstep=not realtime)
        self.realtime = realtime

    def on_trial_start(self, msg: TrialStart) -> list[Out]:
        try:
            return self.sim.start(msg.robot, msg)
        except (UnknownId, WorldFileError) as exc:
            key = keys.key(msg.robot, keys.TRIAL_START)
            return [self.error(msg.robot, key, "unknown_scenario", str(exc), msg.trial)]

    def on_cmd_vel(self, msg: VelocityCommand) -> list[Out]:
        return self.sim.command(msg.robot, msg, time.monotonic() if self.realtime else 0.0)

    def on_trial_end(self, msg: TrialEnd) -> list[Out]:
        self.sim.end(msg.robot, msg)
        return []

    def timers(self):
        return [(TICK_S, self._tick)] if self.realtime else []

    def _tick(self, now_s: float) -> list[Out]:
        return [pub for _robot, pub in self.sim.tick_all(now_s)]
