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

from shared.graph import Graph, load_graph
from shared.world import DEFAULT_WORLD

REPO = Path(__file__).resolve().parents[2]
DEFAULT_RUN_DIR = REPO / ".run"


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
    graph: Graph, zenoh_config: str = "", router_config: str = "", **values: str
) -> tuple[ProcessSpec, list[ProcessSpec]]:
    """(router, launched nodes) of the graph file, placeholders filled from ``values``;
    ``zenoh_config`` (services) and ``router_config`` (the router) replace the endpoint."""
    command = graph.router_command(**values)
    if router_config:
        command = with_config_file(command, "--listen", router_config)
    router = ProcessSpec(name="router", command=tuple(command))
    nodes = []
    for n in graph.launched:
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
    ) -> None:
        self.run_dir = Path(run_dir)
        self.values = {
            "router": router_endpoint,
            "recordings": str(recordings or self.run_dir / "recordings"),
            "world": str(world),
            "homes": str(homes or ""),
            "scenario": scenario,
        }
        self.configs = {"zenoh_config": zenoh_config, "router_config": router_config}
        self.router, self.services = mesh_processes(
            graph or load_graph(), **self.configs, **self.values
        )
        self.with_router = with_router
        self.procs: dict[str, subprocess.Popen] = {}

    @property
    def pid_file(self) -> Path:
        return self.run_dir / "mesh.json"

    def log_path(self, name: str) -> Path:
        return self.run_dir / "logs" / f"{name}.log"

    def start(self, names: list[str] | None = None) -> None:
        (self.run_dir / "logs").mkdir(parents=True, exist_ok=True)
        specs = ([self.router] if self.with_router else []) + self.services
        for spec in specs:
            if names is not None and spec.name not in names and spec.name != "router":
                continue
            with open(self.log_path(spec.name), "ab") as log:
                self.procs[spec.name] = subprocess.Popen(
                    list(spec.command),
                    cwd=REPO,
                    stdout=log,
                    stderr=subprocess.STDOUT,
                    stdin=subprocess.DEVNULL,
                    start_new_session=True,
                )
            if spec.name == "router":
                time.sleep(0.3)  # let it bind before the clients connect
        self.pid_file.write_text(
            json.dumps(
                {
                    "router": self.values["router"],
                    "world": self.values["world"],
                    "homes": self.values["homes"],
                    "scenario": self.values["scenario"],
                    **self.configs,
                    "pids": {name: p.pid for name, p in self.procs.items()},
                },
                indent=1,
            )
        )

    def expected(self) -> list[str]:
        return [s.name for s in self.services]

    def dead(self) -> dict[str, int]:
        return {n: p.returncode for n, p in self.procs.items() if p.poll() is not None}

    def stop(self, timeout: float = 10.0) -> None:
        stop_pids({n: p.pid for n, p in self.procs.items()}, timeout)
        for p in self.procs.values():
            with contextlib.suppress(subprocess.TimeoutExpired):
                p.wait(1.0)
        self.procs.clear()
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
