"""Which cores the mesh's processes run on: a lone robot's lock-step loop on one core.

While at most one robot has a trial in flight, its ticks go round the lock-step loop
(simulator -> perception -> planner, every hop through the router) one process at a time,
so the loop needs one core, and it runs faster on one: each process takes over a core whose
caches the one before it in the loop has just used for the same tick, and a sample handed on
wakes its reader on the core it was sent from. The other processes (the recorder above all,
which hears every sample) run on the remaining cores, out of the loop's way. Once two robots
or more are in flight, every process may run on every core again: the loops of several
robots need all of the machine. ``make bench`` measures both (README, Benchmarks).

The nodes of the loop are those marked ``lockstep: true`` in ``deploy/graph.yaml``, with the
router. :class:`Placement` is the policy (pure; a robot count and a clock in, a mode out);
:func:`set_affinity` applies a mode's cores to every thread of a process (Linux; elsewhere,
or on one core, nothing is placed and every process runs where the kernel puts it).
"""

from __future__ import annotations

import os
from dataclasses import dataclass

ROUTER = "router"
LOOP = "loop"  # the lock-step loop on one core, the rest on the others
SPREAD = "spread"  # every process on every core
LOOP_AFTER_S = 1.0  # at most one robot in flight this long before the loop goes to one core


def usable_cpus() -> tuple[int, ...]:
    """The cores this process may run on (its affinity: a container's or taskset's limits
    included), or () where the platform cannot place threads."""
    if not hasattr(os, "sched_getaffinity") or not os.path.isdir("/proc/self/task"):
        return ()
    return tuple(sorted(os.sched_getaffinity(0)))


@dataclass(frozen=True, kw_only=True)
class Placement:
    """The cores of each process in each mode. ``cpus``: the usable cores; ``loop``: the names
    of the processes of the lock-step loop (the router among them)."""

    cpus: tuple[int, ...]
    loop: frozenset[str]

    @property
    def places(self) -> bool:
        """Whether there is anything to place: two cores or more."""
        return len(self.cpus) >= 2

    def cores(self, name: str, mode: str) -> tuple[int, ...]:
        """The cores of process ``name`` in ``mode``: in LOOP the loop's processes share the
        first core and the others have the rest; in SPREAD every process has every core."""
        if mode != LOOP or not self.places:
            return self.cpus
        return self.cpus[:1] if name in self.loop else self.cpus[1:]

    def mode(self, in_flight: int, mode: str, calm_since: float | None, now: float) -> str:
        """The mode to be in, from the robots with a trial in flight: SPREAD at once when two
        or more are; LOOP when at most one has been for ``LOOP_AFTER_S`` (``calm_since``: when
        that began, or None while two or more are in flight)."""
        if not self.places or in_flight >= 2 or calm_since is None:
            return SPREAD
        if mode == LOOP or now - calm_since >= LOOP_AFTER_S:
            return LOOP
        return SPREAD


def set_affinity(pid: int, cpus: tuple[int, ...]) -> bool:
    """Let every thread of process ``pid`` run on ``cpus`` only (threads it starts later
    inherit it from theirs); False when the process is gone or may not be placed."""
    try:
        tids = os.listdir(f"/proc/{pid}/task")
    except OSError:
        return False
    done = False
    for tid in tids:
        try:
            os.sched_setaffinity(int(tid), cpus)
            done = True
        except (OSError, ValueError):  # a thread that ended meanwhile, or no permission
            continue
    return done
