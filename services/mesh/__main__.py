"""``python -m services.mesh up|down|status|logs``: the mesh in the background (make up ...)."""

from __future__ import annotations

import argparse
import json
import sys
import time

from services.mesh.processes import DEFAULT_RUN_DIR, Launcher, stop_pids
from shared.bus import open_client, router_endpoint
from shared.errors import GraphFileError, UnknownNode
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


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m services.mesh", description=__doc__)
    sub = parser.add_subparsers(dest="cmd", required=True)
    up = sub.add_parser("up", help="start the router and the services in the background")
    up.add_argument("--port", type=int, default=7447)
    up.add_argument("--world", default=str(DEFAULT_WORLD), help="the default home's world file")
    up.add_argument("--homes", default="", help="a folder of more homes a trial may name")
    up.add_argument(
        "--scenario", default="", help="scenario of a plain-text instruction (the zenoh CLI)"
    )
    up.add_argument(
        "--with",
        dest="extra",
        action="append",
        default=[],
        help="also start this optional node of deploy/graph.yaml (ros2); may repeat",
    )
    up.add_argument(
        "--without",
        action="append",
        default=[],
        help="leave out this node (simulator, when a ROS 2 robot replaces it); may repeat",
    )
    sub.add_parser("down", help="stop what 'up' started")
    st = sub.add_parser("status", help="which services are alive (liveliness tokens)")
    st.add_argument("--router", default=None)
    lg = sub.add_parser("logs", help="print the last lines of every service log")
    lg.add_argument("-n", type=int, default=20)
    args = parser.parse_args(argv)
    pid_file = DEFAULT_RUN_DIR / "mesh.json"
    graph = load_graph()
    expected = [n.id for n in graph.launched]

    if args.cmd == "up":
        if pid_file.exists():
            print(f"mesh already up ({pid_file}); run 'make down' first", file=sys.stderr)
            return 1
        endpoint = f"tcp/127.0.0.1:{args.port}"
        try:
            launcher = Launcher(
                endpoint,
                world=args.world,
                homes=args.homes or None,
                scenario=args.scenario,
                extra=tuple(args.extra),
                without=tuple(args.without),
            )
        except (UnknownNode, GraphFileError) as exc:
            print(f"python -m services.mesh up: {exc}", file=sys.stderr)
            return 2
        expected = launcher.expected()
        launcher.start()
        alive = wait_alive(endpoint, expected)
        missing = sorted(set(expected) - alive)
        print(
            f"mesh up on {endpoint}: alive {sorted(alive)}"
            + (f", MISSING {missing}" if missing else "")
        )
        print(f"logs in {DEFAULT_RUN_DIR / 'logs'}; stop with 'make down'")
        return 1 if missing else 0
    if args.cmd == "down":
        if not pid_file.exists():
            print("mesh is not up")
            return 0
        info = json.loads(pid_file.read_text())
        killed = stop_pids(info["pids"])
        pid_file.unlink()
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
        if pid_file.exists():  # the nodes `up` started (ROS2=robot leaves out the simulator)
            expected = [n for n in json.loads(pid_file.read_text())["pids"] if n != "router"]
        for name in expected:
            print(f"{name:12s} {'alive' if name in alive else 'MISSING'}")
        optional = {n.id for n in graph.nodes}
        for name in sorted(alive - set(expected)):
            note = "optional" if name in optional else "not in deploy/graph.yaml"
            print(f"{name:12s} alive ({note})")
        return 0 if set(expected) <= alive else 1
    if args.cmd == "logs":
        for log in sorted((DEFAULT_RUN_DIR / "logs").glob("*.log")):
            lines = log.read_text(errors="replace").splitlines()[-args.n :]
            print(f"==> {log} <==", *lines, sep="\n")
        return 0
    return 2


if __name__ == "__main__":
    raise SystemExit(main())
