"""A launcher for the processes of the graph file (``deploy/graph.yaml``); no Zenoh here."""

from __future__ import annotations

import contextlib
import json
import os
import signal
import subprocess
import time
from dataclasses import dataclass
from pathlib import Path

from shared.bounds import robot_list
from shared.errors import GraphFileError
from shared.graph import Graph, load_graph
from shared.paths import run_dir
from shared.world import DEFAULT_WORLD

REPO = Path(__file__).resolve().parents[2]
DEFAULT_RUN_DIR = run_dir()  # .run/ of a checkout; $FETCH_RUN_DIR; see shared/paths.py


@dataclass(frozen=True, kw_only=True)
class ProcessSpec:
    name: str
    command: tuple[str, ...]


def with_config_file(command: list[str], flag: str, config_file: str) -> list[str]:
    """``command`` with its ``flag VALUE`` pairs dropped and ``--zenoh-config FILE`` added:
    the file's endpoints then hold, not the one endpoint of the graph's arguments."""
    out, skip = [], False
    for arg in command:
        if skip or arg == flag:
            skip = not skip
            continue
        out.append(arg)
    return [*out, "--zenoh-config", str(Path(config_file).resolve())]


def mesh_processes(
    graph: Graph,
    extra: tuple[str, ...] = (),
    without: tuple[str, ...] = (),
    zenoh_config: str = "",
    router_config: str = "",
    **values: str,
) -> tuple[ProcessSpec, list[ProcessSpec]]:
    """(router, launched nodes) of the graph file, placeholders filled from ``values``;
    ``extra`` names optional nodes (``launch: false``) to start as well (``ros2``),
    ``without`` launched ones to leave out (``simulator``, when a ROS 2 robot replaces it);
    ``zenoh_config`` (services) and ``router_config`` (the router) replace the endpoint."""
    command = graph.router_command(**values)
    if router_config:
        command = with_config_file(command, "--listen", router_config)
    router = ProcessSpec(name="router", command=tuple(command))
    for name in without:
        graph.node(name)  # UnknownNode for a name the graph does not have
    specs = [*graph.launched, *(graph.node(n) for n in extra if not graph.node(n).launch)]
    specs = [s for s in specs if s.id not in without]
    for spec in specs:
        if not spec.node:
            raise GraphFileError(f"node {spec.id!r} is a client, not a process the mesh starts")
    nodes = []
    for n in specs:
        command = n.command(**values)
        if zenoh_config:
            command = with_config_file(command, "--router", zenoh_config)
        nodes.append(ProcessSpec(name=n.id, command=tuple(command)))
    return router, nodes


