"""The supervisor's view of the bus (pure logic, no Zenoh): which trials are in flight, and
their ends when a service dies.

It follows every robot's instruction, trial start, odometry and end. When the supervisor
(:mod:`services.mesh.supervise`) sees a service die, :meth:`SupervisorNode.service_died`
ends every trial in flight ``aborted``, naming the service; a trial that starts while a
service is down is ended the same way at once (it could not have run whole).
"""

from __future__ import annotations

from dataclasses import dataclass

from shared import keys
from shared.node import Node, Out
from shared.schema import Instruction, Odometry, Status, TrialEnd, TrialStart
from shared.trial_guard import TrialGuard


@dataclass
class InFlight:
    trial: str
    stamp_s: float = 0.0
    started: bool = True  # its trial/start was seen (not only its instruction)


class SupervisorNode(Node):
    id = "supervisor"

    def __init__(self) -> None:
        super().__init__()
        self.flights: dict[str, InFlight] = {}  # robot -> its trial in flight
        self.down: dict[str, str] = {}  # service -> why it is down (until it is back)
        self.aborted = 0
        self.guard = TrialGuard()  # trials over (a start after its end is not in flight)
        self.ended_early: dict[str, set[str]] = {}  # aborted before their start was seen

    def on_instruction(self, msg: Instruction) -> list[Out]:
        if not msg.trial:  # the parser names it; its trial/start will tell
            return []
        return self._begin(msg.robot, msg.trial, started=False)

    def on_trial_start(self, msg: TrialStart) -> list[Out]:
        fl = self.flights.get(msg.robot)
        if fl is not None and fl.trial == msg.trial:
            fl.started = True
            return []
        if msg.trial in self.ended_early.get(msg.robot, ()):
            # ended before its start was seen (aborted at its instruction): its end may have
            # reached a node before this start did, so end it again now
            self.ended_early[msg.robot].discard(msg.trial)
            end = TrialEnd(
                robot=msg.robot,
                trial=msg.trial,
                status=Status.ABORTED,
                message="the trial started while a service was down",
            )
            return [(keys.TRIAL_END, end)]
        return self._begin(msg.robot, msg.trial)

    def _begin(self, robot: str, trial: str, started: bool = True) -> list[Out]:
        if self.guard.has_run(robot, trial):
            return []
        self.flights[robot] = InFlight(trial, started=started)
        self.guard.start(robot, trial)
        if self.down:
            what = "; ".join(f"{name} {why}" for name, why in sorted(self.down.items()))
            return self._abort(robot, f"the trial started while a service was down: {what}")
        return []

    def on_odom(self, msg: Odometry) -> list[Out]:
        fl = self.flights.get(msg.robot)
        if fl is not None and fl.trial == msg.trial:
            fl.stamp_s = max(fl.stamp_s, msg.stamp_s)
        return []

    def on_trial_end(self, msg: TrialEnd) -> list[Out]:
        fl = self.flights.get(msg.robot)
        if fl is not None and fl.trial == msg.trial:
            del self.flights[msg.robot]
        self.guard.end(msg.robot, msg.trial)
        return []

    def service_died(self, service: str, detail: str) -> list[Out]:
        """End every trial in flight ``aborted``, naming ``service``; it stays marked down
        until :meth:`service_back`."""
        self.down[service] = detail
        out: list[Out] = []
        for robot in list(self.flights):
            out += self._abort(robot, f"the {service} service died ({detail}) during the trial")
        return out

    def mark_down(self, service: str, detail: str) -> list[Out]:
        """Mark ``service`` down (trials that start now are aborted) without ending the
        trials in flight yet (a router that is down would not carry their ends)."""
        self.down[service] = detail
        return []

    def service_back(self, service: str) -> list[Out]:
        self.down.pop(service, None)
        return []

    def _abort(self, robot: str, message: str) -> list[Out]:
        fl = self.flights.pop(robot)
        self.guard.end(robot, fl.trial)
        if not fl.started:
            early = self.ended_early.setdefault(robot, set())
            if len(early) > 64:
                early.clear()
            early.add(fl.trial)
        self.aborted += 1
        self.log.warning("%s: trial %s aborted: %s", robot, fl.trial, message)
        end = TrialEnd(
            robot=robot, trial=fl.trial, stamp_s=fl.stamp_s, status=Status.ABORTED, message=message
        )
        return [(keys.TRIAL_END, end)]

    def forget(self, robot: str) -> list[Out]:
        self.flights.pop(robot, None)
        self.ended_early.pop(robot, None)
        self.guard.forget(robot)
        return []
