"""``python -m services.reasoner``: the reasoner node on the bus.

``python -m services.parser "TEXT" | python -m services.reasoner --translate -`` translates
the parser's chunk tree (JSON, from a file or ``-`` for stdin) and prints the room, object,
target and RDT chain as JSON, then exits (1 when the description cannot be grounded)."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from services.reasoner.node import ReasonerNode
from services.reasoner.translator import Translator
from shared.bus import add_bus_arguments, setup_logging
from shared.codec import from_dict, to_dict
from shared.errors import DecodeError
from shared.runtime import Runtime
from shared.schema import Chunk, Status
from shared.worlds import add_world_arguments, worlds_or_exit


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m services.reasoner", description=__doc__)
    parser.add_argument(
        "--translate",
        metavar="FILE",
        default=None,
        help="translate the chunk tree JSON of `python -m services.parser` ('-': stdin) and exit",
    )
    add_world_arguments(parser)
    add_bus_arguments(parser)
    args = parser.parse_args(argv)
    worlds = worlds_or_exit(args, "reasoner")
    world = worlds.load_default()
    if args.translate is not None:
        try:
            raw = sys.stdin.read() if args.translate == "-" else Path(args.translate).read_text()
            tree = json.loads(raw)
            text = str(tree["text"])
            chunks = [from_dict(Chunk, c, "chunks") for c in tree["chunks"]]
        except (OSError, ValueError, KeyError, TypeError, DecodeError) as exc:
            print(f"reasoner: error: not a chunk tree of the parser: {exc}", file=sys.stderr)
            return 2
        ok = bool(tree.get("ok", True)) and bool(chunks)
        t = Translator(world).translate(chunks, text) if ok else None
        out = {
            "text": text,
            "status": t.status if t else Status.UNPARSEABLE,
            "message": t.message if t else str(tree.get("message", "")),
            "instruction_kind": t.instruction_kind if t else "",
            "room": t.room if t else "",
            "target": t.target if t else "",
            "object": t.object if t else "",
            "nodes": [to_dict(n) for n in t.nodes] if t else [],
            "sources": t.sources if t else [],
            "notes": t.notes if t else [],
        }
        print(json.dumps(out, indent=1))
        return 0 if t and t.status == Status.RUNNING else 1
    setup_logging(args.log_level)
    Runtime([ReasonerNode(worlds)], args.router, args.zenoh_config, robots=args.robots).run()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
