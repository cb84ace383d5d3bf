"""``python -m services.experiment``: fetch trials through the real service mesh.

By default it starts the mesh itself (an embedded router on a free loopback port plus the
six services, as ``deploy/graph.yaml`` lists them), runs the trials, and stops the mesh;
``--router ENDPOINT`` uses a mesh that is already up instead.

- One trial: ``--text`` (and ``--scenario``); its record is appended to OUT/trials.jsonl.
- A corpus: ``--corpus FILE.jsonl`` (one JSON object per line: id, scenario, text, and
  optionally world (a home's id: its file's stem, found in ``--homes``), instruction
  how/where, landmark none/goal/path, gold.frame_ambiguous). Per
  mode, OUT/<mode>/ gets trials.jsonl (one flushed line per trial), report.md and
  report.csv (the paper's Tables III-VII beside ours, and SPL) and PNG plots.
``--mode both`` runs the paper mode (object withheld: the corpus's ``withheld`` text when
it has one) and then the verified mode (object named and confirmed by perception: the
request names the scenario's object, or a record's ``object``, as a user asks "fetch my
wallet" whether or not the description names it).
``--robots auto`` (the default: four per CPU, at most one per trial; see
``services/experiment/robots.py``) or ``--robots N`` robots at once (the robot id namespaces
the keys), each running its trials one at a time in lock-step: the records are the same.
The mesh it starts is supervised (``services/mesh/supervise.py``): a service that dies is
restarted and its trial ends ``aborted``; ``--retries`` (default 1) runs an aborted trial
again, and its record says ``retried``. Each description's id is recorded once.
"""

from __future__ import annotations

import argparse
import os
import signal
import socket
import sys
import tempfile
import time
from pathlib import Path

import zenoh

from services.experiment import plots, report
from services.experiment.corpus_file import load_corpus
from services.experiment.robots import AUTO, choose_robots, parse_robots
from services.experiment.shortest import shortest_to_view_m
from services.experiment.trials import run_in_process, run_trials
from services.experiment.watch import TrialRequest
from services.mesh.__main__ import secure_mesh, wait_alive
from services.mesh.processes import Launcher
from services.mesh.supervise import Supervisor
from shared.bus import ENV_ZENOH_CONFIG
from shared.errors import CorpusError, SecureProfileError, WorldFileError
from shared.graph import load_graph
from shared.secure import SecureProfile
from shared.world import DEFAULT_WORLD
from shared.worlds import Worlds

DEFAULT_TEXT = (
    "the fork is in the living room on the right on the table to the right side behind the couch"
)


def free_endpoint() -> str:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return f"tcp/127.0.0.1:{s.getsockname()[1]}"


def secure_endpoint(profile_dir: Path, port: int) -> tuple[str, dict[str, dict[str, str]]]:
    """(TLS endpoint, each process's environment) of a secure mesh on ``port``; this
    process's own sessions then log in as the runner (``$FETCH_ZENOH_CONFIG``)."""
    names = [n.id for n in load_graph().launched]
    endpoint, env, config = secure_mesh(SecureProfile(profile_dir), port, names)
    os.environ[ENV_ZENOH_CONFIG] = config
    return endpoint, env


def default_out(corpus: Path | None) -> Path:
    """Where a run writes when no ``--out`` is given: each kind of run its own folder, so an
    example command never overwrites the paper's experiment (``results/experiment``)."""
    if corpus is None:
        return Path("results/fetch")
    if corpus.name == "fetch_corpus.jsonl":
        return Path("results/experiment")
    return Path("results") / corpus.stem


