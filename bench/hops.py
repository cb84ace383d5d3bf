"""Per-tick latency of each hop of the lock-step loop, from the arrival times of samples.

No Zenoh here: :func:`hop_gaps` reads a list of ``(arrival time s, key)`` as a passive
subscriber of ``fetch/**`` saw them. In lock-step one robot's tick *k* is odometry *k* ->
percepts *k* -> a command answering *k* -> odometry *k*+1, so the gap between the arrival
of one stream and of the stream it causes is that hop's latency (the subscriber's own leg
from the router is in both arrivals and cancels out):

- ``cmd_vel->odom``: the simulator (command in, one physics step, odometry out);
- ``odom->percepts``: the perception node;
- ``percepts->cmd_vel``: the planner (with any grounding query it makes to the reasoner).

A gap is counted only between a stream and the one right after it in the loop; a trial's
start or end breaks the chain, so the wait between two trials is no hop.
"""

from __future__ import annotations

import math
import statistics
from dataclasses import dataclass

from shared import keys

LOOP = (keys.CMD_VEL, keys.ODOM, keys.PERCEPTS)  # each caused by the one before it
HOPS = tuple(f"{a}->{b}" for a, b in zip(LOOP, LOOP[1:] + LOOP[:1], strict=True))
BREAKS = (keys.TRIAL_START, keys.TRIAL_END)


def stream_of(key_expr: str, robot: str) -> str | None:
    """The stream of ``fetch/<robot>/<stream>``, or None for another robot's key."""
    prefix = f"{keys.ROOT}/{robot}/"
    return key_expr[len(prefix) :] if key_expr.startswith(prefix) else None


def hop_gaps(arrivals: list[tuple[float, str]], robot: str) -> dict[str, list[float]]:
    """Per hop (``HOPS``), the gaps in seconds between the arrival of a loop stream of
    ``robot`` and of the next one it causes."""
    gaps: dict[str, list[float]] = {h: [] for h in HOPS}
    last: tuple[float, str] | None = None
    for t, key_expr in arrivals:
        stream = stream_of(key_expr, robot)
        if stream in BREAKS:
            last = None
        if stream not in LOOP:
            continue
        if last is not None and LOOP.index(stream) == (LOOP.index(last[1]) + 1) % len(LOOP):
            gaps[f"{last[1]}->{stream}"].append(t - last[0])
        last = (t, stream)
    return gaps


@dataclass(frozen=True, kw_only=True)
class HopFigures:
    """Median and mean gap of each hop (ms) and how many gaps there were; ``tick_ms`` is
    the sum of the medians, one typical turn of the loop (the means add the slow ticks:
    a grounding query, a trial's first percepts)."""

    median_ms: dict[str, float]
    mean_ms: dict[str, float]
    count: dict[str, int]

    @property
    def tick_ms(self) -> float:
        return sum(self.median_ms.values())


def hop_figures(arrivals: list[tuple[float, str]], robot: str) -> HopFigures:
    gaps = hop_gaps(arrivals, robot)
    return HopFigures(
        median_ms={h: statistics.median(g) * 1e3 if g else math.nan for h, g in gaps.items()},
        mean_ms={h: statistics.fmean(g) * 1e3 if g else math.nan for h, g in gaps.items()},
        count={h: len(g) for h, g in gaps.items()},
    )
