"""The supervisor's view of the bus (pure logic, no Zenoh): which trials are in flight, and
their ends when a service dies.

It follows every robot's instruction, trial start and end, not its ticks (one odometry
sample per tick would cost the mesh more than a rare end could use). When the supervisor
(:mod:`services.mesh.supervise`) sees a service die, :meth:`SupervisorNode.service_died`
ends every trial in flight ``aborted``, naming the service; a trial that starts while a
service is down is ended the same way at once (it could not have run whole). Such an end
carries no stamp (0 s): the runner's record takes the trial's time from its odometry.
"""

from __future__ import annotations

from collections import OrderedDict
from dataclasses import dataclass

from shared import keys
from shared.node import Node, Out
from shared.schema import Instruction, Status, TrialEnd, TrialStart

MAX_FLIGHTS = 4  # trials followed per robot
MAX_OVER = 4096  # trials remembered as over


@dataclass
class InFlight:
    trial: str
    started: bool = True  # its trial/start was seen (not only its instruction)


class SupervisorNode(Node):
    id = "supervisor"

    def __init__(self) -> None:
        super().__init__()
        # robot -> its trials in flight, oldest first (a refused second instruction too)
        self.flights: dict[str, OrderedDict[str, InFlight]] = {}
        self.down: dict[str, str] = {}  # service -> why it is down (until it is back)
        self.aborted = 0
        self.over: OrderedDict[tuple[str, str], bool] = OrderedDict()  # -> ended before start

    def on_instruction(self, msg: Instruction) -> list[Out]:
        if not msg.trial:  # the parser names it; its trial/start will tell
            return []
        return self._begin(msg.robot, msg.trial, started=False)

    def on_trial_start(self, msg: TrialStart) -> list[Out]:
        fl = self.flights.get(msg.robot, {}).get(msg.trial)
        if fl is not None:
            fl.started = True
            return []
        if self.over.get((msg.robot, msg.trial)):
            # aborted at its instruction, before its start: that end may have reached a
            # node before this start did, so end it again now
            self.over[(msg.robot, msg.trial)] = False
            end = TrialEnd(
                robot=msg.robot,
                trial=msg.trial,
                status=Status.ABORTED,
                message="the trial started while a service was down",
            )
            return [(keys.TRIAL_END, end)]
        return self._begin(msg.robot, msg.trial)

    def _begin(self, robot: str, trial: str, started: bool = True) -> list[Out]:
        if (robot, trial) in self.over:
            return []
        flights = self.flights.setdefault(robot, OrderedDict())
        flights[trial] = InFlight(trial, started=started)
        while len(flights) > MAX_FLIGHTS:
            flights.popitem(last=False)
        if self.down:
            what = "; ".join(f"{name} {why}" for name, why in sorted(self.down.items()))
            return self._abort(robot, trial, f"the trial started while a service was down: {what}")
        return []

    def on_trial_end(self, msg: TrialEnd) -> list[Out]:
        if self.flights.get(msg.robot, {}).pop(msg.trial, None) is not None:
            self._over(msg.robot, msg.trial, False)
        return []

    def robots_in_flight(self) -> int:
        """How many robots have a trial in flight (read from another thread: a copy)."""
        return sum(1 for flights in list(self.flights.values()) if flights)

    def service_died(self, service: str, detail: str) -> list[Out]:
        """End every trial in flight ``aborted``, naming ``service``; it stays marked down
        until :meth:`service_back`."""
        self.down[service] = detail
        why = f"the {service} service died ({detail}) during the trial"
        return [
            out
            for robot, flights in self.flights.items()
            for trial in list(flights)
            for out in self._abort(robot, trial, why)
        ]

    def mark_down(self, service: str, detail: str) -> list[Out]:
        """Mark ``service`` down (trials that start now are aborted) without ending the
        trials in flight yet (a router that is down would not carry their ends)."""
        self.down[service] = detail
        return []

    def service_back(self, service: str) -> list[Out]:
        self.down.pop(service, None)
        return []

    def _over(self, robot: str, trial: str, before_start: bool) -> None:
        self.over[(robot, trial)] = before_start
        while len(self.over) > MAX_OVER:
            self.over.popitem(last=False)

    def _abort(self, robot: str, trial: str, message: str) -> list[Out]:
        fl = self.flights[robot].pop(trial)
        self._over(robot, trial, not fl.started)
        self.aborted += 1
        self.log.warning("%s: trial %s aborted: %s", robot, trial, message)
        end = TrialEnd(robot=robot, trial=trial, status=Status.ABORTED, message=message)
        return [(keys.TRIAL_END, end)]

    def forget(self, robot: str) -> list[Out]:
        self.flights.pop(robot, None)
        return []
