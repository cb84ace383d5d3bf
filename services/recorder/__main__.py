"""``python -m services.recorder [--out-dir results/recordings] [--world FILE]``.

Records every ``fetch/**`` sample into one Rerun ``.rrd`` file per trial (see
``services/recorder/README.md``) until SIGTERM / SIGINT. ``--namespace replay`` records
the keys of that namespace only (``replay/fetch/**`` on the wire), as replay publishes them.
"""

from __future__ import annotations

import argparse
import sys

from services.recorder.node import RecorderNode
from services.recorder.rerun_log import Recorder
from shared import keys
from shared.bus import add_bus_arguments, setup_logging
from shared.runtime import Runtime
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
        "--namespace",
        default="",
        help="record this Zenoh namespace instead of the live keys (e.g. replay)",
    )
    add_bus_arguments(parser)
    args = parser.parse_args(argv)
    try:
        namespace = keys.namespace(args.namespace) if args.namespace else None
    except ValueError as exc:
        print(f"recorder: error: {exc}", file=sys.stderr)
        return 2
    worlds = worlds_or_exit(args, "recorder")
    setup_logging(args.log_level)
    recorder = Recorder(
        args.out_dir, worlds.load_default(), sparse=not args.every_tick, worlds=worlds
    )
    Runtime(
        [RecorderNode(recorder)],
        args.router,
        args.zenoh_config,
        namespace=namespace,
        robots=args.robots,
    ).run()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
