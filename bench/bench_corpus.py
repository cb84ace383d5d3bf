"""The verified corpus through the mesh and in one process: the figures of ``make bench``.

In this order, in one run of the benchmark, so that every ratio is taken under the same
load of the machine:

1. the corpus on the in-memory bus (``run_in_process``: the same nodes, no Zenoh), its wall
   and CPU time the reference of every ratio;
2. one mesh (router + six services, supervised from this process, which is the runner),
   warmed up with a few trials, then three consecutive corpus runs on it: the default
   robots (``--robots auto``), one robot (one trial at a time), the default robots again;
   every process's CPU per trial, the mesh / in-process ratios, records identical, and the
   recorder's memory and threads after each run (the same recorder process throughout);
3. on the same mesh, the first ``scale_trials`` trials with one robot while a passive
   subscriber of ``fetch/**`` notes arrival times: the median latency of each hop of the
   lock-step loop (``bench/hops.py``), records identical all the same; and a plain
   Python -> router -> Python round trip as the floor (``bench/ping.py``);
4. the same first trials with 1, 2, 4, 8 and 16 robots: trials per second and CPU seconds
   per trial of all processes, where the mesh saturates.
"""

from __future__ import annotations

import os
import tempfile
from collections.abc import Callable
from dataclasses import asdict
from pathlib import Path

from bench import figures, hops, ping
from bench.mesh_runs import BenchMesh, bare_router, run_local
from services.experiment.corpus_file import load_corpus
from services.experiment.grounding_eval import CORPUS
from services.experiment.robots import choose_robots
from shared.world import DEFAULT_WORLD
from shared.worlds import Worlds

SCALE_ROBOTS = (1, 2, 4, 8, 16)
SCALE_TRIALS = 48
WARM_UP_TRIALS = 4
SNIFFED_ROBOT = "robot1"


def corpus_figures(
    scale_trials: int = SCALE_TRIALS, limit: int = 0, progress: Callable[[str], None] = print
) -> dict:
    """Every corpus figure (see the module doc) as one dict, on the first ``limit`` trials
    (0: all); ``progress`` hears a line as each run starts."""
    worlds = Worlds(DEFAULT_WORLD, None)
    reqs = load_corpus(CORPUS, "verified", worlds)
    reqs = reqs[:limit] if limit > 0 else reqs
    subset = reqs[:scale_trials]
    choice = choose_robots("auto", len(reqs))
    out: dict = {
        "corpus": str(CORPUS.name),
        "mode": "verified",
        "trials": len(reqs),
        "cpu_count": os.cpu_count(),
        "default_robots": {"count": choice.count, "rule": choice.describe()},
    }
    with tempfile.TemporaryDirectory() as tmp_name:
        tmp = Path(tmp_name)
        progress(f"  in one process: {len(reqs)} trials ...")
        local = run_local(worlds, reqs, tmp)
        out["in_process"] = figures.local_figures(local)
        with BenchMesh(worlds, max(SCALE_ROBOTS[-1], choice.count), tmp) as mesh:
            mesh.run(reqs[:WARM_UP_TRIALS], choice.count, "warm-up")
            plan = [
                (f"default robots ({choice.count}, auto)", choice.count),
                ("one robot at a time", 1),
                (f"default robots again ({choice.count})", choice.count),
            ]
            runs = []
            for label, robots in plan:
                progress(f"  through the mesh, {label}: {len(reqs)} trials ...")
                runs.append(mesh.run(reqs, robots, label, read_recorder=True))
            out["runs"] = [figures.run_figures(r, local) for r in runs]
            out["recorder"] = figures.recorder_figures(runs)
            progress(f"  one robot, {len(subset)} trials, sniffing fetch/** ...")
            sniffed = mesh.run(subset, 1, "one robot, sniffed", sniff=True)
            scale = []
            for robots in SCALE_ROBOTS:
                progress(f"  scale: {len(subset)} trials on {robots} robot(s) ...")
                scale.append(mesh.run(subset, robots, f"{robots} robots"))
        with bare_router() as router:
            floor = ping.round_trips(router)
    hop = hops.hop_figures(sniffed.arrivals, SNIFFED_ROBOT)
    sniffed_fig = figures.run_figures(sniffed, local)
    out["hops"] = {
        "robot": SNIFFED_ROBOT,
        "trials": sniffed.trials,
        "samples_seen": len(sniffed.arrivals),
        "median_ms": hop.median_ms,
        "mean_ms": hop.mean_ms,
        "count": hop.count,
        "tick_ms": hop.tick_ms,
        "identical": sniffed_fig["identical"],
        "wall_s": sniffed.wall_s,
        "floor": {**asdict(floor), "hop_us": floor.hop_us},
    }
    out["scale"] = [figures.run_figures(r, local) for r in scale]
    every = [*out["runs"], sniffed_fig, *out["scale"]]
    out["bars"] = figures.bars(out["runs"][1], out["runs"][0], out["recorder"], every)
    return out