class Launcher:
    """Starts the mesh's processes detached, with one log file each and a pid file."""

    def __init__(
        self,
        router_endpoint: str,
        run_dir: Path = DEFAULT_RUN_DIR,
        recordings: Path | None = None,
        world: Path = DEFAULT_WORLD,
        homes: Path | None = None,
        scenario: str = "",
        graph: Graph | None = None,
        with_router: bool = True,
        zenoh_config: str = "",
        router_config: str = "",
        env: dict[str, dict[str, str]] | None = None,
        extra: tuple[str, ...] = (),
        without: tuple[str, ...] = (),
        robots: str = "",
        placement: bool = True,
    ) -> None:
        self.run_dir = Path(run_dir)
        # per process name, variables added to its environment (the secure profile gives
        # each process its own $FETCH_ZENOH_CONFIG: see shared.secure)
        self.env = env or {}
        self.robots = robot_list(robots)
        self.values = {
            "router": router_endpoint,
            "recordings": str(recordings or self.run_dir / "recordings"),
            "world": str(world),
            "homes": str(homes or ""),
            "scenario": scenario,
            "robots": ",".join(sorted(self.robots)) if self.robots else "",
        }
        self.configs = {"zenoh_config": zenoh_config, "router_config": router_config}
        graph = graph or load_graph()
        self.router, self.services = mesh_processes(
            graph, extra, without, **self.configs, **self.values
        )
        # the processes of the lock-step loop, and whether a supervisor may place them on one
        # core while one robot runs (services/mesh/placement.py)
        self.lockstep = frozenset(n.id for n in graph.nodes if n.lockstep)
        self.placement = placement
        self.with_router = with_router
        self.procs: dict[str, subprocess.Popen] = {}
        self.supervisor_pid: int | None = None  # the process supervising these, if any
        self.restarts: dict[str, int] = {}  # restarts so far, by the supervisor
        self.standby: dict[str, subprocess.Popen] = {}  # ready to take over (supervised)

    @property
    def pid_file(self) -> Path:
        return self.run_dir / "mesh.json"

    def log_path(self, name: str) -> Path:
        return self.run_dir / "logs" / f"{name}.log"

    def start(self, names: list[str] | None = None, only: bool = False) -> None:
        """Start the router (unless ``only``) and the services ``names`` (default all)."""
        (self.run_dir / "logs").mkdir(parents=True, exist_ok=True)
        specs = ([self.router] if self.with_router else []) + self.services
        for spec in specs:
            if names is not None and spec.name not in names and (only or spec.name != "router"):
                continue
            self.procs[spec.name] = self._popen(spec, standby=False)
            if spec.name == "router":
                time.sleep(0.3)  # let it bind before the clients connect
        self.write_pid_file()

    def _popen(self, spec: ProcessSpec, standby: bool) -> subprocess.Popen:
        own = self.env.get(spec.name, {})
        env = dict(os.environ, **own, **({"FETCH_STANDBY": "1"} if standby else {}))
        env = env if (own or standby) else None
        with open(self.log_path(spec.name), "ab") as log:
            return subprocess.Popen(
                list(spec.command),
                cwd=REPO,
                stdout=log,
                stderr=subprocess.STDOUT,
                stdin=subprocess.PIPE if standby else subprocess.DEVNULL,
                start_new_session=True,
                env=env,
            )

    def start_standby(self, name: str) -> None:
        """A process of service ``name`` that builds its node and waits (see
        ``shared.runtime.ENV_STANDBY``), unless one is already waiting."""
        old = self.standby.get(name)
        if old is not None and old.poll() is None:
            return
        spec = next(s for s in self.services if s.name == name)
        self.standby[name] = self._popen(spec, standby=True)

    def take_over(self, name: str) -> bool:
        """Let the standby of ``name`` replace its process; False when there is none."""
        proc = self.standby.pop(name, None)
        if proc is None or proc.poll() is not None:
            return False
        try:
            proc.stdin.write(b"go\n")
            proc.stdin.flush()
        except OSError:
            return False
        self.procs[name] = proc
        self.write_pid_file()
        return True

    def write_pid_file(self) -> None:
        """The pid file, replaced whole (a reader never sees half of it)."""
        tmp = self.pid_file.with_suffix(".tmp")
        tmp.write_text(
            json.dumps(
                {
                    "router": self.values["router"],
                    "world": self.values["world"],
                    "homes": self.values["homes"],
                    "scenario": self.values["scenario"],
                    **self.configs,
                    "robots": self.values["robots"],
                    "supervisor": self.supervisor_pid,
                    "restarts": self.restarts,
                    "pids": {name: p.pid for name, p in self.procs.items()},
                    "standby": {name: p.pid for name, p in self.standby.items()},
                },
                indent=1,
            )
        )
        os.replace(tmp, self.pid_file)

    def expected(self) -> list[str]:
        return [s.name for s in self.services]

    def dead(self) -> dict[str, int]:
        return {n: p.returncode for n, p in self.procs.items() if p.poll() is not None}

    def kill(self, name: str) -> None:
        """SIGKILL one process (a hung service the supervisor gives up on)."""
        with contextlib.suppress(ProcessLookupError):
            self.procs[name].kill()

    def stop(self, timeout: float = 10.0) -> None:
        spare = {f"standby-{n}": p.pid for n, p in self.standby.items()}
        stop_pids({**spare, **{n: p.pid for n, p in self.procs.items()}}, timeout)
        for p in [*self.procs.values(), *self.standby.values()]:
            with contextlib.suppress(subprocess.TimeoutExpired):
                p.wait(1.0)
        self.procs.clear()
        self.standby.clear()
        self.pid_file.unlink(missing_ok=True)


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    try:  # a zombie child of ours is not alive
        with open(f"/proc/{pid}/stat") as f:
            return f.read().split()[2] != "Z"
    except OSError:
        return True


def stop_pids(pids: dict[str, int], timeout: float = 10.0) -> list[str]:
    """SIGTERM the services first and the router last; SIGKILL what ignores it."""
    order = [n for n in pids if n != "router"] + [n for n in pids if n == "router"]
    killed = []
    for group in (order[:-1], order[-1:]) if "router" in pids else (order,):
        for name in group:
            if _alive(pids[name]):
                os.kill(pids[name], signal.SIGTERM)
        deadline = time.monotonic() + timeout
        while any(_alive(pids[n]) for n in group) and time.monotonic() < deadline:
            time.sleep(0.05)
        for name in group:
            if _alive(pids[name]):
                os.kill(pids[name], signal.SIGKILL)
                killed.append(name)
    return killed
