"""The mesh places its processes on cores by the robots in flight: a real supervised mesh
(router + six services) puts a lone robot's lock-step loop (router, simulator, perception,
planner) on one core and the others on the rest, gives every process every core while two
robots run, and places a restarted process as well. Every thread of a process is checked."""

from __future__ import annotations

import os
import signal
import threading
from pathlib import Path

import pytest

from services.experiment.__main__ import free_endpoint
from services.experiment.corpus_file import load_corpus
from services.experiment.grounding_eval import CORPUS
from services.experiment.trials import run_trials
from services.mesh.__main__ import wait_alive
from services.mesh.placement import usable_cpus
from services.mesh.processes import Launcher
from services.mesh.supervise import Supervisor
from shared.world import DEFAULT_WORLD
from shared.worlds import Worlds
from tests.busutil import wait_for

LOOP = ("router", "simulator", "perception", "planner")
OTHERS = ("parser", "reasoner", "recorder")
CPUS = usable_cpus()

pytestmark = pytest.mark.skipif(len(CPUS) < 2, reason="placing processes needs two cores")


def cores(pid: int) -> set[frozenset[int]]:
    """The affinity of every thread of ``pid`` (one set when they all agree)."""
    out = set()
    for tid in os.listdir(f"/proc/{pid}/task"):
        try:
            out.add(frozenset(os.sched_getaffinity(int(tid))))
        except OSError:
            continue
    return out


def in_loop_mode(launcher: Launcher) -> bool:
    first, rest = frozenset(CPUS[:1]), frozenset(CPUS[1:])
    pids = {n: p.pid for n, p in launcher.procs.items()}
    return all(cores(pids[n]) == {first} for n in LOOP) and all(
        cores(pids[n]) == {rest} for n in OTHERS
    )


@pytest.mark.timeout(300)
def test_a_lone_robots_loop_shares_a_core_and_two_robots_get_every_core(tmp_path: Path):
    worlds = Worlds(DEFAULT_WORLD, None)
    reqs = load_corpus(CORPUS, "verified", worlds)[:4]
    router = free_endpoint()
    launcher = Launcher(router, run_dir=tmp_path / "mesh", recordings=tmp_path / "rec", robots="2")
    launcher.start()
    supervisor = Supervisor(launcher)
    supervisor.start()
    try:
        assert set(launcher.expected()) <= wait_alive(router, launcher.expected())
        assert wait_for(lambda: in_loop_mode(launcher), 20.0), {
            n: cores(p.pid) for n, p in launcher.procs.items()
        }
        # a planner killed and restarted (a new pid) is placed with the loop again
        old = launcher.procs["planner"].pid
        os.kill(old, signal.SIGKILL)
        assert wait_for(lambda: launcher.procs["planner"].pid != old, 30.0)
        assert wait_for(lambda: in_loop_mode(launcher), 20.0)
        assert set(launcher.expected()) <= wait_alive(router, launcher.expected())

        seen: set[frozenset[int]] = set()
        done = threading.Event()

        def watch() -> None:
            while not done.is_set():
                seen.update(cores(launcher.procs["recorder"].pid))
                done.wait(0.02)

        watcher = threading.Thread(target=watch)
        watcher.start()
        try:
            records = run_trials(
                router, worlds.default, reqs, 2, tmp_path / "t.jsonl", 120.0, False, worlds
            )
        finally:
            done.set()
            watcher.join()
        assert len(records) == 4 and all(r["success"] for r in records), records
        assert {r["robot"] for r in records} == {"robot1", "robot2"}
        assert frozenset(CPUS) in seen, seen  # every core while two robots ran
        assert wait_for(lambda: in_loop_mode(launcher), 20.0)  # and the loop again after
    finally:
        supervisor.stop()
        launcher.stop()
