"""``python -m services.parser [TEXT] [--pretty]``.

With TEXT, chunk it and print the chunk tree as JSON (``--pretty``: an indented, readable
tree) and exit; without TEXT, run the parser service on the bus.
"""

from __future__ import annotations

import argparse
import json

from services.parser.chunker import chunk_text
from services.parser.node import ParserNode
from services.parser.vocabulary import Names
from shared.bus import add_bus_arguments, setup_logging
from shared.codec import to_dict
from shared.runtime import Runtime
from shared.worlds import add_world_arguments, worlds_or_exit


def _pretty(chunks, depth: int = 0) -> list[str]:
    lines = []
    for c in chunks:
        lines.append(f"{'  ' * depth}{c.type:6s} {c.text!r}  [{c.start}:{c.end}]")
        lines.extend(_pretty(c.children, depth + 1))
    return lines


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m services.parser",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("text", nargs="?", help="a description to chunk (omit to serve)")
    parser.add_argument("--pretty", action="store_true", help="readable indented tree")
    add_world_arguments(parser)
    parser.add_argument(
        "--scenario",
        default="",
        help="scenario of the default home for an instruction that names none (plain text)",
    )
    add_bus_arguments(parser)
    args = parser.parse_args(argv)
    worlds = worlds_or_exit(args, "parser")
    world = worlds.load_default()
    if args.scenario and args.scenario not in {s.id for s in world.scenarios}:
        known = ", ".join(s.id for s in world.scenarios)
        parser.error(f"unknown scenario {args.scenario!r} of {worlds.default} (known: {known})")
    if args.text is not None:
        result = chunk_text(args.text, Names.from_world(world))
        if args.pretty:
            print("\n".join(_pretty(result.chunks)) or "(no chunks)")
            print(f"status: {'ok' if result.ok else 'unparseable'} ({result.message})")
        else:
            print(
                json.dumps(
                    {
                        "text": args.text,
                        "ok": result.ok,
                        "message": result.message,
                        "chunks": [to_dict(c) for c in result.chunks],
                    },
                    indent=1,
                )
            )
        return 0 if result.ok else 1
    setup_logging(args.log_level)
    Runtime(
        [ParserNode(worlds, args.scenario)], args.router, args.zenoh_config, robots=args.robots
    ).run()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
