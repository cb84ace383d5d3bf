"""``python -m services.mesh up|down|status|logs``: the mesh in the background (make up ...).

``up --only "router parser"`` starts a subset (``router`` and node ids of the graph file);
``--router EP`` is the router the services connect to (and a started router listens on);
``--zenoh-config FILE`` gives the services a client file and ``--router-config FILE`` the
router a file of its own, every endpoint of which holds (deploy/README.md, docs/hosts.md).
"""

from __future__ import annotations

import argparse
import json
import re
import sys
import time
from pathlib import Path

from services.mesh.processes import DEFAULT_RUN_DIR, Launcher, stop_pids
from shared.bus import client_config, config_endpoints, make_config, open_client, router_endpoint
from shared.graph import load_graph
from shared.world import DEFAULT_WORLD


def alive_services(router: str | None, config_file: str | None = None) -> set[str]:
    session = open_client(router=router, config_file=config_file)
    try:
        return {
            str(r.ok.key_expr).rsplit("/", 1)[-1]
            for r in session.liveliness().get("fetch/@alive/*", timeout=2.0)
            if r.ok is not None
        }
    finally:
        session.close()


def wait_alive(
    router: str | None,
    expected: list[str],
    timeout_s: float = 30.0,
    config_file: str | None = None,
) -> set[str]:
    deadline = time.monotonic() + timeout_s
    alive: set[str] = set()
    while time.monotonic() < deadline:
        try:
            alive = alive_services(router, config_file)
        except Exception:  # router not up yet
            alive = set()
        if set(expected) <= alive:
            break
        time.sleep(0.2)
    return alive


def chosen(only: str | None, services: list[str]) -> tuple[bool, list[str]]:
    """(start the router?, services to start) of ``--only`` (names split on commas or
    spaces); ValueError naming what is unknown."""
    if only is None:
        return True, services
    names = [n for n in re.split(r"[,\s]+", only) if n]
    unknown = sorted(set(names) - {"router", *services})
    if unknown or not names:
        raise ValueError(
            f"--only: unknown {', '.join(unknown) or '(nothing given)'}; "
            f"choose among router {' '.join(services)}"
        )
    return "router" in names, [s for s in services if s in names]


def endpoints_of(router: str, zenoh_config: str, router_config: str) -> tuple[str, str]:
    """(what a started router listens on, what the services connect to), as configured."""
    served, file = [router], router_config
    try:
        if router_config:
            served = config_endpoints(make_config("router", config_file=router_config), "listen")
        file = zenoh_config
        used = client_config(None if zenoh_config else router, zenoh_config or None)
    except Exception as exc:  # zenoh's error for a missing or broken file
        raise ValueError(f"cannot use {file}: {str(exc).split(' at /', 1)[0]}") from None
    return ", ".join(served), ", ".join(config_endpoints(used, "connect"))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m services.mesh", description=__doc__)
    parser.add_argument(
        "--run-dir", type=Path, default=DEFAULT_RUN_DIR, help="pid file and logs (default .run)"
    )
    sub = parser.add_subparsers(dest="cmd", required=True)
    up = sub.add_parser("up", help="start the router and the services in the background")
    up.add_argument("--port", type=int, default=7447)
    up.add_argument("--router", default=None, help="router endpoint (default tcp/127.0.0.1:PORT)")
    up.add_argument("--only", default=None, help='start only these, e.g. "router parser reasoner"')
    up.add_argument("--zenoh-config", default="", help="JSON5 client file for the services")
    up.add_argument("--router-config", default="", help="JSON5 file for the router")
    up.add_argument("--world", default=str(DEFAULT_WORLD), help="the default home's world file")
    up.add_argument("--homes", default="", help="a folder of more homes a trial may name")
    up.add_argument(
        "--scenario", default="", help="scenario of a plain-text instruction (the zenoh CLI)"
    )
    sub.add_parser("down", help="stop what 'up' started")
    st = sub.add_parser("status", help="which services are alive (liveliness tokens)")
    st.add_argument("--router", default=None)
    st.add_argument("--zenoh-config", default=None, help="JSON5 client file")
    lg = sub.add_parser("logs", help="print the last lines of every service log")
    lg.add_argument("-n", type=int, default=20)
    args = parser.parse_args(argv)
    run_dir = args.run_dir
    pid_file = run_dir / "mesh.json"
    expected = [n.id for n in load_graph().launched]

    if args.cmd == "up":
        if pid_file.exists():
            print(f"mesh already up ({pid_file}); run 'make down' first", file=sys.stderr)
            return 1
        try:
            with_router, services = chosen(args.only, expected)
            endpoint = args.router or f"tcp/127.0.0.1:{args.port}"
            served, used = endpoints_of(endpoint, args.zenoh_config, args.router_config)
            if args.zenoh_config and not args.router and used:
                endpoint = used.split(", ")[0]  # what {router} of the graph file stands for
        except ValueError as exc:  # a bad --only, a missing or broken configuration file
            print(f"error: {exc}", file=sys.stderr)
            return 2
        launcher = Launcher(
            endpoint,
            run_dir=run_dir,
            world=args.world,
            homes=args.homes or None,
            scenario=args.scenario,
            with_router=with_router,
            zenoh_config=args.zenoh_config,
            router_config=args.router_config,
        )
        launcher.start(services)
        config = args.zenoh_config or None
        alive = wait_alive(None if config else endpoint, services, config_file=config)
        missing = sorted(set(services) - alive)
        print(
            (f"router listening on {served}; " if with_router else "")
            + f"services connect to {used}: alive {sorted(alive)}"
            + (f", MISSING {missing}" if missing else "")
        )
        print(f"logs in {run_dir / 'logs'}; stop with 'make down'")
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
        info = json.loads(pid_file.read_text()) if pid_file.exists() else {}
        config = args.zenoh_config or (None if args.router else info.get("zenoh_config")) or None
        router = args.router or (None if config else info.get("router", router_endpoint()))
        try:
            alive = alive_services(router, config)
        except Exception as exc:
            print(f"router {router} unreachable: {exc}")
            return 1
        for name in expected:
            print(f"{name:12s} {'alive' if name in alive else 'MISSING'}")
        for name in sorted(alive - set(expected)):
            print(f"{name:12s} alive (not in deploy/graph.yaml)")
        return 0 if set(expected) <= alive else 1
    if args.cmd == "logs":
        for log in sorted((run_dir / "logs").glob("*.log")):
            lines = log.read_text(errors="replace").splitlines()[-args.n :]
            print(f"==> {log} <==", *lines, sep="\n")
        return 0
    return 2


if __name__ == "__main__":
    raise SystemExit(main())
