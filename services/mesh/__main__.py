"""``python -m services.mesh up|down|status|logs``: the mesh in the background (make up ...).

``up --only "router parser"`` starts a subset (``router`` and node ids of the graph file);
``--router EP`` is the router the services connect to (and a started router listens on);
``--zenoh-config FILE`` gives the services a client file and ``--router-config FILE`` the
router a file of its own, every endpoint of which holds (deploy/README.md, docs/hosts.md).
``up`` starts ``supervise`` detached, with the same options: the supervisor process starts
the router and the services, restarts any that dies and ends its trials ``aborted``
(docs/faults.md); ``down`` stops the supervisor, which stops the rest.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import signal
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

from services.mesh.processes import DEFAULT_RUN_DIR, REPO, Launcher, stop_pids
from services.mesh.supervise import Supervisor
from shared.bounds import robot_list
from shared.bus import (
    client_config,
    config_endpoints,
    make_config,
    open_client,
    router_endpoint,
    setup_logging,
)
from shared.errors import GraphFileError, SecureProfileError, UnknownNode
from shared.graph import load_graph
from shared.secure import SecureProfile, tls_endpoint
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


def secure_mesh(
    profile: SecureProfile, port: int, names: list[str]
) -> tuple[str, dict[str, dict[str, str]], str]:
    """(TLS endpoint, each process's environment, the launcher's own client file) of a
    secure mesh; the launcher asks who is alive as the runner."""
    profile.check()
    endpoint = tls_endpoint(port)
    env = profile.process_env(endpoint, ["router", *names])
    return endpoint, env, str(profile.client_file("runner"))


@dataclass(frozen=True, kw_only=True)
class Plan:
    """What ``up`` starts, as its options say: checked before anything is started."""

    endpoint: str  # the router the services connect to ({router} of the graph file)
    served: str  # what a started router listens on
    used: str  # what the services connect to
    with_router: bool
    services: list[str]
    env: dict[str, dict[str, str]] | None  # per process (the secure profile)
    config: str | None  # this process's own client file, if any


def plan(args: argparse.Namespace, expected: list[str]) -> Plan:
    """The plan of ``up``'s options; ValueError, SecureProfileError naming the mistake."""
    robot_list(args.robots)
    with_router, services = chosen(args.only, [*expected, *args.extra])
    endpoint = args.router or f"tcp/127.0.0.1:{args.port}"
    served, used = endpoints_of(endpoint, args.zenoh_config, args.router_config)
    if args.zenoh_config and not args.router and used:
        endpoint = used.split(", ")[0]  # what {router} of the graph file stands for
    env, config = None, args.zenoh_config or None
    if args.secure:
        endpoint, env, config = secure_mesh(
            SecureProfile(args.secure), args.port, [*services, "supervisor"]
        )
        served = used = endpoint
    return Plan(
        endpoint=endpoint,
        served=served,
        used=used,
        with_router=with_router,
        services=services,
        env=env,
        config=config,
    )


def supervise(args: argparse.Namespace, p: Plan) -> int:
    """Start the mesh of plan ``p`` and keep it alive until SIGTERM / SIGINT (make down)."""
    setup_logging("INFO")
    if p.env and "supervisor" in p.env:  # its own credentials on a secure mesh
        os.environ.update(p.env["supervisor"])
    elif args.zenoh_config:
        os.environ["FETCH_ZENOH_CONFIG"] = str(Path(args.zenoh_config).resolve())
    launcher = Launcher(
        p.endpoint,
        run_dir=args.run_dir,
        world=args.world,
        homes=args.homes or None,
        scenario=args.scenario,
        with_router=p.with_router,
        zenoh_config=args.zenoh_config,
        router_config=args.router_config,
        env=p.env,
        extra=tuple(args.extra),
        without=tuple(args.without),
        robots=args.robots,
        placement=args.placement == "auto",
    )
    launcher.supervisor_pid = os.getpid()
    launcher.start([s for s in launcher.expected() if s in p.services])
    supervisor = Supervisor(launcher)
    for sig in (signal.SIGTERM, signal.SIGINT):
        signal.signal(sig, lambda *_: supervisor.stop())
    try:
        supervisor.run_forever()
    finally:
        supervisor.stop()
        launcher.stop()
    return 0


