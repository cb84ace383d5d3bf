"""Corpus runs to measure: in one process, and through one mesh that stays up between runs.

The wiring of ``make bench``'s corpus figures (the figures themselves are made in
``bench/figures.py``). :func:`run_local` runs trials on the in-memory bus
(``run_in_process``: the same nodes, no Zenoh) and takes this process's CPU.
:class:`BenchMesh` starts the router and the six services with the launcher and supervises
them from this process, as ``python -m services.experiment`` does, so this process is the
runner (its supervisor thread included); :meth:`BenchMesh.run` runs trials on it with
``run_trials`` and takes every process's CPU over the run (``bench/process_cpu.py``), and
the recorder's memory and threads after it. With ``sniff=True`` a passive subscriber of
``fetch/**`` in this process notes the arrival time of every sample (``bench/hops.py``).
"""

from __future__ import annotations

import contextlib
import dataclasses
import tempfile
import time
from collections.abc import Iterator
from pathlib import Path

import zenoh

from bench import process_cpu
from bench.figures import Run
from services.experiment.__main__ import free_endpoint
from services.experiment.trials import run_in_process, run_trials
from services.experiment.watch import TrialRequest
from services.mesh.__main__ import wait_alive
from services.mesh.processes import Launcher
from services.mesh.supervise import Supervisor
from shared import keys
from shared.bus import open_client
from shared.worlds import Worlds

# After a run the recorder's memory and threads are read once its thread count has held
# for STEADY_S (Zenoh's runtime ends an idle worker thread a second or two after a burst),
# at most SETTLE_MAX_S after the run.
STEADY_S = 2.0
SETTLE_MAX_S = 10.0
POLL_S = 0.25
STANDBY_WAIT_S = 60.0
TRIAL_TIMEOUT_S = 120.0


def with_trial_ids(reqs: list[TrialRequest], tag: str) -> list[TrialRequest]:
    """Copies of ``reqs`` with bus trial ids of their own (a mesh refuses a trial id that has
    run already)."""
    return [dataclasses.replace(r, trial=f"{r.id}-{tag}-{i}") for i, r in enumerate(reqs)]


def run_local(worlds: Worlds, reqs: list[TrialRequest], out: Path) -> Run:
    """``reqs`` on the in-memory bus in this process."""
    before, t0 = process_cpu.self_cpu_s(), time.perf_counter()
    records = run_in_process(worlds, with_trial_ids(reqs, "local"), out / "local.jsonl")
    wall = time.perf_counter() - t0
    cpu = {process_cpu.SELF: process_cpu.self_cpu_s() - before}
    return Run(label="in-process", robots=1, records=records, wall_s=wall, cpu_s=cpu)


class Sniffer:
    """A passive subscriber of ``fetch/**``: (arrival time s, key) of every sample."""

    def __init__(self, session: zenoh.Session) -> None:
        self.arrivals: list[tuple[float, str]] = []
        self._sub = session.declare_subscriber(
            keys.everything(), zenoh.handlers.Callback(self._on, indirect=False)
        )

    def _on(self, sample: zenoh.Sample) -> None:
        self.arrivals.append((time.perf_counter(), str(sample.key_expr)))

    def close(self) -> None:
        self._sub.undeclare()


