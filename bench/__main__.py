"""``python -m bench`` (make bench): speed figures, as ratios taken in one run.

- lock-step speed-up over real time of the Figure 1 fork trial through the real mesh
  (router + six service processes), and of the same trial in one process without Zenoh;
- parse latency per description (median, p99): in process, and through the parser
  service over Zenoh;
- the whole template corpus in verified mode through the mesh (one robot): wall time,
  speed-up over real time, and the ratio against the same trials on the in-memory bus
  (the same nodes in one process), with how many records the two buses agree on;
- time per pair of the histogram of forces at 5 cm per pixel;
- the recorder process under many trials: samples per second, CPU per sample, and its
  memory, threads and file descriptors batch after batch (``bench/bench_recorder.py``).
Benchmarks print figures; they assert nothing. ``--quick`` skips the corpus run.
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
import threading
import time
from pathlib import Path

from bench import bench_force_histogram, bench_recorder
from scenarios.corpus.records import read_jsonl
from services import experiment as _experiment_pkg  # noqa: F401
from services.experiment import __main__ as experiment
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
from shared.schema import Instruction
from shared.world import load_world


def bench_fork_trial(repeat: int) -> None:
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


def _pct(values: list[float], q: float) -> float:
    v = sorted(values)
    return v[min(len(v) - 1, int(round(q * (len(v) - 1))))]


def bench_parse() -> None:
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
            time.sleep(0.3)
            bus = []
            for i, t in enumerate(texts):
                got.clear()
                t0 = time.perf_counter()
                pub.put(
                    encode(Instruction(robot="benchparse", trial=f"p{i}", text=t, scenario="fork"))
                )
                got.wait(5.0)
                bus.append(time.perf_counter() - t0)
            sub.undeclare()
            pub.undeclare()
            session.close()
        finally:
            launcher.stop()
    print(f"parse, {len(texts)} corpus descriptions:")
    print(
        f"  in process        : median {statistics.median(local) * 1e3:6.2f} ms, "
        f"p99 {_pct(local, 0.99) * 1e3:6.2f} ms"
    )
    print(
        f"  parser over Zenoh : median {statistics.median(bus) * 1e3:6.2f} ms, "
        f"p99 {_pct(bus, 0.99) * 1e3:6.2f} ms (instruction -> chunk tree round trip)"
    )


def bench_corpus() -> None:
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp)
        t0 = time.perf_counter()
        experiment.main(
            [
                "--corpus",
                str(CORPUS),
                "--mode",
                "verified",
                "--out",
                str(out / "mesh"),
                "--no-progress",
            ]
        )
        mesh_wall = time.perf_counter() - t0
        t0 = time.perf_counter()
        experiment.main(
            [
                "--corpus",
                str(CORPUS),
                "--mode",
                "verified",
                "--in-process",
                "--out",
                str(out / "local"),
                "--no-progress",
            ]
        )
        local_wall = time.perf_counter() - t0
        recs = read_jsonl(out / "mesh" / "verified" / "trials.jsonl")
        local = {r["id"]: r for r in read_jsonl(out / "local" / "verified" / "trials.jsonl")}
    skip = ("wall_duration_s", "recording", "robot")
    same = sum(
        {k: v for k, v in r.items() if k not in skip}
        == {k: v for k, v in local.get(r["id"], {}).items() if k not in skip}
        for r in recs
    )
    sim = sum(r["sim_duration_s"] for r in recs)
    print(f"corpus, verified mode, {len(recs)} trials, {sim:.0f} s simulated:")
    print(
        f"  through the mesh (1 robot, incl. start/stop): {mesh_wall:6.1f} s wall -> "
        f"{sim / mesh_wall:5.1f}x real time"
    )
    print(
        f"  on the in-memory bus (same nodes, no Zenoh): {local_wall:6.1f} s wall -> "
        f"{sim / local_wall:5.1f}x real time; mesh / in-process {mesh_wall / local_wall:.1f}"
    )
    print(f"  records identical on the two buses          : {same}/{len(recs)}")


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m bench", description=__doc__)
    p.add_argument("--repeat", type=int, default=5)
    p.add_argument("--quick", action="store_true", help="skip the whole-corpus run")
    args = p.parse_args(argv)
    print("== lock-step trial speed ==")
    bench_fork_trial(args.repeat)
    print("\n== parse latency ==")
    bench_parse()
    if not args.quick:
        print("\n== whole corpus through the mesh ==")
        bench_corpus()
    print("\n== histogram of forces, 5 cm per pixel, 200 x 200 raster ==")
    bench_force_histogram.main([])
    print("\n== the recorder under load (30 synthetic trials, 3 batches) ==")
    bench_recorder.main([])
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
