"""``python -m services.experiment.grounding_eval``: grounding with perfect perception.

For every corpus description: translate its chunks (gold chunks, and the parser's), perceive
every furniture item of the gold room at once, and rank the candidates from the pose
entering the room (for a dynamic description, from the pose its moves lead to, walked on
the known map). Reports the share whose gold target furniture ranks first in the intrinsic
frame only, in the relative frame only, and with the ambiguity flag handled by trying both
frames' choices; whether the frame-ambiguous descriptions are flagged; and whether the
reasoner calls a tie where the description fits several items.

The descriptions fall in three classes, from the corpus's truth conditions
(``scenarios/corpus/truth.py``), never from the reasoner:

- **unambiguous**: not frame-ambiguous, and the whole description fits one item of the room
  (``gold.referents``). The gold must rank first.
- **fits several items**: not frame-ambiguous, but every statement holds for several items
  ("against the back wall" of a room with two tables along it; "you'll find it ahead").
  First means the reasoner's graded preference agrees with the speaker's item; a tie that
  includes it is a fair answer (only looking can choose).
- **frame-ambiguous**: a relation true in the frame meant and false in the other. Among
  them, *misleading* ones fit another item when read in the other frame
  (``gold.other_frame_referents``): those must be flagged. Where the other frame fits no
  item, both frames rightly choose the same one.
"""

from __future__ import annotations

import argparse
import json
import sys
from dataclasses import dataclass
from pathlib import Path

from scenarios.corpus.records import read_jsonl
from services.parser.chunker import chunk_text
from services.parser.vocabulary import Names
from services.reasoner.grounding import ground
from services.reasoner.translator import Translation, Translator
from shared.codec import from_dict
from shared.grounding import matches
from shared.moves import predict_pose
from shared.occupancy import world_grid
from shared.schema import Chunk, FurniturePercept, Pose, Status
from shared.world import World, load_world

CORPUS_DIR = Path(__file__).resolve().parents[2] / "scenarios" / "corpus"
CORPUS = CORPUS_DIR / "fetch_corpus.jsonl"
NOISY = CORPUS_DIR / "fetch_corpus_noisy.jsonl"  # one noisy variant per record, same gold


def percepts_of(world: World, room_id: str) -> list[FurniturePercept]:
    return [
        FurniturePercept(
            id=f.id,
            category=f.category,
            names=list(f.names),
            table_like=f.table_like,
            has_top=f.has_top,
            center_x_m=f.center_m[0],
            center_y_m=f.center_m[1],
            size_x_m=f.size_m[0],
            size_y_m=f.size_m[1],
            height_m=f.height_m,
            front_yaw_rad=f.front_yaw_rad,
            bearing_rad=0.0,
            range_m=0.0,
        )
        for f in world.furniture
        if f.room == room_id
    ]


def walk(world: World, t: Translation, start: Pose) -> Pose:
    """The pose a dynamic description's moves lead to, on the map with every item known."""
    grid = world_grid(world, inflation_m=world.robot.radius_m + 0.1, furniture=True)
    items = percepts_of(world, t.room)

    def locate(name: str) -> tuple[float, float] | None:
        found = [(f.center_x_m, f.center_y_m) for f in items if matches(f, name)]
        return found[0] if found else None

    x, y, yaw = predict_pose(
        t.nodes, start.x_m, start.y_m, start.yaw_rad, world.room(t.room), grid.free, locate=locate
    )
    return Pose(x_m=x, y_m=y, yaw_rad=yaw)


UNAMBIGUOUS, SEVERAL, FRAME = "unambiguous", "fits several items", "frame-ambiguous"


def kind_of(gold: dict) -> str:
    if gold.get("frame_ambiguous"):
        return FRAME
    return UNAMBIGUOUS if len(gold.get("referents") or [gold["furniture"]]) == 1 else SEVERAL


def misleading(gold: dict) -> bool:
    """Read in the other frame, the description fits some item it does not fit as meant."""
    other = set(gold.get("other_frame_referents") or [])
    return bool(gold.get("frame_ambiguous")) and bool(other - set(gold.get("referents") or []))


@dataclass(frozen=True, kw_only=True)
class Outcome:
    id: str
    kind: str  # UNAMBIGUOUS, SEVERAL or FRAME (the corpus's classes)
    misleading: bool  # frame-ambiguous, and the other frame fits another item
    status: str
    room_ok: bool
    intrinsic_ok: bool = False
    relative_ok: bool = False
    flagged: bool = False
    both_ok: bool = False
    tied_ok: bool = False  # the gold is among the items the reasoner ties with the best
    tie_called: bool = False  # the reasoner ties several items


def _strict_top(ranked: list) -> str:
    """The best candidate's id, or "" when another scores exactly as much (a coin toss the
    ranking's order would hide)."""
    if not ranked:
        return ""
    if len(ranked) > 1 and ranked[1].score >= ranked[0].score - 1e-9:
        return ""
    return ranked[0].id


