"""Assembling a description from its parts: the text, its gold chunk tree and meanings.

A description is a list of :class:`Part`: chunks (``type`` set) and the connective text
between them. The gold is written from the parts assembled, never by running the chunker;
it follows the chunker's conventions (``services/parser/chunker.py``, the corpus README).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Any

from scenarios.corpus.records import chunk

OBJ = "{obj}"
IS = "{is}"  # the object's copula: "is", or "are" for a plural object ("the keys are")
TARGET = "the target"
# a single-word preposition after the copula joins the object phrase ("the fork is in")
ABSORBED_PREPOSITIONS = {"in", "on", "at", "to", "by", "against", "along"}


class TemplateError(ValueError):
    """A description that cannot be made true, or a template file that is broken."""


@dataclass
class Part:
    """A piece of a description being built: a chunk (``type`` set) or connective text.

    Mutable on purpose: a pattern may prefix a verb to its first part or hang a part under
    the furniture phrase (``parent``) after it was made.
    """

    text: str
    type: str = ""
    key: str = ""
    parent: str = ""
    meaning: dict[str, Any] | None = None


def copula(phrase: str) -> str:
    """'are' after a plural noun phrase ("the keys", "my glasses"), else 'is'.

    English plural morphology, not a word list: the last word ends in -s but not in -ss,
    -us or -is ("the glass", "the cactus", "the tennis racket" stay singular), or in -sses.
    """
    last = phrase.split()[-1].lower() if phrase.split() else ""
    plural = last.endswith("sses") or (last.endswith("s") and not last.endswith(("ss", "us", "is")))
    return "are" if plural else "is"


def phrase_and_tail(s: str) -> tuple[str, str]:
    """'on your right[ as you walk in]' -> ('on your right', ' as you walk in')."""
    m = re.fullmatch(r"(.*?)(?:\[(.*)\])?", s)
    assert m is not None
    return m.group(1), m.group(2) or ""


def split_pattern(pattern: str) -> list[tuple[str, str]]:
    """'{0} and {1}. {goal}.' -> [('', '0'), (' and ', '1'), ('. ', 'goal'), ('.', '')]."""
    out, pos = [], 0
    for m in re.finditer(r"\{(\w+)\}", pattern):
        out.append((pattern[pos : m.start()], m.group(1)))
        pos = m.end()
    out.append((pattern[pos:], ""))
    return out


def under_furtp(parts: list[Part]) -> list[Part]:
    """Hang the chunks of ``parts`` under the furniture target phrase."""
    for p in parts:
        if p.type:
            p.parent = "furtp"
    return parts


_SENTENCE = re.compile(r"(^|[.!?]\s+)([a-z])")


def assemble(
    parts: list[Part], obj: str, sentence_case: bool = True
) -> tuple[str, list[dict[str, Any]], list[dict[str, Any]], tuple[int, int]]:
    """Text, chunk tree, meanings (pre-order) and the object phrase's span."""
    pieces: list[str] = []
    spans: list[tuple[int, int]] = []
    pos = 0
    obj_span = (-1, -1)
    for p in parts:
        text = p.text.replace(IS, copula(obj))
        if OBJ in text:
            k = text.index(OBJ)
            text = text.replace(OBJ, obj)
            obj_span = (pos + k, pos + k + len(obj))
        pieces.append(text)
        spans.append((pos, pos + len(text)))
        pos += len(text)
    full = "".join(pieces)
    if sentence_case:
        full = _SENTENCE.sub(lambda m: m.group(1) + m.group(2).upper(), full)
    nodes: dict[str, dict[str, Any]] = {}
    top: list[dict[str, Any]] = []
    order: list[tuple[dict[str, Any], Part]] = []
    for p, (s, e) in zip(parts, spans, strict=True):
        if not p.type:
            continue
        c = chunk(p.type, full[s:e], s, e)
        if p.key:
            nodes[p.key] = c
        (nodes[p.parent]["children"] if p.parent else top).append(c)
        order.append((c, p))
    # meanings in the pre-order of the tree
    meanings = []
    by_id = {id(c): p for c, p in order}

    def visit(cs: list[dict[str, Any]]) -> None:
        for c in cs:
            p = by_id[id(c)]
            meanings.append({"type": c["type"], "phrase": c["text"], **(p.meaning or {})})
            visit(c["children"])

    visit(top)
    return full, top, meanings, obj_span