class BenchMesh:
    """Router + six services serving robot1..robot``robots``, supervised from here."""

    def __init__(self, worlds: Worlds, robots: int, tmp: Path) -> None:
        self.worlds, self.tmp = worlds, tmp
        self.router = free_endpoint()
        self.launcher = Launcher(
            self.router,
            run_dir=tmp / "mesh",
            recordings=tmp / "recordings",
            world=worlds.paths[worlds.default],
            robots=str(robots),
        )
        self.supervisor: Supervisor | None = None
        self._runs = 0

    def __enter__(self) -> BenchMesh:
        self.launcher.start()
        self.supervisor = Supervisor(self.launcher)
        self.supervisor.start()
        expected = self.launcher.expected()
        alive = wait_alive(self.router, expected)
        if not set(expected) <= alive:
            self.__exit__()
            raise RuntimeError(f"services did not come up: {sorted(set(expected) - alive)}")
        self._wait_for_standbys()
        return self

    def _wait_for_standbys(self) -> None:
        """Wait until the supervisor's standby processes (started some seconds after the
        mesh) have done their imports and sit idle, so that their start-up is in no run."""
        deadline = time.monotonic() + STANDBY_WAIT_S
        names = set(self.launcher.expected())
        while set(self.launcher.standby) < names and time.monotonic() < deadline:
            time.sleep(POLL_S)
        last = -1.0
        while time.monotonic() < deadline:
            spare = [process_cpu.cpu_s(p.pid) for p in list(self.launcher.standby.values())]
            now = sum(c for c in spare if c is not None)
            if now - last < 0.02:
                return
            last = now
            time.sleep(4 * POLL_S)

    def __exit__(self, *_exc: object) -> None:
        if self.supervisor is not None:
            self.supervisor.stop()
            self.supervisor = None
        self.launcher.stop()

    def pids(self) -> dict[str, int]:
        return {name: p.pid for name, p in self.launcher.procs.items()}

    def recorder(self) -> process_cpu.Status | None:
        """The recorder's memory and threads, once its thread count is steady."""
        proc = self.launcher.procs.get("recorder")
        if proc is None:
            return None
        deadline = time.monotonic() + SETTLE_MAX_S
        last = process_cpu.status(proc.pid)
        since = time.monotonic()
        while last is not None and time.monotonic() < deadline:
            time.sleep(POLL_S)
            now = process_cpu.status(proc.pid)
            if now is None or now.threads != last.threads:
                since = time.monotonic()
            last = now
            if time.monotonic() - since >= STEADY_S:
                break
        return last

    def run(
        self,
        reqs: list[TrialRequest],
        robots: int,
        label: str,
        sniff: bool = False,
        read_recorder: bool = False,
    ) -> Run:
        """``reqs`` on ``robots`` robots at once, every process's CPU over the run; with
        ``read_recorder`` the recorder's memory and threads after it."""
        self._runs += 1
        reqs = with_trial_ids(reqs, f"m{self._runs}")
        out = self.tmp / f"run{self._runs}.jsonl"
        session = open_client(router=self.router) if sniff else None
        sniffer = Sniffer(session) if session is not None else None
        try:
            if sniffer is not None:
                time.sleep(0.3)  # the router knows the subscriber before the first sample
            meter = process_cpu.CpuMeter(self.pids())
            meter.start()
            t0 = time.perf_counter()
            records = run_trials(
                self.router,
                self.worlds.default,
                reqs,
                robots,
                out,
                TRIAL_TIMEOUT_S,
                progress=False,
                worlds=self.worlds,
            )
            wall = time.perf_counter() - t0
            cpu = meter.stop()
        finally:
            if sniffer is not None:
                sniffer.close()
            if session is not None:
                session.close()
        return Run(
            label=label,
            robots=robots,
            records=records,
            wall_s=wall,
            cpu_s=cpu,
            recorder=self.recorder() if read_recorder else None,
            arrivals=sniffer.arrivals if sniffer is not None else [],
        )


@contextlib.contextmanager
def bare_router(router: str | None = None) -> Iterator[str]:
    """A router of our own on a free loopback port (or ``router``, already up), no services."""
    if router is not None:
        yield router
        return
    with tempfile.TemporaryDirectory() as tmp:
        endpoint = free_endpoint()
        launcher = Launcher(endpoint, run_dir=Path(tmp))
        launcher.start(names=[])
        try:
            wait_alive(endpoint, [], timeout_s=5.0)
            time.sleep(0.2)
            yield endpoint
        finally:
            launcher.stop()
