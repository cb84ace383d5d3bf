"""Notes of a translation: what a person should know about the phrases the dictionary read
loosely or not at all ("'in the corner' not understood: ignored"), never dropped silently."""

from __future__ import annotations

from services.reasoner import discourse
from services.reasoner.dictionary import words
from services.reasoner.discourse import reading
from services.reasoner.home import Home
from services.reasoner.nodes import introduces
from services.reasoner.routes import a_way_in, entering
from shared.schema import Chunk, RdtNode


def _furniture_note(home: Home, c: Chunk, rel: tuple[str, str] | None, viewers: set[str]) -> str:
    text = reading(c)
    if words(text)[:1] == ["from"] and set(home.furniture_in(text)) & viewers:
        return f"'{c.text}': the relation before it is seen from there"
    if not home.furniture_in(text):
        return f"'{c.text}' names no furniture of this home: ignored"
    if not rel and introduces(home, text):
        return f"'{c.text}' introduces an item: no relation to it"
    if discourse.names_room(c, home.lex):
        return f"'{c.text}' tells the room by what it holds"
    if not rel:
        return f"'{c.text}': relation not in the dictionary, read as near it"
    return ""


def _region_note(home: Home, c: Chunk) -> str:
    text = reading(c)
    if entering(home, words(text)):
        return ""  # "go in", "step inside": the entering itself
    if home.d.stated_frame(text):
        return f"'{c.text}' states the viewpoint"
    if a_way_in(home, text):
        return ""  # the door the room was chosen by
    return f"'{c.text}' not understood: ignored"


def notes(home: Home, seq: list[Chunk], nodes: list[RdtNode]) -> list[str]:
    """What a person should know about phrases the dictionary could not fully read."""
    used = {n.phrase for n in nodes}
    viewers = {n.viewer_object for n in nodes if n.viewer_object}
    out = []
    for c in seq:
        rel = home.d.furniture_relation(reading(c)) if c.type == "FURRP" else None
        if c.type in ("FURRP", "IRMRP") and home.d.negated(reading(c), rel[1] if rel else ""):
            note = f"'{c.text}' is negated: it states no constraint, ignored"
        elif c.type == "FURRP":
            note = _furniture_note(home, c, rel, viewers)
        elif c.type == "IRMRP" and c.text not in used:
            note = _region_note(home, c)
        else:
            note = ""
        if note:
            out.append(note)
    return out