def evaluate(
    world: World, record: dict, translator: Translator, names: Names, parsed: bool
) -> Outcome:
    gold = record["gold"]
    if parsed:
        result = chunk_text(record["text"], names)
        chunks = result.chunks
    else:
        chunks = [from_dict(Chunk, c, "gold") for c in gold["chunks"]]
    t = translator.translate(chunks, record["text"])
    kind, mis = kind_of(gold), misleading(gold)
    if t.status != Status.RUNNING or t.room != gold["room"]:
        return Outcome(
            id=record["id"],
            kind=kind,
            misleading=mis,
            status=t.status,
            room_ok=t.room == gold["room"],
        )
    entry = world.entry_pose(t.room)
    current = walk(world, t, entry) if t.instruction_kind == "dynamic" else None
    room = world.room(t.room)
    g = ground(t.target, t.nodes, percepts_of(world, t.room), entry, room.bounds, current)
    top_i, top_r = _strict_top(g.ranked("intrinsic")), _strict_top(g.ranked("relative"))
    target = gold["furniture"]
    both = target in {top_i, top_r} if g.ambiguous else top_i == target
    frames = ("intrinsic", "relative") if g.ambiguous else ("intrinsic",)
    tied = {cid for fr in frames for cid in g.tied(fr)}
    return Outcome(
        id=record["id"],
        kind=kind,
        misleading=mis,
        status=t.status,
        room_ok=True,
        intrinsic_ok=top_i == target,
        relative_ok=top_r == target,
        flagged=g.ambiguous,
        both_ok=both,
        tied_ok=both or target in tied,
        tie_called=len(tied) > len({top_i, top_r} if g.ambiguous else {top_i}),
    )


def report(outcomes: list[Outcome], label: str) -> list[str]:
    def share(sel: list[Outcome], attr: str) -> str:
        if not sel:
            return "-"
        k = sum(getattr(o, attr) for o in sel)
        return f"{100.0 * k / len(sel):.1f}% ({k}/{len(sel)})"

    classes = [(k, [o for o in outcomes if o.kind == k]) for k in (UNAMBIGUOUS, SEVERAL, FRAME)]
    lines = [
        f"## {label}\n",
        "| descriptions | room right | intrinsic only | relative only | "
        "both frames when flagged | first or tied | tie called | flagged |",
        "|---|---|---|---|---|---|---|---|",
    ]
    misled = [o for o in outcomes if o.misleading]
    rows = [*classes, ("frame-ambiguous, misleading", misled), ("all", outcomes)]
    for name, sel in rows:
        lines.append(
            f"| {name} ({len(sel)}) | {share(sel, 'room_ok')} | "
            f"{share(sel, 'intrinsic_ok')} | {share(sel, 'relative_ok')} | "
            f"{share(sel, 'both_ok')} | {share(sel, 'tied_ok')} | "
            f"{share(sel, 'tie_called')} | {share(sel, 'flagged')} |"
        )
    misses = [o for o in outcomes if not o.both_ok]
    if misses:
        lines.append(
            "\nNot first (with both frames tried): "
            + ", ".join(
                f"{o.id} ({o.kind}"
                f"{', tied with another item' if o.tied_ok else ''}"
                f"{'' if o.room_ok else ', wrong room'})"
                for o in misses
            )
        )
    unflagged = [o for o in outcomes if o.kind == FRAME and not o.flagged]
    if unflagged:
        lines.append(
            "\nFrame-ambiguous but not flagged (both frames pick the same item): "
            + ", ".join(f"{o.id}{' (misleading)' if o.misleading else ''}" for o in unflagged)
        )
    return lines + [""]


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(
        prog="python -m services.experiment.grounding_eval", description=__doc__
    )
    p.add_argument("--corpus", type=Path, default=CORPUS)
    p.add_argument(
        "--noisy", type=Path, default=NOISY, help="noisy variants, chunked by the parser"
    )
    p.add_argument("--json", type=Path, default=None, help="also write the outcomes here")
    args = p.parse_args(argv)
    world = load_world()
    translator, names = Translator(world), Names.from_world(world)
    records = read_jsonl(args.corpus)
    noisy = read_jsonl(args.noisy) if args.noisy and args.noisy.exists() else []
    lines = ["# Grounding with perfect perception of the gold room's furniture\n"]
    out = {}
    runs = [
        (records, False, "gold chunks"),
        (records, True, "chunks from the parser"),
        (noisy, True, "noisy texts, chunks from the parser"),
    ]
    for recs, parsed, label in runs:
        if not recs:
            continue
        outcomes = [evaluate(world, r, translator, names, parsed) for r in recs]
        out[label] = [o.__dict__ for o in outcomes]
        lines += report(outcomes, label)
    print("\n".join(lines))
    if args.json:
        args.json.write_text(json.dumps(out, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