def _up_options(up: argparse.ArgumentParser) -> None:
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
    up.add_argument(
        "--secure",
        type=Path,
        default=None,
        help="a secure profile folder (make certs): TLS, a user per service, the graph's ACL",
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
    up.add_argument(
        "--robots",
        default="1",
        help="the robots the mesh serves: N (robot1..robotN, default 1) or names joined "
        "with ','; '' for any robot",
    )
    up.add_argument(
        "--placement",
        choices=("auto", "off"),
        default="auto",
        help="auto (default): while one robot runs, its lock-step loop and the router share "
        "one core and the other services have the rest; off: the kernel places every process",
    )


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m services.mesh", description=__doc__)
    parser.add_argument(
        "--run-dir", type=Path, default=DEFAULT_RUN_DIR, help="pid file and logs (default .run)"
    )
    sub = parser.add_subparsers(dest="cmd", required=True)
    up = sub.add_parser("up", help="start the router and the services in the background")
    _up_options(up)
    sv = sub.add_parser("supervise", help="start and supervise the mesh in the foreground")
    _up_options(sv)
    dn = sub.add_parser("down", help="stop what 'up' started")
    st = sub.add_parser("status", help="which services are alive (liveliness tokens)")
    st.add_argument("--router", default=None)
    st.add_argument("--zenoh-config", default=None, help="JSON5 client file")
    lg = sub.add_parser("logs", help="print the last lines of every service log")
    lg.add_argument("-n", type=int, default=20)
    for cmd in (up, sv, dn, st, lg):  # also after the command: "up --run-dir DIR"
        cmd.add_argument("--run-dir", type=Path, default=argparse.SUPPRESS, help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    run_dir = args.run_dir
    pid_file = run_dir / "mesh.json"
    graph = load_graph()
    expected = [n.id for n in graph.launched]

    if args.cmd in ("up", "supervise"):
        if args.cmd == "up" and pid_file.exists():
            print(f"mesh already up ({pid_file}); run 'make down' first", file=sys.stderr)
            return 1
        try:
            p = plan(args, expected)
            Launcher(  # the graph's nodes and options checked before anything starts
                p.endpoint, graph=graph, extra=tuple(args.extra), without=tuple(args.without)
            )
        except (ValueError, SecureProfileError, UnknownNode, GraphFileError) as exc:
            print(f"python -m services.mesh {args.cmd}: {exc}", file=sys.stderr)
            return 2
        if args.cmd == "supervise":
            return supervise(args, p)
        (run_dir / "logs").mkdir(parents=True, exist_ok=True)
        forwarded = list(argv if argv is not None else sys.argv[1:])
        at = forwarded.index("up")
        cmd = [sys.executable, "-m", "services.mesh", *forwarded[:at], "supervise"]
        cmd += forwarded[at + 1 :]
        with open(run_dir / "logs" / "supervisor.log", "ab") as log:
            subprocess.Popen(
                cmd,
                cwd=REPO,
                stdout=log,
                stderr=subprocess.STDOUT,
                stdin=subprocess.DEVNULL,
                start_new_session=True,
            )
        services = [s for s in p.services if s not in args.without]
        alive = wait_alive(
            None if p.config and not args.secure else p.endpoint, services, config_file=p.config
        )
        missing = sorted(set(services) - alive)
        print(
            (f"router listening on {p.served}; " if p.with_router else "")
            + f"services connect to {p.used}: alive {sorted(alive)}"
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
        info = json.loads(pid_file.read_text()) if pid_file.exists() else {}
        config = args.zenoh_config or (None if args.router else info.get("zenoh_config")) or None
        router = args.router or (None if config else info.get("router", router_endpoint()))
        try:
            alive = alive_services(router, config)
        except Exception as exc:
            hint = (
                " (a secure mesh: make status SECURE=1)"
                if (router or "").startswith("tls/")
                else ""
            )
            print(f"router {router} unreachable{hint}: {exc}")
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
        for log in sorted((run_dir / "logs").glob("*.log")):
            lines = log.read_text(errors="replace").splitlines()[-args.n :]
            print(f"==> {log} <==", *lines, sep="\n")
        return 0
    return 2


if __name__ == "__main__":
    raise SystemExit(main())
