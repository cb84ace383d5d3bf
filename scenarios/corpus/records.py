"""Reading and writing corpus records (JSON Lines), and walking their gold chunk trees.

A gold chunk is ``{"type", "text", "start", "end", "children"}`` with ``start``/``end``
character offsets into the record's text; the tree is a list of top-level chunks.
"""

from __future__ import annotations

import json
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import yaml

CHUNK_TYPES = ("ORMTP", "ORMRP", "FURTP", "FURRP", "OBTP", "OBRP", "IRMRP")
# the chunker's nesting: references sit under the target they qualify
PARENT_OF = {"ORMRP": "ORMTP", "FURRP": "FURTP", "IRMRP": "FURTP", "OBRP": "OBTP"}

HERE = Path(__file__).resolve().parent
CORPUS = HERE / "fetch_corpus.jsonl"
NOISY = HERE / "fetch_corpus_noisy.jsonl"
PAPER = HERE / "paper_examples.jsonl"


def read_jsonl(path: str | Path) -> list[dict[str, Any]]:
    with open(path, encoding="utf-8") as f:
        return [json.loads(line) for line in f if line.strip()]


def dumps(record: dict[str, Any]) -> str:
    """One record as one line: stable key order as built, UTF-8, no spaces to spare."""
    return json.dumps(record, ensure_ascii=False, separators=(", ", ": "))


def write_jsonl(path: str | Path, records: list[dict[str, Any]]) -> None:
    with open(path, "w", encoding="utf-8", newline="\n") as f:
        for r in records:
            f.write(dumps(r) + "\n")


def preorder(chunks: list[dict[str, Any]]) -> Iterator[dict[str, Any]]:
    for c in chunks:
        yield c
        yield from preorder(c.get("children", []))


def with_parents(
    chunks: list[dict[str, Any]], parent: dict[str, Any] | None = None
) -> Iterator[tuple[dict[str, Any], dict[str, Any] | None]]:
    for c in chunks:
        yield c, parent
        yield from with_parents(c.get("children", []), c)


def chunk(
    type_: str, text: str, start: int, end: int, children: list[dict[str, Any]] | None = None
) -> dict[str, Any]:
    return {"type": type_, "text": text, "start": start, "end": end, "children": children or []}


def read_word_file(path: Path, fmt: str) -> dict[str, Any]:
    """A YAML word file of the corpus tools, checked to be of format ``fmt``."""
    with open(path, encoding="utf-8") as f:
        data = yaml.safe_load(f)
    if not isinstance(data, dict) or data.get("format") != fmt:
        raise ValueError(f"{path}: not a {fmt} file")
    return data
