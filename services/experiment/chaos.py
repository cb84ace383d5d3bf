"""``python -m services.experiment.chaos`` (``make chaos``): kill every service in turn, with
``kill -9``, during a corpus run against a supervised mesh (``make up``'s), and count.

It starts the mesh as ``make up`` does (the supervisor process, on its own port and run
folder), runs the first ``--trials`` descriptions of the corpus in verified mode through it
(``python -m services.experiment --router ...``, one retry per aborted trial), and while
they run kills each service once, in the graph file's order, in the middle of a trial
(``--router-too`` also kills the router). It prints how long each service took to hold its
liveliness token again (for the router: until every service holds its token again, all
reconnected), and the run's figures: restarts, aborted, retried, lost (ids not
recorded, or recorded twice) and succeeded. Exit status 0 when every service was back within
``--back-within-s``, no id was lost and every trial succeeded.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import signal
import subprocess
import sys
import threading
import time
from collections import Counter
from pathlib import Path

from services.mesh.processes import REPO, stop_pids
from shared import keys
from shared.bus import open_client
from shared.codec import decode
from shared.errors import DecodeError
from shared.graph import load_graph
from shared.schema import Odometry

CORPUS = REPO / "scenarios" / "corpus" / "fetch_corpus.jsonl"


class Mesh:
    """``python -m services.mesh up`` in a run folder of its own."""

    def __init__(self, port: int, run_dir: Path, robots: str) -> None:
        self.router, self.run_dir = f"tcp/127.0.0.1:{port}", run_dir
        cmd = [sys.executable, "-m", "services.mesh", "up", "--port", str(port)]
        cmd += ["--run-dir", str(run_dir), "--robots", robots]
        done = subprocess.run(cmd, cwd=REPO, capture_output=True, text=True, timeout=120)
        print(done.stdout.strip())
        if done.returncode != 0:
            self.down()
            raise SystemExit(f"the mesh did not come up:\n{done.stdout}{done.stderr}")

    def info(self) -> dict:
        return json.loads((self.run_dir / "mesh.json").read_text())

    def down(self) -> None:
        cmd = [sys.executable, "-m", "services.mesh", "down", "--run-dir", str(self.run_dir)]
        subprocess.run(cmd, cwd=REPO, capture_output=True, timeout=60)


class Killer:
    """Kills each of ``names`` once, spread over the run, in the middle of a trial."""

    def __init__(self, mesh: Mesh, names: list[str], trials: int, out_file: Path) -> None:
        self.mesh, self.names, self.trials, self.out_file = mesh, names, trials, out_file
        self.session = open_client(router=mesh.router)
        self.tick = 0
        self._sub = self.session.declare_subscriber(keys.key(keys.ANY, keys.ODOM), self._on_odom)
        self.back: dict[str, float | None] = {}
        self.stop = threading.Event()

    def _on_odom(self, sample) -> None:
        with contextlib.suppress(DecodeError):
            self.tick = decode(sample.payload.to_bytes(), Odometry, str(sample.key_expr)).tick

    def records(self) -> int:
        if not self.out_file.exists():
            return 0
        return len(self.out_file.read_text().splitlines())

    def alive(self) -> set[str]:
        try:
            replies = self.session.liveliness().get(keys.alive_all(), timeout=1.0)
            return {str(r.ok.key_expr).rsplit("/", 1)[-1] for r in replies if r.ok is not None}
        except Exception:  # noqa: BLE001 - the router itself may be restarting
            return set()

    def run(self) -> None:
        every = self.trials / (len(self.names) + 1)
        for i, name in enumerate(self.names, 1):
            while self.records() < round(i * every) or self.tick < 15:
                if self.stop.wait(0.05):
                    return
            pid = self.mesh.info()["pids"][name]
            at = self.records()
            t0 = time.monotonic()
            os.kill(pid, signal.SIGKILL)
            back = None
            while time.monotonic() - t0 < 30 and not self.stop.is_set():
                info = self.mesh.info()
                alive = self.alive()
                services = {n.id for n in load_graph().launched}
                whole = services <= alive if name == "router" else name in alive
                if info["pids"].get(name) != pid and whole:
                    back = time.monotonic() - t0
                    break
                time.sleep(0.02)
            self.back[name] = back
            shown = f"back in {back:.2f} s" if back is not None else "NOT back within 30 s"
            print(f"killed {name} (pid {pid}) after record {at}: {shown}", flush=True)

    def close(self) -> None:
        self._sub.undeclare()
        self.session.close()


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m services.experiment.chaos", description=__doc__)
    p.add_argument("--trials", type=int, default=40)
    p.add_argument("--port", type=int, default=7450)
    p.add_argument("--out", type=Path, default=Path("results/chaos"))
    p.add_argument("--corpus", type=Path, default=CORPUS)
    p.add_argument("--router-too", action="store_true", help="kill the router as well")
    p.add_argument(
        "--kill", default="", help="kill only these, joined with ',' (services or 'router')"
    )
    p.add_argument("--back-within-s", type=float, default=2.0)
    p.add_argument("--trial-timeout-s", type=float, default=60.0)
    args = p.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    lines = [x for x in args.corpus.read_text().splitlines() if x.strip()][: args.trials]
    corpus = args.out / "corpus.jsonl"
    corpus.write_text("\n".join(lines) + "\n")
    services = [n.id for n in load_graph().launched]
    names = services + (["router"] if args.router_too else [])
    if args.kill:
        names = [n.strip() for n in args.kill.split(",") if n.strip()]
        unknown = sorted(set(names) - set(services) - {"router"})
        if unknown:
            p.error(f"--kill: no such process {unknown} (known: {services + ['router']})")
    mesh = Mesh(args.port, (args.out / "mesh").resolve(), "1")
    out_file = args.out / "verified" / "trials.jsonl"
    out_file.unlink(missing_ok=True)
    killer = Killer(mesh, names, len(lines), out_file)
    thread = threading.Thread(target=killer.run, daemon=True)
    t0 = time.monotonic()
    try:
        thread.start()
        cmd = [sys.executable, "-m", "services.experiment", "--corpus", str(corpus)]
        cmd += ["--mode", "verified", "--router", mesh.router, "--out", str(args.out)]
        cmd += ["--no-progress", "--retries", "1", "--trial-timeout-s", str(args.trial_timeout_s)]
        run = subprocess.run(cmd, cwd=REPO, capture_output=True, text=True, timeout=3600)
        killer.stop.set()
        thread.join(35)
        restarts = mesh.info().get("restarts", {})
    finally:
        killer.stop.set()
        killer.close()
        mesh.down()
    wall = time.monotonic() - t0
    recs = [json.loads(x) for x in out_file.read_text().splitlines()] if out_file.exists() else []
    ids = Counter(r["id"] for r in recs)
    expected = [json.loads(x)["id"] for x in lines]
    lost = [i for i in expected if ids[i] != 1]
    retried = sum(r.get("retried", False) for r in recs)
    aborted = retried + sum(r["status"] == "aborted" for r in recs)
    ok = sum(r["success"] for r in recs)
    slow = [n for n in names if killer.back.get(n) is None or killer.back[n] > args.back_within_s]
    print(run.stdout.strip())
    for r in recs:
        if not r["success"]:
            retried_ = " (retried)" if r.get("retried") else ""
            print(f"  {r['id']}: {r['status']}{retried_}: {r['message']}")
    if run.returncode not in (0, 1):
        print(run.stderr.strip()[-2000:])
    print(
        f"chaos: {len(lines)} trials in {wall:.0f} s; killed {len(killer.back)} of {len(names)} "
        f"({', '.join(names)}); restarts {sum(restarts.values())} {restarts}; "
        f"aborted {aborted}; retried {retried}; lost {len(lost)}{' ' + str(lost) if lost else ''}; "
        f"succeeded {ok}/{len(lines)}; back within {args.back_within_s:g} s: "
        f"{len(names) - len(slow)}/{len(names)}" + (f" (not: {', '.join(slow)})" if slow else "")
    )
    stop_pids({})  # nothing of ours is left running
    return 0 if not lost and not slow and ok == len(lines) else 1


if __name__ == "__main__":
    raise SystemExit(main())
