"""The template corpus (paper, sections II.A and IV): ``python -m scenarios.corpus.generate``.

One description per scenario x instruction (how/where) x landmark (none/goal/path) x age
(older/younger) x addressee (robot/human), plus a few second path descriptions (``-alt``),
assembled from the phrasings in ``templates.yaml``; identical texts are kept once (as the
paper did: "some repetition across categories"), the dropped ids listed in ``duplicates``.

Any home: ``--world WORLD.yaml --out FILE.jsonl`` writes the corpus of that home (default:
the paper's home and ``fetch_corpus.jsonl``, with the paper's own examples); ``--homes DIR
--out DIR2`` writes ``DIR2/<home>.jsonl`` for every world file in DIR. Every description is
checked true in its home before it is written (``gold``, ``truth``); one the generator cannot
make true there is skipped and counted, never written wrong. The gold follows the chunker's
conventions (``scenarios/corpus/README.md``).
"""

from __future__ import annotations

import argparse
import sys
from collections import Counter
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from scenarios.corpus.assembly import TemplateError
from scenarios.corpus.generator import ADDRESSEES, AGES, Generator
from scenarios.corpus.records import CORPUS, PAPER, write_jsonl
from shared.errors import WorldFileError
from shared.world import World, load_world

TEMPLATES = Path(__file__).resolve().parent / "templates.yaml"
INSTRUCTIONS = ("how", "where")
LANDMARKS = ("none", "goal", "path")

__all__ = [
    "ADDRESSEES",
    "AGES",
    "INSTRUCTIONS",
    "LANDMARKS",
    "Corpus",
    "TemplateError",
    "generate",
    "generate_corpus",
    "generate_paper_examples",
    "load_templates",
    "main",
]


@dataclass(frozen=True, kw_only=True)
class Corpus:
    """The records of one home (identical texts once) and the descriptions skipped, each
    ``(id, why it could not be made true)``."""

    home: str
    records: tuple[dict[str, Any], ...]
    skipped: tuple[tuple[str, str], ...]


def load_templates(path: str | Path = TEMPLATES) -> dict[str, Any]:
    try:
        with open(path, encoding="utf-8") as f:
            data = yaml.safe_load(f)
    except (OSError, yaml.YAMLError) as exc:
        raise TemplateError(f"{path}: cannot be read: {exc}") from None
    if not isinstance(data, dict) or data.get("format") != "fetch-corpus-templates/1":
        raise TemplateError(f"{path}: not a fetch-corpus-templates/1 file")
    return data


def _conditions(g: Generator) -> list[tuple[str, str, str, str, str, dict[str, Any] | None]]:
    out: list[tuple[str, str, str, str, str, dict[str, Any] | None]] = []
    for s in g.w.scenarios:
        for ins in INSTRUCTIONS:
            for lm in LANDMARKS:
                for age in AGES:
                    for ad in ADDRESSEES:
                        out.append((s.id, ins, lm, age, ad, None))
        for alt in g.spec(s.id).data.get("alt", []):
            out.append(
                (s.id, alt["instruction"], "path", alt["age"], alt["addressee"], alt["path"])
            )
    return out


def generate_corpus(world: World | None = None, templates: dict[str, Any] | None = None) -> Corpus:
    """Every description of a home. Scenarios written by hand must be true as written (a
    false one raises TemplateError); a derived description that cannot be made true is
    skipped."""
    w = world or load_world()
    g = Generator(w, templates or load_templates())
    kept: dict[str, dict[str, Any]] = {}
    skipped: list[tuple[str, str]] = []
    for sid, ins, lm, age, ad, override in _conditions(g):
        try:
            r = g.record(sid, ins, lm, age, ad, path_override=override)
        except TemplateError as exc:
            if g.spec(sid).hand:
                raise
            skipped.append((f"{sid}-{ins}-{lm}-{age}-{ad}", str(exc)))
            continue
        if r["text"] in kept:
            kept[r["text"]].setdefault("duplicates", []).append(r["id"])
        else:
            kept[r["text"]] = r
    ids = Counter(r["id"] for r in kept.values())
    if ids and max(ids.values()) > 1:
        raise TemplateError(f"duplicate ids: {[i for i, n in ids.items() if n > 1]}")
    return Corpus(home=w.name, records=tuple(kept.values()), skipped=tuple(skipped))


