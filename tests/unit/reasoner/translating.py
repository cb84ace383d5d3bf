"""What the reasoner's translator makes of a description, chunked by the parser: the helper
the translator's tests share (one translator per home, built once)."""

from __future__ import annotations

from services.parser.chunker import chunk_text
from services.parser.vocabulary import Names
from services.reasoner.translator import Translation, Translator
from shared.world import World, load_world

PAPER_HOME = load_world()
_TRANSLATORS: dict[int, tuple[Names, Translator]] = {}


def translate(text: str, world: World = PAPER_HOME) -> Translation:
    """The translation of ``text`` in ``world`` (the paper's home unless told); the text
    must chunk."""
    if id(world) not in _TRANSLATORS:
        _TRANSLATORS[id(world)] = (Names.from_world(world), Translator(world))
    names, translator = _TRANSLATORS[id(world)]
    r = chunk_text(text, names)
    assert r.ok, r.message
    return translator.translate(r.chunks, text)
