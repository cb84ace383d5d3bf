"""``python -m services.recorder [--out-dir results/recordings] [--world FILE] [--connect [URL]]``.

Records every ``fetch/**`` sample into one Rerun ``.rrd`` file per trial (see
``services/recorder/README.md``) until SIGTERM / SIGINT. On start it first finishes the
recordings a killed recorder left without a footer in ``--out-dir`` (a standby recorder does
so when it takes over, and no recorder while another one writes in that folder).
``--namespace replay`` records the keys of that namespace only (``replay/fetch/**`` on the
wire), as replay publishes them.
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

from services.recorder.finalise import finalise_unfinished
from services.recorder.live import DEFAULT_VIEWER_URL
from services.recorder.node import RecorderNode
from services.recorder.rerun_log import DEFAULT_IDLE_S, Recorder
from shared import keys
from shared.bus import add_bus_arguments, setup_logging
from shared.runtime import ENV_STANDBY, Runtime, wait_for_go
from shared.worlds import add_world_arguments, worlds_or_exit

DEFAULT_OUT_DIR = "results/recordings"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m services.recorder",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument(
        "--out-dir",
        default=DEFAULT_OUT_DIR,
        help=f"folder of the .rrd files (default {DEFAULT_OUT_DIR})",
    )
    add_world_arguments(parser)
    parser.add_argument(
        "--every-tick",
        action="store_true",
        help="log the trajectory strip and percepts on every tick (default: the trajectory "
        "every 10 ticks and at the end, percepts when what is in view changes)",
    )
    parser.add_argument(
        "--connect",
        nargs="?",
        const=DEFAULT_VIEWER_URL,
        default=None,
        metavar="URL",
        help=f"also stream each recording to a Rerun viewer (default URL {DEFAULT_VIEWER_URL})",
    )
    parser.add_argument(
        "--idle-s",
        type=float,
        default=DEFAULT_IDLE_S,
        help="close a robot's files and forget it after this many seconds without a sample "
        f"(default {DEFAULT_IDLE_S:g})",
    )
    parser.add_argument(
        "--namespace",
        default="",
        help="record this Zenoh namespace instead of the live keys (e.g. replay)",
    )
    add_bus_arguments(parser)
    args = parser.parse_args(argv)
    if args.idle_s <= 0:
        parser.error("--idle-s must be > 0")
    try:
        namespace = keys.namespace(args.namespace) if args.namespace else None
    except ValueError as exc:
        print(f"recorder: error: {exc}", file=sys.stderr)
        return 2
    worlds = worlds_or_exit(args, "recorder")
    setup_logging(args.log_level)
    recorder = Recorder(
        args.out_dir,
        worlds.load_default(),
        sparse=not args.every_tick,
        worlds=worlds,
        idle_s=args.idle_s,
        live_url=args.connect,
    )
    runtime = Runtime(
        [RecorderNode(recorder)],
        args.router,
        args.zenoh_config,
        namespace=namespace,
        robots=args.robots,
    )
    # a standby's folder is still the live recorder's: its open files wait for the take-over
    if os.environ.get(ENV_STANDBY) == "1" and not wait_for_go("recorder"):
        return 0
    finalise_unfinished(Path(args.out_dir))
    runtime.run()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
