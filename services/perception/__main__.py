"""``python -m services.perception [--world FILE] [--homes DIR] [--router ...]``.

The perception oracle: publishes ``percepts`` for every ``odom`` tick and the
``trial/snapshot`` (which decides success) for every ``trial/end``; serves until SIGTERM.
"""

from __future__ import annotations

import argparse

from services.perception.node import PerceptionNode
from shared.bus import add_bus_arguments, setup_logging
from shared.runtime import Runtime
from shared.worlds import add_world_arguments, worlds_or_exit


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m services.perception", description=__doc__)
    add_world_arguments(parser)
    add_bus_arguments(parser)
    args = parser.parse_args(argv)
    setup_logging(args.log_level)
    worlds = worlds_or_exit(args, "perception")
    Runtime([PerceptionNode(worlds)], args.router, args.zenoh_config, robots=args.robots).run()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
