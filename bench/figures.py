"""The corpus figures of ``make bench``, from the runs' raw measurements; no Zenoh here.

A :class:`Run` holds what one run measured (records, wall seconds, CPU seconds per
process). The functions here turn runs into the corpus figures, as plain dicts
(``results/bench/bench.json``): CPU seconds per trial of every process, the mesh /
in-process ratios of wall and CPU time, records identical on the two buses, the recorder's
memory and threads after three runs on one mesh, trials per second as robots are added, and
the mesh's speed targets, each a PASS or FAIL beside its figure (printed, never asserted: timings
on a shared machine are noisy, which is also why every figure is a ratio within one run).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from bench import process_cpu
from services.experiment.parity import identical
from shared.graph import load_graph

# the router, every node the mesh launches (deploy/graph.yaml), and the runner
PROCESSES = ("router", *(n.id for n in load_graph().launched), process_cpu.SELF)
# The mesh's speed targets: what a user of the mesh should pay for its separate processes
WALL_BAR = 1.5  # default robots: mesh wall <= 1.5x in-process
CPU_BAR = 2.5  # default robots: mesh CPU <= 2.5x in-process
ONE_ROBOT_WALL_BAR = 2.0  # one robot, one trial at a time: wall <= 2x in-process
RECORDER_RSS_BAR = 0.10  # recorder memory after the third run within 10% of the first


@dataclass(kw_only=True)
class Run:
    """One run's trials: records, wall seconds, CPU seconds per process (``runner`` is the
    process running the trials), robots in flight, for a mesh run the recorder's memory and
    threads after it, and the sniffed arrivals (time s, key) when it was sniffed."""

    label: str
    robots: int
    records: list[dict]
    wall_s: float
    cpu_s: dict[str, float | None]
    recorder: process_cpu.Status | None = None
    arrivals: list[tuple[float, str]] = field(default_factory=list)

    @property
    def trials(self) -> int:
        return len(self.records)

    @property
    def total_cpu_s(self) -> float:
        return process_cpu.total(self.cpu_s)


def ratio(a: float, b: float) -> float:
    return a / b if b > 0 else math.nan


def run_figures(run: Run, local: Run) -> dict:
    """One mesh run: wall, trials per second, CPU per process and per trial, its ratios to
    the in-process run and how many records are identical to it."""
    n = max(run.trials, 1)
    local_n = max(local.trials, 1)
    out = {
        "label": run.label,
        "robots": run.robots,
        "trials": run.trials,
        "succeeded": sum(bool(r["success"]) for r in run.records),
        "wall_s": run.wall_s,
        "trials_per_s": ratio(run.trials, run.wall_s),
        "cpu_s": dict(run.cpu_s),
        "cpu_s_per_trial": {name: (None if v is None else v / n) for name, v in run.cpu_s.items()},
        "total_cpu_s": run.total_cpu_s,
        "total_cpu_s_per_trial": run.total_cpu_s / n,
        "cores_busy": ratio(run.total_cpu_s, run.wall_s),
        # per trial, so that a subset of the corpus compares with the whole in-process run
        "wall_ratio": ratio(run.wall_s / n, local.wall_s / local_n),
        "cpu_ratio": ratio(run.total_cpu_s / n, local.total_cpu_s / local_n),
        "identical": identical(run.records, local.records),
    }
    if run.recorder is not None:
        out["recorder"] = {"rss_mb": run.recorder.rss_mb, "threads": run.recorder.threads}
    return out


def local_figures(local: Run) -> dict:
    n = max(local.trials, 1)
    return {
        "trials": local.trials,
        "succeeded": sum(bool(r["success"]) for r in local.records),
        "wall_s": local.wall_s,
        "trials_per_s": ratio(local.trials, local.wall_s),
        "cpu_s": local.total_cpu_s,
        "cpu_s_per_trial": local.total_cpu_s / n,
    }


def recorder_figures(runs: list[Run]) -> dict:
    """The recorder after each run (one recorder process), and after-last / after-first."""
    after = [r.recorder for r in runs if r.recorder is not None]
    if len(after) < 2:
        return {"after": [], "rss_ratio": math.nan, "threads_constant": False}
    return {
        "after": [{"rss_mb": s.rss_mb, "threads": s.threads} for s in after],
        "rss_ratio": ratio(after[-1].rss_mb, after[0].rss_mb),
        "threads_constant": len({s.threads for s in after}) == 1,
    }


def bar(name: str, value: float | bool, passed: bool, shown: str) -> dict:
    return {"bar": name, "value": value, "pass": bool(passed), "shown": shown}


def bars(one: dict, default: dict, recorder: dict, every_run: list[dict]) -> list[dict]:
    """The speed targets over the figures of the one-robot run, the default robots
    run, the recorder and every mesh run (records identical)."""
    rss = recorder["rss_ratio"]
    threads = [a["threads"] for a in recorder["after"]]
    same = sum(r["identical"] for r in every_run)
    trials = sum(r["trials"] for r in every_run)
    return [
        bar(
            f"default robots ({default['robots']}): wall <= {WALL_BAR}x in-process",
            default["wall_ratio"],
            default["wall_ratio"] <= WALL_BAR,
            f"{default['wall_ratio']:.2f}x",
        ),
        bar(
            f"default robots ({default['robots']}): CPU <= {CPU_BAR}x in-process",
            default["cpu_ratio"],
            default["cpu_ratio"] <= CPU_BAR,
            f"{default['cpu_ratio']:.2f}x",
        ),
        bar(
            f"one robot, one trial at a time: wall <= {ONE_ROBOT_WALL_BAR}x in-process",
            one["wall_ratio"],
            one["wall_ratio"] <= ONE_ROBOT_WALL_BAR,
            f"{one['wall_ratio']:.2f}x",
        ),
        bar(
            f"recorder memory after three runs within {RECORDER_RSS_BAR:.0%} of after the first",
            rss,
            abs(rss - 1.0) <= RECORDER_RSS_BAR,
            f"{rss:.3f}",
        ),
        bar(
            "recorder thread count constant",
            recorder["threads_constant"],
            recorder["threads_constant"],
            " -> ".join(str(t) for t in threads) or "(not read)",
        ),
        bar(
            "every record identical on the two buses",
            same,
            same == trials and trials > 0,
            f"{same}/{trials} over {len(every_run)} mesh runs",
        ),
    ]
