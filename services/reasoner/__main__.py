"""``python -m services.reasoner [TEXT]``: with TEXT print chunks, room, object and RDT chain
as JSON and exit; without TEXT run the reasoner service on the bus."""

from __future__ import annotations

import argparse
import json

from services.parser.chunker import chunk_text
from services.parser.vocabulary import Names
from services.reasoner.node import ReasonerNode
from services.reasoner.translator import Translator
from shared.bus import add_bus_arguments, setup_logging
from shared.codec import to_dict
from shared.runtime import Runtime
from shared.schema import Status
from shared.worlds import add_world_arguments, worlds_or_exit


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m services.reasoner", description=__doc__)
    parser.add_argument("text", nargs="?", help="a description to translate (omit to serve)")
    add_world_arguments(parser)
    add_bus_arguments(parser)
    args = parser.parse_args(argv)
    worlds = worlds_or_exit(args, "reasoner")
    world = worlds.load_default()
    if args.text is not None:
        chunks = chunk_text(args.text, Names.from_world(world))
        t = Translator(world).translate(chunks.chunks, args.text) if chunks.ok else None
        out = {
            "text": args.text,
            "chunks": [to_dict(c) for c in chunks.chunks],
            "status": t.status if t else Status.UNPARSEABLE,
            "message": t.message if t else chunks.message,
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
    Runtime([ReasonerNode(worlds)], args.router, args.zenoh_config).run()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
