"""``python -m services.planner``: the behaviour model on the bus.

``--local-grounding`` (off by default) lets the planner answer its grounding queries in its
own process when the reasoner does not: it hosts the graph file's ``reasoner`` node class for
that, and every trial that needed it says so in its end (``local_grounding``)."""

from __future__ import annotations

import argparse

from services.planner.node import PlannerNode
from shared.bus import add_bus_arguments, setup_logging
from shared.graph import load_graph
from shared.runtime import Runtime
from shared.worlds import add_world_arguments, worlds_or_exit


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m services.planner", description=__doc__)
    add_world_arguments(parser)
    parser.add_argument(
        "--local-grounding",
        action="store_true",
        help="ground in this process when the reasoner does not answer (marked in the record)",
    )
    add_bus_arguments(parser)
    args = parser.parse_args(argv)
    setup_logging(args.log_level)
    worlds = worlds_or_exit(args, "planner")
    local = None
    if args.local_grounding:
        reasoner = load_graph().node("reasoner").node_class()(worlds)
        local = reasoner.answer_ground
    Runtime([PlannerNode(worlds, local)], args.router, args.zenoh_config, robots=args.robots).run()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
