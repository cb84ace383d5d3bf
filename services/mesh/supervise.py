"""Supervision of the mesh's processes: restart what dies, end its trials ``aborted``.

:class:`Supervisor` watches the processes a :class:`~services.mesh.processes.Launcher`
started, by exit code (polled every ``POLL_S``) and by liveliness token (a service whose
process runs but whose token stays gone for ``LIVELINESS_GRACE_S`` while the router is up is
killed, then restarted like any other). A process that dies is replaced at once by its
standby (a process of the same service started ahead of need, its imports done and its node
built, waiting for a word on stdin: see ``shared.runtime.ENV_STANDBY``), or started cold; one
that keeps dying soon after its start (a crash loop) waits ``BACKOFF_S`` doubled on each
further quick death, up to ``BACKOFF_MAX_S``. Through a :class:`SupervisorNode` on the bus it
ends every trial in flight ``aborted``, naming the service that died (after a router restart,
once the services are back, so that the end reaches them). It also places the processes on
cores by the robots in flight (:mod:`services.mesh.placement`): a lone robot's lock-step loop
on one core, the rest on the others; every process on every core once two robots run.

The mesh's own supervisor, not a general one (supervisord, circus): see docs/faults.md.
"""

from __future__ import annotations

import logging
import threading
import time
from dataclasses import dataclass, field

import zenoh

from services.mesh.placement import LOOP, ROUTER, SPREAD, Placement, set_affinity, usable_cpus
from services.mesh.processes import Launcher
from services.mesh.supervisor_node import SupervisorNode
from shared import keys
from shared.runtime import Runtime

POLL_S = 0.1
QUICK_DEATH_S = 10.0  # a death this soon after a start counts towards a crash loop
BACKOFF_S = 0.5
BACKOFF_MAX_S = 30.0
LIVELINESS_GRACE_S = 5.0
RECONNECT_WAIT_S = 15.0
STANDBY_AFTER_S = 5.0  # standbys are started this long after the mesh, not with it

log = logging.getLogger("fetch.supervisor")


def restart_delay(quick_deaths: int) -> float:
    """Seconds before a restart: none after a first quick death (or one long after its start),
    then ``BACKOFF_S`` doubled on each further quick death, at most ``BACKOFF_MAX_S``."""
    if quick_deaths <= 1:
        return 0.0
    return min(BACKOFF_S * 2 ** (quick_deaths - 2), BACKOFF_MAX_S)


@dataclass
class Watched:
    name: str
    started: float = 0.0
    quick_deaths: int = 0
    restart_at: float | None = None  # a restart waiting for its back-off
    token_missing_since: float | None = None
    restarts: int = 0
    exits: list[int] = field(default_factory=list)


