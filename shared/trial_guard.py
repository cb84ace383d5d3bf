"""Which trial each robot runs, as one node sees it: the check that a message belongs to the
running trial (pure logic, no bus).

A robot runs one trial at a time. A ``trial/start`` (or an instruction, at the parser) for a
robot that is running another trial is refused (the robot is busy), as is a start of a trial
that has already run (a replayed start); a message naming a trial other than the running one
is not that trial's. The parser, simulator, perception and planner each keep one guard.
"""

from __future__ import annotations

from collections import OrderedDict
from dataclasses import dataclass

FINISHED_KEPT = 1024  # trial ids remembered as run (a replayed start of one is refused)


@dataclass
class Running:
    trial: str
    ended: bool = False


class TrialGuard:
    def __init__(self) -> None:
        self.robots: dict[str, Running] = {}
        self.finished: OrderedDict[tuple[str, str], None] = OrderedDict()  # (robot, trial)

    def has_run(self, robot: str, trial: str) -> bool:
        return (robot, trial) in self.finished

    def refusal(self, robot: str, trial: str) -> str:
        """Why a start of ``trial`` for ``robot`` is refused now ('' when it is not)."""
        if trial and self.has_run(robot, trial):
            return f"trial {trial!r} has already run (a start replayed?)"
        run = self.robots.get(robot)
        if run is not None and not run.ended:
            if run.trial == trial:
                return f"trial {trial!r} of {robot} is already running"
            return f"{robot} is busy with trial {run.trial!r}; send it again when that ends"
        return ""

    def start(self, robot: str, trial: str) -> None:
        self.robots[robot] = Running(trial)

    def running(self, robot: str, trial: str) -> bool:
        """Whether ``trial`` is the robot's running trial (started, not ended)."""
        run = self.robots.get(robot)
        return run is not None and not run.ended and run.trial == trial

    def current(self, robot: str) -> str:
        run = self.robots.get(robot)
        return run.trial if run is not None else ""

    def end(self, robot: str, trial: str) -> bool:
        """End ``trial`` if it is the robot's running one; whether it was (an end naming
        any other trial changes nothing: trial ids that are not the running one's are not
        believed, so a forged end cannot bar a trial that has not started)."""
        if not self.running(robot, trial):
            return False
        self.robots[robot].ended = True
        self._finish(robot, trial)
        return True

    def _finish(self, robot: str, trial: str) -> None:
        if not trial:
            return
        self.finished[(robot, trial)] = None
        while len(self.finished) > FINISHED_KEPT:
            self.finished.popitem(last=False)

    def forget(self, robot: str) -> None:
        """Drop the robot (its trial counts as over; its id stays remembered as run)."""
        run = self.robots.pop(robot, None)
        if run is not None:
            self._finish(robot, run.trial)
