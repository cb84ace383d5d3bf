"""How many robots a run puts in flight: ``--robots N``, or ``--robots auto`` (the default).

No Zenoh here. Each robot runs its trials one at a time in lock-step (tick *k*'s odometry,
percepts and command before tick *k*+1), so a trial's records do not depend on how many
robots run beside it; only the wall time does. One robot keeps about one core busy (the
services answer each other in turn); more robots in flight fill the idle gaps of the loop
until the machine's cores are busy. ``auto`` is ``ROBOTS_PER_CPU`` robots per CPU
(``os.cpu_count()``), never more robots than trials, never fewer than one: on a 2-core
machine, 8 robots. ``make bench``'s scale table (48 trials) measured there 2.04, 2.44,
2.83, 3.13 and 3.24 trials per second with 1, 2, 4, 8 and 16 robots, at 0.56 to 0.46 CPU
seconds per trial: past two robots per core the gain is small, and more robots only hold
more state (docs in the README's "Running your own descriptions").

A run on a mesh that is already up (``--router``) cannot know which robots that mesh serves
(``make up ROBOTS=...``), so there ``auto`` means one robot: name more with ``--robots N``.
"""

from __future__ import annotations

import os
from dataclasses import dataclass

AUTO = "auto"
ROBOTS_PER_CPU = 4


def auto_robots(cpus: int | None, trials: int) -> int:
    """``ROBOTS_PER_CPU`` robots per CPU (one CPU when unknown), at most ``trials``, at least
    one."""
    return max(1, min(trials, ROBOTS_PER_CPU * max(1, cpus or 1)))


def parse_robots(spec: str) -> int | None:
    """The robot count of ``--robots``: a whole number of at least one, or None for
    ``auto``; ValueError for anything else."""
    text = str(spec).strip().lower()
    if text == AUTO:
        return None
    if not text.isdigit() or int(text) < 1:
        raise ValueError(f"--robots must be 'auto' or a whole number of at least 1, got {spec!r}")
    return int(text)


@dataclass(frozen=True, kw_only=True)
class RobotChoice:
    """How many robots run at once, and whether ``auto`` chose it (and from how many CPUs)."""

    count: int
    auto: bool
    cpus: int | None = None

    def describe(self) -> str:
        """'8 robots at once (chosen automatically: 4 per CPU, 2 CPUs)', or '1 robot'."""
        what = f"{self.count} robot{'s at once' if self.count > 1 else ''}"
        if not self.auto:
            return what
        if self.cpus is None:  # a mesh already up: auto keeps to one robot
            return f"{what} (chosen automatically: on a mesh already up, robot1 alone)"
        rule = f"{ROBOTS_PER_CPU} per CPU, {self.cpus} CPU{'s' if self.cpus != 1 else ''}"
        return f"{what} (chosen automatically: {rule}, at most one per trial)"


def choose_robots(spec: str, trials: int, running_mesh: bool = False) -> RobotChoice:
    """The robots of ``--robots spec`` for a run of ``trials`` trials (see the module doc);
    ValueError for a bad ``spec``."""
    count = parse_robots(spec)
    if count is not None:
        return RobotChoice(count=count, auto=False)
    if running_mesh:
        return RobotChoice(count=1, auto=True)
    cpus = os.cpu_count()
    return RobotChoice(count=auto_robots(cpus, trials), auto=True, cpus=cpus)