class Supervisor:
    """Keeps a launched mesh alive; ``start()`` runs its watch in a thread."""

    def __init__(self, launcher: Launcher) -> None:
        self.launcher = launcher
        self.node = SupervisorNode()
        self.runtime = Runtime(
            [self.node], launcher.values["router"], name="supervisor", robots=launcher.robots
        )
        now = time.monotonic()
        self.watched = {n: Watched(n, started=now) for n in launcher.procs}
        self._stop = threading.Event()
        self._threads: list[threading.Thread] = []
        self._lock = threading.Lock()
        self._tokens = None  # the liveliness subscriber (_follow_tokens)
        self.placement = Placement(cpus=usable_cpus(), loop=launcher.lockstep | {ROUTER})
        self.mode = SPREAD  # the placement mode in force (what was applied)
        self._calm_since: float | None = time.monotonic()  # at most one robot in flight since
        self._placed: dict[str, tuple[int, str]] = {}  # process -> (pid, mode) applied

    def _services(self) -> list[str]:
        """The services this supervisor started (a subset, with ``up --only``)."""
        return [n for n in self.launcher.expected() if n in self.watched]

    # --- figures ---------------------------------------------------------------------------
    def restarts(self) -> dict[str, int]:
        with self._lock:
            return {n: w.restarts for n, w in self.watched.items()}

    @property
    def aborted(self) -> int:
        return self.node.aborted

    # --- running ---------------------------------------------------------------------------
    def start(self) -> None:
        for target in (self.runtime.run, self._watch, self._follow_tokens):
            t = threading.Thread(target=target, daemon=True, name=f"supervisor-{target.__name__}")
            t.start()
            self._threads.append(t)

    def stop(self) -> None:
        self._stop.set()
        for t in self._threads[2:]:
            t.join(5.0)
        if self._tokens is not None:
            self._tokens.undeclare()
            self._tokens = None
        self.runtime.stop()
        for t in self._threads:
            t.join(10.0)

    def run_forever(self) -> None:
        """Supervise until ``stop()`` (the mesh's ``supervise`` command, in its main thread)."""
        self.start()
        while not self._stop.wait(0.5):
            pass

    def _watch(self) -> None:
        spares_at = time.monotonic() + STANDBY_AFTER_S
        while not self._stop.wait(POLL_S):
            now = time.monotonic()
            if now >= spares_at:  # keep one standby per service, once the mesh is up
                spares_at = now + 1.0
                for name in self._services():
                    if self.watched[name].restart_at is None:
                        self.launcher.start_standby(name)
            for name, code in self.launcher.dead().items():
                w = self.watched[name]
                if w.restart_at is None:
                    self._died(w, code, now)
            for w in self.watched.values():
                if w.restart_at is not None and now >= w.restart_at:
                    self._restart(w)
            self._check_tokens(now)
            if self.launcher.placement and self.placement.places:
                self._place(now)

    # --- placement ---------------------------------------------------------------------------
    def _place(self, now: float) -> None:
        """Keep every process on the cores of the mode the robots in flight call for (a
        restarted process, with its new pid, is placed too)."""
        in_flight = self.node.robots_in_flight()
        if in_flight >= 2:
            self._calm_since = None
        elif self._calm_since is None:
            self._calm_since = now
        mode = self.placement.mode(in_flight, self.mode, self._calm_since, now)
        if mode != self.mode:
            self.mode = mode
            if mode == LOOP:
                loop = sorted(n for n in self.launcher.procs if n in self.placement.loop)
                cpus = self.placement.cpus
                log.info(
                    "at most one robot in flight: %s on core %d, the others on %s",
                    ", ".join(loop),
                    cpus[0],
                    ",".join(map(str, cpus[1:])),
                )
            else:
                log.info("%d robots in flight: every process on every core", in_flight)
        for name, proc in list(self.launcher.procs.items()):
            if self._placed.get(name) == (proc.pid, mode) or proc.poll() is not None:
                continue
            if set_affinity(proc.pid, self.placement.cores(name, mode)):
                self._placed[name] = (proc.pid, mode)

    def _died(self, w: Watched, code: int, now: float) -> None:
        quick = now - w.started < QUICK_DEATH_S
        w.quick_deaths = w.quick_deaths + 1 if quick else 0
        delay = restart_delay(w.quick_deaths)
        w.restart_at = now + delay
        w.exits.append(code)
        how = f"killed by signal {-code}" if code < 0 else f"exit code {code}"
        log.warning(
            "%s died (%s)%s",
            w.name,
            how,
            f"; crash loop: restart in {delay:g} s" if delay else "; restarting",
        )
        if w.name == "router":
            threading.Thread(target=self._abort_after_router, args=(how,), daemon=True).start()
        else:
            self.runtime.post(self.node, lambda: self.node.service_died(w.name, how))

    def _abort_after_router(self, how: str) -> None:
        """A router restart loses what was in flight: end the trials once the services and
        this supervisor's own session are back, so that every node hears the end."""
        self.runtime.post(self.node, lambda: self.node.mark_down("router", how))
        deadline = time.monotonic() + RECONNECT_WAIT_S
        while time.monotonic() < deadline and not self._stop.is_set():
            if self.runtime.connected() and self._all_alive():
                break
            time.sleep(0.2)
        self.runtime.post(self.node, lambda: self.node.service_died("router", how))
        self.runtime.post(self.node, lambda: self.node.service_back("router"))

    def _restart(self, w: Watched) -> None:
        with self._lock:
            w.restarts += 1
            self.launcher.restarts[w.name] = w.restarts
        if w.name == "router" or not self.launcher.take_over(w.name):
            self.launcher.start([w.name], only=True)
        w.started, w.restart_at, w.token_missing_since = time.monotonic(), None, None
        log.info("%s restarted (pid %d)", w.name, self.launcher.procs[w.name].pid)

    def _follow_tokens(self) -> None:
        """A service is back when its liveliness token is: a subscriber on the runtime's own
        session marks it at once, ahead of any instruction sent once the token is seen."""
        while self.runtime.session is None and not self._stop.wait(0.05):
            pass
        session = self.runtime.session
        if session is None:
            return

        def on_token(sample: zenoh.Sample) -> None:
            if sample.kind == zenoh.SampleKind.PUT:
                name = str(sample.key_expr).rsplit("/", 1)[-1]
                if name != "router":
                    self.runtime.post(self.node, lambda: self.node.service_back(name))

        cb = zenoh.handlers.Callback(on_token, indirect=False)
        self._tokens = session.liveliness().declare_subscriber(keys.alive_all(), cb)

    # --- liveliness --------------------------------------------------------------------------
    def _alive(self) -> set[str]:
        session = self.runtime.session
        if session is None:
            return set()
        try:
            replies = session.liveliness().get(keys.alive_all(), timeout=1.0)
            return {str(r.ok.key_expr).rsplit("/", 1)[-1] for r in replies if r.ok is not None}
        except Exception:  # noqa: BLE001 - a session closing under us
            return set()

    def _all_alive(self) -> bool:
        return set(self._services()) <= self._alive()

    def _check_tokens(self, now: float) -> None:
        router = self.watched.get("router")
        if router is not None and (router.restart_at is not None or now - router.started < 5.0):
            return  # the router is (re)starting: every token is gone for a while
        if not self.runtime.connected() or int(now / 1.0) == int((now - POLL_S) / 1.0):
            return  # once a second, and only with a router to ask
        alive = self._alive()
        if not alive:
            return
        for name in self._services():
            w = self.watched[name]
            if name in alive or w.restart_at is not None or now - w.started < LIVELINESS_GRACE_S:
                w.token_missing_since = None
                continue
            w.token_missing_since = w.token_missing_since or now
            if now - w.token_missing_since >= LIVELINESS_GRACE_S:
                log.warning("%s runs but holds no liveliness token: killing it", name)
                self.launcher.kill(name)
                w.token_missing_since = None
