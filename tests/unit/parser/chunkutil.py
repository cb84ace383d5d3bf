"""Helpers the chunker's rule tests share: chunk a text with the world's names and list its
chunks flat, in pre-order."""

from __future__ import annotations

from services.parser import vocabulary as V
from services.parser.chunker import chunk_text
from services.parser.phrases import clauses, phrases
from services.parser.tokens import clean, mark_mentions, tokenize
from shared.world import load_world

NAMES = V.Names.from_world(load_world())


def flat(chunks, depth=0):
    """(depth, type, text, norm) of every chunk, in pre-order."""
    out = []
    for c in chunks:
        out.append((depth, c.type, c.text, c.norm))
        out.extend(flat(c.children, depth + 1))
    return out


def chunk_objects(text, names=NAMES):
    """Every chunk of ``text`` and its children (one level); the text must chunk."""
    result = chunk_text(text, names)
    assert result.ok, result.message
    return [d for c in result.chunks for d in (c, *c.children)]


def parsed(text):
    r = chunk_text(text, NAMES)
    assert r.ok, r.message
    return flat(r.chunks)


def tree(text):
    """(depth, type, text) of every chunk; the text must chunk."""
    return [(d, t, x) for d, t, x, _ in parsed(text)]


def chunks(text):
    """(type, text) of every chunk; the text must chunk."""
    return [(t, x) for _, t, x, _ in parsed(text)]


def read(text):
    """(type, text, norm) of every chunk; the text must chunk."""
    return [(t, x, n) for _, t, x, n in parsed(text)]


def cleaned(text):
    """The tokens the rules read."""
    return clean(tokenize(text), NAMES)


def marked(text):
    """The tokens the rules read, with the world's names marked."""
    toks = clean(tokenize(text), NAMES)
    mark_mentions(toks, NAMES)
    return toks


def phrases_of(text):
    """The phrases of a one-clause text, before any join (fresh ones on every call)."""
    (clause,) = clauses(marked(text))
    return phrases(clause.toks)
