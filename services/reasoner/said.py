"""The order in which a description's words were said: a chunk tree gathers children from
anywhere in the text, so what comes next is read from the chunks' positions."""

from __future__ import annotations

import re

from shared.schema import Chunk

SENTENCE_MARKS = re.compile(r"[.;!?]")


def said_after(c: Chunk, seq: list[Chunk]) -> Chunk | None:
    """The chunk said next after ``c`` (the first to start at or after its end), or None."""
    return min((d for d in seq if d.start >= c.end), key=lambda d: d.start, default=None)


def sentence_before(c: Chunk, text: str) -> str:
    """The words of ``c``'s sentence said before it (from the last sentence mark)."""
    return SENTENCE_MARKS.split(text[: c.start])[-1]
