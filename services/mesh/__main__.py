"""``python -m services.mesh up|down|status|logs``: the mesh in the background (make up ...).

``up`` starts ``supervise`` detached: the supervisor process starts the router and the
services, restarts any that dies and ends its trials ``aborted`` (docs/faults.md); ``down``
stops the supervisor, which stops the rest."""

from __future__ import annotations

import argparse
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

from services.mesh.processes import DEFAULT_RUN_DIR, REPO, Launcher, stop_pids
from services.mesh.supervise import Supervisor
from shared.bounds import robot_list
from shared.bus import open_client, router_endpoint, setup_logging
from shared.graph import load_graph
from shared.world import DEFAULT_WORLD


def alive_services(router: str) -> set[str]:
    session = open_client(router=router)
    try:
        return {
            str(r.ok.key_expr).rsplit("/", 1)[-1]
            for r in session.liveliness().get("fetch/@alive/*", timeout=2.0)
            if r.ok is not None
        }
    finally:
        session.close()


def wait_alive(router: str, expected: list[str], timeout_s: float = 30.0) -> set[str]:
    deadline = time.monotonic() + timeout_s
    alive: set[str] = set()
    while time.monotonic() < deadline:
        try:
            alive = alive_services(router)
        except Exception:  # router not up yet
            alive = set()
        if set(expected) <= alive:
            break
        time.sleep(0.2)
    return alive


def supervise(args: argparse.Namespace) -> int:
    """Start the mesh and keep it alive until SIGTERM / SIGINT (``make down``)."""
    setup_logging("INFO")
    endpoint = f"tcp/127.0.0.1:{args.port}"
    launcher = Launcher(
        endpoint,
        run_dir=args.run_dir,
        world=args.world,
        homes=args.homes or None,
        scenario=args.scenario,
        robots=args.robots,
    )
    launcher.supervisor_pid = os.getpid()
    launcher.start()
    supervisor = Supervisor(launcher)
    for sig in (signal.SIGTERM, signal.SIGINT):
        signal.signal(sig, lambda *_: supervisor.stop())
    try:
        supervisor.run_forever()
    finally:
        supervisor.stop()
        launcher.stop()
    return 0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m services.mesh", description=__doc__)
    sub = parser.add_subparsers(dest="cmd", required=True)
    up = sub.add_parser("up", help="start the router and the services in the background")
    sv = sub.add_parser("supervise", help="start and supervise the mesh in the foreground")
    for cmd in (up, sv):
        cmd.add_argument("--port", type=int, default=7447)
        cmd.add_argument(
            "--world", default=str(DEFAULT_WORLD), help="the default home's world file"
        )
        cmd.add_argument("--homes", default="", help="a folder of more homes a trial may name")
        cmd.add_argument(
            "--scenario", default="", help="scenario of a plain-text instruction (the zenoh CLI)"
        )
        cmd.add_argument(
            "--run-dir", type=Path, default=DEFAULT_RUN_DIR, help="pid file and logs (.run)"
        )
        cmd.add_argument(
            "--robots",
            default="1",
            help="the robots the mesh serves: N (robot1..robotN, default 1) or names joined "
            "with ','; '' for any robot",
        )
    dn = sub.add_parser("down", help="stop what 'up' started")
    dn.add_argument("--run-dir", type=Path, default=DEFAULT_RUN_DIR)
    st = sub.add_parser("status", help="which services are alive (liveliness tokens)")
    st.add_argument("--router", default=None)
    lg = sub.add_parser("logs", help="print the last lines of every service log")
    lg.add_argument("-n", type=int, default=20)
    args = parser.parse_args(argv)
    run_dir = getattr(args, "run_dir", DEFAULT_RUN_DIR)
    pid_file = run_dir / "mesh.json"
    expected = [n.id for n in load_graph().launched]

    if args.cmd == "supervise":
        return supervise(args)
    if args.cmd == "up":
        if pid_file.exists():
            print(f"mesh already up ({pid_file}); run 'make down' first", file=sys.stderr)
            return 1
        try:
            robot_list(args.robots)
        except ValueError as exc:
            print(f"error: --robots: {exc}", file=sys.stderr)
            return 2
        endpoint = f"tcp/127.0.0.1:{args.port}"
        (run_dir / "logs").mkdir(parents=True, exist_ok=True)
        cmd = [sys.executable, "-m", "services.mesh", "supervise", "--port", str(args.port)]
        cmd += ["--world", args.world, "--homes", args.homes, "--scenario", args.scenario]
        cmd += ["--robots", args.robots, "--run-dir", str(run_dir)]
        with open(run_dir / "logs" / "supervisor.log", "ab") as log:
            subprocess.Popen(
                cmd,
                cwd=REPO,
                stdout=log,
                stderr=subprocess.STDOUT,
                stdin=subprocess.DEVNULL,
                start_new_session=True,
            )
        alive = wait_alive(endpoint, expected)
        missing = sorted(set(expected) - alive)
        print(
            f"mesh up on {endpoint}: alive {sorted(alive)}"
            + (f", MISSING {missing}" if missing else "")
        )
        print(f"logs in {run_dir / 'logs'}; stop with 'make down'")
        return 1 if missing else 0
    if args.cmd == "down":
        if not pid_file.exists():
            print("mesh is not up")
            return 0
        info = json.loads(pid_file.read_text())
        sup = info.get("supervisor")
        if sup:  # it stops the rest; whatever is left is stopped below
            stop_pids({"supervisor": sup}, timeout=20.0)
        killed = stop_pids(info["pids"])
        pid_file.unlink(missing_ok=True)
        print("mesh stopped" + (f" (killed {killed})" if killed else ""))
        return 0
    if args.cmd == "status":
        router = args.router or (
            json.loads(pid_file.read_text())["router"] if pid_file.exists() else router_endpoint()
        )
        try:
            alive = alive_services(router)
        except Exception as exc:
            print(f"router {router} unreachable: {exc}")
            return 1
        for name in expected:
            print(f"{name:12s} {'alive' if name in alive else 'MISSING'}")
        graph_ids = {n.id for n in load_graph().nodes}
        for name in sorted(alive - set(expected)):
            where = "" if name in graph_ids else " (not in deploy/graph.yaml)"
            print(f"{name:12s} alive{where}")
        return 0 if set(expected) <= alive else 1
    if args.cmd == "logs":
        for log in sorted((DEFAULT_RUN_DIR / "logs").glob("*.log")):
            lines = log.read_text(errors="replace").splitlines()[-args.n :]
            print(f"==> {log} <==", *lines, sep="\n")
        return 0
    return 2


if __name__ == "__main__":
    raise SystemExit(main())