def print_record(rec: dict) -> None:
    print(
        f"{rec['id']}: {rec['status']} ({'success' if rec['success'] else 'failure'}) - "
        f"{rec['message']}\n  path {rec['path_length_m']:.2f} m, spin {rec['spin_pct']:.1f}%,"
        f" stop {rec['stop_pct']:.1f}%, {rec['sim_duration_s']:.1f} s simulated in "
        f"{rec['wall_duration_s']:.2f} s, chose {rec['target_furniture'] or '-'} in "
        f"{rec['target_room'] or '-'}\n  recording: {rec['recording'] or '(none)'}"
    )


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(
        prog="python -m services.experiment",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("--text", default=None, help=f"one description (default: {DEFAULT_TEXT!r})")
    p.add_argument("--scenario", default="fork", help="scenario of --text")
    p.add_argument("--corpus", type=Path, default=None, help="JSONL file of trials")
    p.add_argument("--mode", choices=("paper", "verified", "both"), default="paper")
    p.add_argument(
        "--robots",
        default=AUTO,
        help="robots running at once: N, or auto (default: four per CPU, at most one per "
        "trial; one on a mesh already up, --router)",
    )
    p.add_argument(
        "--out",
        type=Path,
        default=None,
        help="output folder (default: results/experiment for the paper's corpus, "
        "results/<corpus name> for another, results/fetch for --text)",
    )
    p.add_argument("--router", default=None, help="use a running mesh at this endpoint")
    p.add_argument("--world", type=Path, default=DEFAULT_WORLD, help="the default home")
    p.add_argument(
        "--homes", default="", help="folders of more homes a corpus may name (joined with ':')"
    )
    p.add_argument("--trial-timeout-s", type=float, default=120.0, help="wall time per trial")
    p.add_argument(
        "--retries",
        type=int,
        default=1,
        help="runs again of a trial a fault aborted (default 1; its record says retried)",
    )
    p.add_argument("--no-progress", action="store_true")
    p.add_argument(
        "--placement",
        choices=("auto", "off"),
        default="auto",
        help="the mesh's cores: auto puts a lone robot's lock-step loop on one core "
        "(README, Benchmarks); off leaves every process to the kernel",
    )
    p.add_argument(
        "--in-process",
        action="store_true",
        help="run the mesh's nodes in this process on the in-memory bus, without Zenoh",
    )
    p.add_argument(
        "--secure",
        type=Path,
        default=None,
        help="start the mesh with this secure profile (make certs; docs/security.md)",
    )
    args = p.parse_args(argv)
    try:
        parse_robots(args.robots)
    except ValueError as exc:
        p.error(str(exc))
    if args.retries < 0:
        p.error("--retries must be 0 or more")
    worlds = Worlds(args.world, args.homes or None)
    try:
        world = worlds.load_default()
    except WorldFileError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    modes = ["paper", "verified"] if args.mode == "both" else [args.mode]
    stamp = time.strftime("%Y%m%dT%H%M%S", time.gmtime())
    plans: list[tuple[str, list[TrialRequest]]] = []
    try:
        for mode in modes:
            if args.corpus:
                reqs = load_corpus(args.corpus, mode, worlds)
            else:
                if args.scenario not in {s.id for s in world.scenarios}:
                    known = ", ".join(s.id for s in world.scenarios)
                    raise CorpusError(f"unknown scenario {args.scenario!r} (known: {known})")
                reqs = [
                    TrialRequest(
                        id=args.scenario,
                        scenario=args.scenario,
                        text=args.text or DEFAULT_TEXT,
                        mode=mode,
                        object=(
                            world.scenario(args.scenario).target.object
                            if mode == "verified"
                            else ""
                        ),
                    )
                ]
            for i, r in enumerate(reqs):
                r.trial = f"{r.id}-{mode}-{stamp}-{i}"
            plans.append((mode, reqs))
    except CorpusError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2

    robots = choose_robots(args.robots, max(len(r) for _, r in plans), args.router is not None)
    args.out = args.out or default_out(args.corpus)
    try:
        args.out.mkdir(parents=True, exist_ok=True)
        tempfile.NamedTemporaryFile(dir=args.out, prefix=".write-check-").close()
    except OSError as exc:
        print(
            f"error: cannot write to {args.out} ({exc.strerror or exc}): choose a folder you"
            " can write to with --out",
            file=sys.stderr,
        )
        return 2
    launcher, supervisor, router = None, None, args.router
    if router is not None and args.secure:  # a running secure mesh: log in as the runner
        try:
            profile = SecureProfile(args.secure)
            profile.check()
        except SecureProfileError as exc:
            print(f"error: {exc}", file=sys.stderr)
            return 2
        os.environ[ENV_ZENOH_CONFIG] = str(profile.client_file("runner"))
    if router is None and not args.in_process:
        router, env = free_endpoint(), None
        if args.secure:
            try:
                router, env = secure_endpoint(args.secure, int(router.rsplit(":", 1)[1]))
            except SecureProfileError as exc:
                print(f"error: {exc}", file=sys.stderr)
                return 2
        launcher = Launcher(
            router,
            run_dir=args.out / "mesh",
            recordings=(args.out / "recordings").resolve(),
            world=args.world,
            homes=args.homes or None,
            env=env,
            robots=str(robots.count),  # robot1..robotN, the robots the runner uses
            placement=args.placement == "auto",
        )
        launcher.start()
        supervisor = Supervisor(launcher)
        supervisor.start()
        expected = launcher.expected()
        alive = wait_alive(router, expected)
        if not set(expected) <= alive:
            supervisor.stop()
            launcher.stop()
            print(
                f"error: services did not come up: missing {sorted(set(expected) - alive)};"
                f" see {args.out / 'mesh' / 'logs'}",
                file=sys.stderr,
            )
            return 1
        print(f"mesh up on {router} (embedded router + {len(expected)} services)")
    failures = 0
    try:
        for mode, reqs in plans:
            if args.corpus:
                out_dir = args.out / mode
                out_dir.mkdir(parents=True, exist_ok=True)
                out_file = out_dir / "trials.jsonl"
                out_file.write_text("")  # a corpus run writes a fresh record file
            else:
                out_dir, out_file = args.out, args.out / "trials.jsonl"
            t0 = time.monotonic()
            if args.in_process:
                records = run_in_process(worlds, reqs, out_file)
            else:
                records = run_trials(
                    router,
                    worlds.default,
                    reqs,
                    robots.count,
                    out_file,
                    args.trial_timeout_s,
                    progress=bool(args.corpus) and not args.no_progress,
                    worlds=worlds,
                    retries=args.retries,
                )
            wall = time.monotonic() - t0
            # a corpus run's failed fetches are its results; a stalled or lost trial (aborted)
            # is a fault of the mesh; a single fetch fails when it fails
            failures += sum(
                (r["status"] == "aborted") if args.corpus else not r["success"] for r in records
            )
            if not args.corpus:
                for rec in records:
                    print_record(rec)
                print(f"record appended to {out_file}")
                continue
            order = {r.id: i for i, r in enumerate(reqs)}
            records.sort(key=lambda r: order[r["id"]])
            shortest = {
                (r.world, r.scenario): shortest_to_view_m(worlds.get(r.world), r.scenario)
                for r in reqs
            }
            md, rows = report.build(records, mode, shortest, wall_s=wall)
            how = f"on {robots.describe()} through the mesh"
            how = "in one process without Zenoh" if args.in_process else how
            md += f"\nRun: {len(records)} trials {how} in {wall:.1f} s of wall time.\n"
            (out_dir / "report.md").write_text(md, encoding="utf-8")
            (out_dir / "report.csv").write_text(report.to_csv(rows), encoding="utf-8")
            plots.write_plots(rows, mode, out_dir)
            ok = sum(r["success"] for r in records)
            print(
                f"{mode}: {ok}/{len(records)} succeeded in {wall:.1f} s wall {how}; "
                f"report {out_dir / 'report.md'}"
            )
    except zenoh.ZError as exc:  # no router at --router, or it went away: one line
        reason = str(exc).split("  at /", 1)[0]
        print(
            f"error: Zenoh router {router}: {reason} (start the mesh with 'make up' or leave"
            " out --router to run on an embedded one)",
            file=sys.stderr,
        )
        return 1
    finally:
        if supervisor is not None:
            restarted = {n: k for n, k in supervisor.restarts().items() if k}
            if restarted or supervisor.aborted:
                print(f"supervisor: restarts {restarted or 'none'}, aborted {supervisor.aborted}")
            supervisor.stop()
        if launcher is not None:
            launcher.stop()
    return 0 if failures == 0 else 1


def _unwind_on_sigterm(signum: int, _frame: object) -> None:
    """SIGTERM ends the runner as Ctrl-C does: main() unwinds, and the mesh it started and
    its supervisor are stopped, not left running."""
    raise SystemExit(128 + signum)


if __name__ == "__main__":
    signal.signal(signal.SIGTERM, _unwind_on_sigterm)
    raise SystemExit(main())
