"""``python -m services.simulator``: the 2-D physics simulator (lock-step by default)."""

from __future__ import annotations

import argparse

from services.simulator.node import SimulatorNode
from shared.bus import add_bus_arguments, setup_logging
from shared.runtime import Runtime
from shared.worlds import add_world_arguments, worlds_or_exit


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m services.simulator", description=__doc__)
    add_world_arguments(parser)
    parser.add_argument(
        "--realtime",
        action="store_true",
        help="tick every 0.1 s of wall time with the latest command "
        "(default: lock-step, one tick per command)",
    )
    parser.add_argument(
        "--max-sim-s",
        type=float,
        default=300.0,
        help="simulated-time budget of a trial, seconds (default 300)",
    )
    add_bus_arguments(parser)
    args = parser.parse_args(argv)
    setup_logging(args.log_level)
    if not args.max_sim_s > 0:
        parser.error(f"--max-sim-s must be positive, got {args.max_sim_s}")
    worlds = worlds_or_exit(args, "simulator")
    node = SimulatorNode(worlds, args.max_sim_s, realtime=args.realtime)
    node.log.info(
        "%s mode, budget %g s", "real-time" if args.realtime else "lock-step", args.max_sim_s
    )
    Runtime([node], args.router, args.zenoh_config, robots=args.robots).run()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
