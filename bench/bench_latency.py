"""The Figure 1 fork trial's lock-step speed, and parse latency, in one process and over Zenoh.

- :func:`bench_fork_trial`: the fork trial through the real mesh (router + six service
  processes) and in one process without Zenoh: lock-step speed-up over real time, time per
  tick, and the mesh / in-process wall ratio (median of ``repeat`` trials);
- :func:`bench_parse`: parse latency per corpus description (median, p99) in process, and
  through the parser service over Zenoh (instruction -> chunk tree round trip).

Each prints its figures and returns them as a dict (``results/bench/bench.json``).
"""

from __future__ import annotations

import statistics
import tempfile
import threading
import time
from pathlib import Path

from scenarios.corpus.records import read_jsonl
from services.experiment.__main__ import DEFAULT_TEXT, free_endpoint
from services.experiment.client import MeshClient
from services.experiment.grounding_eval import CORPUS
from services.experiment.inprocess import run_local
from services.experiment.watch import TrialRequest
from services.mesh.__main__ import wait_alive
from services.mesh.processes import Launcher
from services.parser.chunker import chunk_text
from services.parser.vocabulary import Names
from shared import keys, metrics
from shared.bus import open_client
from shared.codec import encode
from shared.schema import Instruction, Status, TrialEnd
from shared.world import load_world


def bench_fork_trial(repeat: int) -> dict:
    world = load_world()
    local = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        r = run_local(world, "fork", DEFAULT_TEXT)
        local.append((metrics.sim_duration_s(r.odometry), time.perf_counter() - t0))
    with tempfile.TemporaryDirectory() as tmp:
        router = free_endpoint()
        launcher = Launcher(router, run_dir=Path(tmp), recordings=Path(tmp) / "rec")
        launcher.start()
        try:
            wait_alive(router, launcher.expected())
            session = open_client(router=router)
            client = MeshClient(session, "bench", "two_room_home")
            mesh = []
            for i in range(repeat + 1):
                rec = client.run(TrialRequest(id=f"bench-{i}", scenario="fork", text=DEFAULT_TEXT))
                if i:  # the first trial warms the services up
                    mesh.append((rec.sim_duration_s, rec.wall_duration_s, rec.success))
            client.close()
            session.close()
        finally:
            launcher.stop()
    sim = statistics.median(s for s, _, _ in mesh)
    wall = statistics.median(w for _, w, _ in mesh)
    lwall = statistics.median(w for _, w in local)
    ticks = sim / 0.1
    print(f"fork trial (Figure 1), median of {repeat}: {sim:.1f} s simulated")
    print(
        f"  through the mesh : {wall:.3f} s wall  -> lock-step speed-up {sim / wall:6.1f}x "
        f"real time, {wall / ticks * 1e3:.2f} ms per tick "
        f"(success {sum(s for *_, s in mesh)}/{len(mesh)})"
    )
    print(
        f"  in one process   : {lwall:.3f} s wall  -> {sim / lwall:6.1f}x real time; "
        f"mesh / in-process wall ratio {wall / lwall:.1f}"
    )
    return {
        "repeat": repeat,
        "sim_s": sim,
        "mesh_wall_s": wall,
        "mesh_ms_per_tick": wall / ticks * 1e3,
        "in_process_wall_s": lwall,
        "mesh_speed_up": sim / wall,
        "in_process_speed_up": sim / lwall,
        "wall_ratio": wall / lwall,
        "succeeded": sum(s for *_, s in mesh),
    }


def _p99(values: list[float]) -> float:
    return statistics.quantiles(values, n=100)[98]


def bench_parse() -> dict:
    world = load_world()
    names = Names.from_world(world)
    texts = [r["text"] for r in read_jsonl(CORPUS)]
    local = []
    for t in texts:
        t0 = time.perf_counter()
        chunk_text(t, names)
        local.append(time.perf_counter() - t0)
    with tempfile.TemporaryDirectory() as tmp:
        router = free_endpoint()
        launcher = Launcher(router, run_dir=Path(tmp))
        launcher.start(names=["parser"])
        try:
            wait_alive(router, ["parser"])
            session = open_client(router=router)
            got = threading.Event()
            sub = session.declare_subscriber(
                keys.key("benchparse", keys.CHUNKS), lambda _s: got.set()
            )
            pub = session.declare_publisher(keys.key("benchparse", keys.INSTRUCTION))
            # each trial is ended at once, or the parser refuses the next one (robot busy)
            end = session.declare_publisher(keys.key("benchparse", keys.TRIAL_END))
            time.sleep(0.3)
            bus, missed = [], 0
            for i, t in enumerate(texts):
                got.clear()
                t0 = time.perf_counter()
                pub.put(
                    encode(Instruction(robot="benchparse", trial=f"p{i}", text=t, scenario="fork"))
                )
                missed += not got.wait(5.0)
                bus.append(time.perf_counter() - t0)
                end.put(
                    encode(
                        TrialEnd(
                            robot="benchparse",
                            trial=f"p{i}",
                            status=Status.ABORTED,
                            message="parse benchmark: chunks received",
                        )
                    )
                )
            sub.undeclare()
            pub.undeclare()
            end.undeclare()
            session.close()
        finally:
            launcher.stop()
    print(f"parse, {len(texts)} corpus descriptions:")
    print(
        f"  in process        : median {statistics.median(local) * 1e3:6.2f} ms, "
        f"p99 {_p99(local) * 1e3:6.2f} ms"
    )
    print(
        f"  parser over Zenoh : median {statistics.median(bus) * 1e3:6.2f} ms, "
        f"p99 {_p99(bus) * 1e3:6.2f} ms (instruction -> chunk tree round trip)"
        + (f"; {missed} unanswered within 5 s" if missed else "")
    )
    return {
        "descriptions": len(texts),
        "in_process_median_ms": statistics.median(local) * 1e3,
        "in_process_p99_ms": _p99(local) * 1e3,
        "zenoh_median_ms": statistics.median(bus) * 1e3,
        "zenoh_p99_ms": _p99(bus) * 1e3,
        "zenoh_unanswered": missed,
    }
