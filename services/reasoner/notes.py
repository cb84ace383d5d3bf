"""Notes of a translation: what a person should know about the phrases the dictionary read
loosely or not at all ("'in the corner' not understood: ignored"), never dropped silently.
Read from each chunk's typed phrase (``Home.phrase``)."""

from __future__ import annotations

from services.reasoner.home import Home
from shared.schema import Chunk, Phrase, RdtNode


def _furniture_note(c: Chunk, p: Phrase, viewers: set[str], target: str) -> str:
    if p.from_item and set(p.furniture) & viewers:
        return f"'{c.text}': the relation before it is seen from there"
    if not p.furniture:
        return f"'{c.text}' names no furniture of this home: ignored"
    if not p.relation and p.introduces:
        return f"'{c.text}' introduces an item: no relation to it"
    if p.names_room:
        return f"'{c.text}' tells the room by what it holds"
    if not p.relation and p.furniture[0] == target:
        return f"'{c.text}' names the support again: no relation"
    if not p.relation:
        return f"'{c.text}': relation not in the dictionary, read as near it"
    return ""


def _region_note(c: Chunk, p: Phrase) -> str:
    if p.entering:
        return ""  # "go in", "step inside": the entering itself
    if p.frame:
        return f"'{c.text}' states the viewpoint"
    if p.way_in:
        return ""  # the door the room was chosen by
    return f"'{c.text}' not understood: ignored"


def notes(home: Home, seq: list[Chunk], nodes: list[RdtNode], target: str = "") -> list[str]:
    """What a person should know about phrases the dictionary could not fully read;
    ``target``: the support's name."""
    used = {n.phrase for n in nodes}
    viewers = {n.viewer_object for n in nodes if n.viewer_object}
    out = []
    for c in seq:
        p = home.phrase(c)
        negated = p.relation_negated if c.type == "FURRP" or p.room_place else p.negated
        if c.type in ("FURRP", "IRMRP") and negated and c.text in used:
            note = f"'{c.text}' is negated: read as away from it"
        elif c.type in ("FURRP", "IRMRP") and negated:
            note = f"'{c.text}' is negated: it states no constraint, ignored"
        elif c.type == "FURRP":
            note = _furniture_note(c, p, viewers, target)
        elif c.type == "IRMRP" and c.text not in used:
            note = _region_note(c, p)
        else:
            note = ""
        if note:
            out.append(note)
    return out
