"""``fetch-robot``: the mesh, one fetch, the experiment, replay and export (docs/cli.md).

Each subcommand checks what a user can get wrong (router, port, files, output folder,
scenario, mode), says so in one line with the fix, and then calls the project's own entry
point: ``services.mesh``, ``services.experiment``, ``services.recorder.replay``.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import NoReturn

import zenoh

from services.cli import checks
from services.cli.checks import CliError
from shared.errors import FetchError

MODES = ("paper", "verified")
PROG = "fetch-robot"


class Parser(argparse.ArgumentParser):
    """argparse, with a usage error as one line that points at --help."""

    def error(self, message: str) -> NoReturn:
        self.exit(2, f"{self.prog}: error: {message} (see '{self.prog} --help')\n")


def _mesh_parsers(sub: argparse._SubParsersAction) -> None:
    mesh = sub.add_parser("mesh", help="the router and the services in the background")
    msub = mesh.add_subparsers(dest="mesh_cmd", required=True, parser_class=Parser)
    up = msub.add_parser("up", help="start the router and the six services (make up)")
    up.add_argument("--port", type=int, default=7447, help="router port on 127.0.0.1")
    up.add_argument("--world", default=str(checks.DEFAULT_WORLD), help="the default home")
    up.add_argument(
        "--homes", default=checks.DEFAULT_HOMES, help="folders of more homes (joined with ':')"
    )
    up.add_argument(
        "--scenario",
        default=None,
        help="scenario a plain-text instruction runs (default: the home's first)",
    )
    msub.add_parser("down", help="stop the mesh (make down)")
    st = msub.add_parser("status", help="router, home, scenario and live services (make status)")
    st.add_argument("--router", default=None, help="router endpoint (default: the mesh's)")
    lg = msub.add_parser("logs", help="the last lines of every service log (make logs)")
    lg.add_argument("-n", type=int, default=20)


def build_parser() -> Parser:
    p = Parser(prog=PROG, description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    sub = p.add_subparsers(dest="cmd", required=True, parser_class=Parser)
    _mesh_parsers(sub)

    f = sub.add_parser("fetch", help="one fetch on the running mesh; exit 0 only on success")
    f.add_argument("text", help="the description, as a person would say it")
    f.add_argument("--scenario", default=None, help="default: the mesh's scenario")
    f.add_argument("--mode", default="paper", help="paper (object withheld) or verified")
    f.add_argument("--router", default=None, help="default: the running mesh's router")
    f.add_argument(
        "--secure", default=None, help="a secure mesh's profile folder (make certs; SECURE=1)"
    )
    f.add_argument("--out", default="results/fetch", help="folder of the trial records")
    f.add_argument("--timeout-s", type=float, default=120.0, help="wall time of the trial")

    e = sub.add_parser(
        "experiment",
        help="trials of a corpus (or --text) through the mesh; any flag of\n"
        "'python -m services.experiment' is passed on",
        epilog="Other flags go to 'python -m services.experiment': --mode paper|verified|both,"
        " --robots auto|N, --in-process, --no-progress, --trial-timeout-s S.",
    )
    e.add_argument("--corpus", default=None, help="JSONL descriptions (default: the paper's)")
    e.add_argument("--text", default=None, help="one description instead of a corpus")
    e.add_argument("--scenario", default="fork", help="scenario of --text")
    e.add_argument("--world", default=str(checks.DEFAULT_WORLD), help="the default home")
    e.add_argument("--homes", default="", help="folders of more homes (joined with ':')")
    e.add_argument("--out", default=None, help="output folder (default: one per corpus)")
    e.add_argument("--router", default=None, help="use a running mesh instead of its own")

    r = sub.add_parser(
        "replay",
        help="publish a recording's samples again (flags: --speed ...)",
        epilog="Other flags go to 'python -m services.recorder.replay': --speed X (0: at once),"
        " --only-stream STREAM ...",
    )
    r.add_argument("file", help="a recording (.rrd)")
    r.add_argument("--router", default=None, help="default: the running mesh's router")

    x = sub.add_parser("export", help="a recording's messages as JSON lines")
    x.add_argument("file", help="a recording (.rrd)")
    x.add_argument("--out", default="-", help="a .jsonl file ('-': standard output)")
    x.add_argument("--stream", nargs="+", default=None, help="only these streams (odom ...)")
    return p


def _pid_file() -> Path:
    from services.mesh.processes import DEFAULT_RUN_DIR

    return DEFAULT_RUN_DIR / "mesh.json"


def cmd_mesh(args: argparse.Namespace, extra: list[str]) -> int:
    from services.mesh.__main__ import main as mesh_main

    pid_file = _pid_file()
    if args.mesh_cmd == "up":
        if pid_file.exists():  # the mesh's own message: already up, run make down
            return mesh_main(["up", "--port", str(args.port)])
        # the mesh's own options (--router, --only, --router-config, --zenoh-config,
        # --secure, --with, --without: docs/hosts.md, docs/security.md, docs/ros2.md) pass on
        only = (
            extra[extra.index("--only") + 1].replace(",", " ").split()
            if "--only" in extra[:-1]
            else []
        )
        remote = bool(only) and "router" not in only
        if not remote:  # a subset without the router uses one that already listens
            checks.port_free(args.port)
        worlds = checks.load_worlds(args.world, args.homes)
        homes = checks.homes_folders(args.homes)
        world = worlds.load_default()
        scenario = args.scenario if args.scenario is not None else world.scenarios[0].id
        checks.known_scenario(worlds, scenario)
        world_file = str(Path(args.world).expanduser().resolve())
        print(f"home {worlds.default} ({world_file}); a plain-text instruction runs {scenario}")
        return mesh_main(
            ["up", "--port", str(args.port), "--world", world_file, "--homes", homes]
            + ["--scenario", scenario, *extra]
        )
    if args.mesh_cmd == "status":
        info = checks.mesh_info(pid_file)
        router = args.router or info.router
        if info.up:
            print(
                f"mesh started on {info.router}: home {Path(info.world).stem}; a plain-text"
                f" instruction runs scenario {info.scenario or '(none: name one)'}"
            )
        else:
            print(f"no mesh started from here ({pid_file} absent); asking {router}")
        if "--zenoh-config" in extra:  # a client file (a secure mesh's): the mesh asks
            return mesh_main(["status", "--router", router, *extra])
        checks.reach_router(router)
        return mesh_main(["status", "--router", router, *extra])
    if args.mesh_cmd == "logs":
        return mesh_main(["logs", "-n", str(args.n)])
    return mesh_main([args.mesh_cmd])


def cmd_fetch(args: argparse.Namespace, extra: list[str]) -> int:
    from services.experiment.__main__ import main as experiment_main

    if args.mode not in MODES:
        raise CliError(f"unknown mode {args.mode!r}: choose paper or verified (--mode, MODE=)")
    info = checks.mesh_info(_pid_file())
    router = args.router or info.router
    worlds = checks.load_worlds(info.world, info.homes)
    scenario = args.scenario or info.scenario
    if scenario:
        checks.known_scenario(worlds, scenario)
    out = checks.writable_folder(args.out)
    if args.secure is None:  # a secure mesh is reached with the runner's credentials
        checks.reach_router(router)
    if not scenario:  # a mesh not started from here: its default is not known
        ids = ", ".join(s.id for s in worlds.load_default().scenarios)
        raise CliError(
            f"no scenario known for the mesh at {router}: name one with --scenario ({ids})"
        )
    argv = ["--router", router, "--text", args.text, "--scenario", scenario, "--mode", args.mode]
    argv += ["--world", info.world, "--out", str(out), "--trial-timeout-s", str(args.timeout_s)]
    if info.homes:
        argv += ["--homes", info.homes]
    if args.secure is not None:
        argv += ["--secure", args.secure]
    return experiment_main(argv)


def cmd_experiment(args: argparse.Namespace, extra: list[str]) -> int:
    from services.experiment.__main__ import default_out
    from services.experiment.__main__ import main as experiment_main

    corpus = None
    if args.text is None:
        corpus = checks.readable_file(args.corpus or checks.DEFAULT_CORPUS, "corpus", "--corpus")
    worlds = checks.load_worlds(args.world, args.homes)
    if corpus is None:
        checks.known_scenario(worlds, args.scenario)
    out = checks.writable_folder(args.out or default_out(corpus))
    argv = ["--world", str(Path(args.world).expanduser().resolve()), "--out", str(out)]
    if args.homes:
        argv += ["--homes", checks.homes_folders(args.homes)]
    if corpus is not None:
        argv += ["--corpus", str(corpus)]
    else:
        argv += ["--text", args.text, "--scenario", args.scenario]
    if args.router:
        checks.reach_router(args.router)
        argv += ["--router", args.router]
    return experiment_main(argv + extra)


def cmd_replay(args: argparse.Namespace, extra: list[str]) -> int:
    from services.recorder.replay import main as replay_main

    rec = checks.readable_file(args.file, "recording", "the FILE argument (make replay FILE=)")
    router = args.router or checks.mesh_info(_pid_file()).router
    checks.reach_router(router)
    return replay_main([str(rec), "--router", router, *extra])


def cmd_export(args: argparse.Namespace, extra: list[str]) -> int:
    from services.cli.export import export

    rec = checks.readable_file(args.file, "recording", "the FILE argument")
    out = None if args.out == "-" else checks.writable_file(args.out)
    n = export(rec, out, args.stream)
    if out is not None:
        print(f"{n} messages of {rec} written to {out}")
    return 0


COMMANDS = {
    "mesh": cmd_mesh,
    "fetch": cmd_fetch,
    "experiment": cmd_experiment,
    "replay": cmd_replay,
    "export": cmd_export,
}
PASS_THROUGH = ("mesh", "experiment", "replay")  # their other flags go to the entry point they call


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args, extra = parser.parse_known_args(argv)
    if extra and args.cmd not in PASS_THROUGH:
        parser.error(f"unrecognized arguments: {' '.join(extra)}")
    try:
        return COMMANDS[args.cmd](args, extra)
    except FetchError as exc:  # CliError: a mistake of the user's, with its fix
        print(f"{PROG}: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"{PROG}: interrupted", file=sys.stderr)
        return 130
    except zenoh.ZError as exc:  # the router went away in the middle of a command
        print(
            f"{PROG}: error: zenoh: {checks.zenoh_reason(exc)}: is the router still up?"
            " ('make status')",
            file=sys.stderr,
        )
        return 1


if __name__ == "__main__":
    raise SystemExit(main())