def generate(
    world: World | None = None, templates: dict[str, Any] | None = None
) -> list[dict[str, Any]]:
    """All records, identical texts kept once (the first; the others in ``duplicates``)."""
    return list(generate_corpus(world, templates).records)


def generate_paper_examples(
    world: World | None = None, templates: dict[str, Any] | None = None
) -> list[dict[str, Any]]:
    """The paper's own examples (``paper.py``) with their gold (the paper's home only)."""
    from scenarios.corpus.paper import paper_examples  # paper.py builds on the generator

    return paper_examples(Generator(world or load_world(), templates or load_templates()))


def summary(corpus: Corpus) -> str:
    records = corpus.records
    lines = [f"{corpus.home}: {len(records)} unique descriptions, {len(corpus.skipped)} skipped"]
    by = Counter((r["instruction"], r["landmark"]) for r in records)
    lines.append("  " + ", ".join(f"{i}/{lm}: {n}" for (i, lm), n in sorted(by.items())))
    words = {
        ad: [len(r["text"].split()) for r in records if r["addressee"] == ad] for ad in ADDRESSEES
    }
    lines.append(
        "  mean words: " + ", ".join(f"{ad} {sum(w) / len(w):.1f}" for ad, w in words.items() if w)
    )
    amb = [r["id"] for r in records if r["gold"]["frame_ambiguous"]]
    lines.append(f"  frame-ambiguous: {len(amb)}: {', '.join(amb)}")
    dups = [(r["id"], r["duplicates"]) for r in records if "duplicates" in r]
    lines.append(
        f"  identical texts dropped: {sum(len(d) for _, d in dups)}: "
        + "; ".join(f"{d} = {k}" for k, ds in dups for d in ds)
    )
    why = Counter(reason.split(": ", 1)[-1].split(" at ")[0] for _, reason in corpus.skipped)
    for reason, n in why.most_common(5):
        lines.append(f"  skipped {n}: {reason}")
    return "\n".join(lines)


def world_files(directory: Path) -> list[Path]:
    return sorted(p for p in directory.iterdir() if p.suffix in (".yaml", ".yml") and p.is_file())


def _homes(src: Path, out: Path, templates: dict[str, Any], quiet: bool) -> int:
    files = world_files(src)
    if not files:
        print(f"error: no world files (*.yaml) in {src}", file=sys.stderr)
        return 1
    out.mkdir(parents=True, exist_ok=True)
    total, skipped = 0, 0
    for path in files:
        corpus = generate_corpus(load_world(path), templates)
        write_jsonl(out / f"{path.stem}.jsonl", list(corpus.records))
        total += len(corpus.records)
        skipped += len(corpus.skipped)
        if not quiet:
            print(summary(corpus), file=sys.stderr)
    if not quiet:
        print(
            f"wrote {len(files)} corpora to {out}: {total} descriptions, {skipped} skipped",
            file=sys.stderr,
        )
    return 0


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(
        prog="python -m scenarios.corpus.generate", description=__doc__.splitlines()[0]
    )
    ap.add_argument("--world", type=Path, help="world file (default: the paper's home)")
    ap.add_argument("--homes", type=Path, help="a folder of world files: one corpus each")
    ap.add_argument(
        "--out", type=Path, help="corpus JSONL file (with --homes: the folder) to write"
    )
    ap.add_argument(
        "--paper-out", type=Path, default=PAPER, help="JSONL file for the paper's own examples"
    )
    ap.add_argument("--templates", type=Path, default=TEMPLATES)
    ap.add_argument("--quiet", action="store_true", help="no summary on stderr")
    args = ap.parse_args(argv)
    try:
        templates = load_templates(args.templates)
        if args.homes is not None:
            if args.world is not None or args.out is None:
                ap.error("--homes needs --out DIR and no --world")
            return _homes(args.homes, args.out, templates, args.quiet)
        world = load_world(args.world) if args.world else load_world()
        corpus = generate_corpus(world, templates)
        paper = generate_paper_examples(world, templates) if args.world is None else []
    except (TemplateError, WorldFileError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 1
    out = args.out or CORPUS
    write_jsonl(out, list(corpus.records))
    if args.world is None:
        write_jsonl(args.paper_out, paper)
    if not args.quiet:
        also = f" and {args.paper_out} ({len(paper)} paper examples)" if args.world is None else ""
        print(f"wrote {out}{also}\n{summary(corpus)}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
