"""What a description says across its phrases, read before its nodes are built or after:
which item "it" is, a viewer imagined in a seat, a relation seen from another item, and
phrases that name a part or a room rather than a relation.

Pure functions over chunks and RDT nodes; the translator calls them
(``services/reasoner/translator.py``).
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import replace

from services.reasoner.dictionary import Dictionary, words
from shared.lexicon import Lexicon, load_lexicon
from shared.schema import Chunk, RdtNode

PROJECTIVE = ("front", "back", "left", "right")  # directions whose frame matters
# "of it", "behind it", "next to it": "it" as the ground of a relation; "its left side"
PRONOUN = re.compile(r"\b(?<!')it\b(?!')(?!\s*'s)")
ITS = re.compile(r"\bits\s+((?:[a-z]+-)?[a-z]+(?:\s+side|\s+end)?)")


def _imagined(lex: Lexicon) -> re.Pattern[str]:
    """A viewer imagined in a piece of furniture: "if you sat in the recliner", "if you were
    lying in bed" (the lexicon's verbs of posture)."""
    verbs = "|".join(sorted(lex.family("posture_verbs"), key=lambda v: (-len(v), v)))
    return re.compile(rf"\bif you(?: were| was)? (?:{verbs})\b[^,.;]*")


def reading(c: Chunk) -> str:
    """What the dictionary reads: the parser's cleaned words (spelling corrected, fillers
    dropped) when it sent them, else the chunk's text."""
    return c.norm or c.text


def names_room(c: Chunk, lex: Lexicon | None = None) -> bool:
    """ "go in the room with the tv", "the room that has the bed": furniture that tells the
    room, not a relation of the target."""
    ws = words(reading(c))
    holding = (lex or load_lexicon()).family("room_holding")
    return "room" in ws and bool(holding & set(ws[ws.index("room") :]))


def names_part(c: Chunk, lex: Lexicon | None = None) -> bool:
    """ "at the back of the couch", "along the front of the dresser": a named side of the
    item, its own whatever the viewpoint (not "in back of", "in front of": projective)."""
    ws = words(reading(c))
    named = (lex or load_lexicon()).family("named_sides")
    for i in range(len(ws) - 2):
        if ws[i] == "the" and ws[i + 1] in named and ws[i + 2] == "of":
            return i == 0 or ws[i - 1] != "in"
    return False


def _pronoun(text: str) -> bool:
    return bool(PRONOUN.search(text) or ITS.search(text))


def resolve_pronouns(
    seq: list[Chunk], target: str, furniture_in: Callable[[str], list[str]], d: Dictionary
) -> list[Chunk]:
    """ "along the back of it", "on its left-hand side", "right behind it": in a relation
    or region phrase naming no furniture, "it" is the furniture named last before it in
    the text (never the target itself: "the little table on its left" is left of
    something else). Such a phrase is then a furniture reference (FURRP) whose reading
    (``norm``) names the item; its text stays as said."""
    resolved: dict[int, Chunk] = {}
    last = ""
    for c in sorted(seq, key=lambda c: c.start):
        text = reading(c)
        names = furniture_in(text)
        if c.type in ("FURRP", "IRMRP") and not names and last and _pronoun(text):
            ref = f"the {last}"
            text = PRONOUN.sub(ref, ITS.sub(rf"the \1 of {ref}", text))
            if d.furniture_relation(text):
                resolved[id(c)] = replace(c, type="FURRP", norm=text)
        for n in names:
            if n != target:
                last = n
    return [resolved.get(id(c), c) for c in seq]


def imagined_viewer(
    nodes: list[RdtNode],
    text: str,
    furniture_in: Callable[[str], list[str]],
    lex: Lexicon | None = None,
) -> tuple[list[RdtNode], str]:
    """ "If you sat in the recliner, the statue would be on the table at your right hand":
    the viewer is imagined in that item, so "your right" is the item's own right (a
    furniture relation in its intrinsic frame), and "in the recliner" is no relation."""
    lex = lex or load_lexicon()
    m = _imagined(lex).search(text.lower()) if text else None
    names = furniture_in(m.group(0)) if m else []
    if not names:
        return nodes, ""
    seat = names[0]
    out = []
    for n in nodes:
        if n.reference == "ROBOT" and n.direction in PROJECTIVE:
            n = replace(n, reference="FURNITURE", reference_object=seat, frame="intrinsic")
        elif (
            n.reference == "FURNITURE"
            and n.reference_object == seat
            and words(n.phrase)[:1]
            and words(n.phrase)[0] in lex.family("seat_prepositions")
        ):
            continue  # "in the recliner": where the viewer sits
        out.append(n)
    return out, seat


def seen_from(nodes: list[RdtNode], d: Dictionary) -> list[RdtNode]:
    """ "on the other side of the bed from the dresser": a relation followed by "from
    <item>" alone is seen from that item (relative frame, viewer the item)."""
    out: list[RdtNode] = []
    for n in nodes:
        prev = out[-1] if out else None
        ws = words(n.phrase)
        if (
            prev is not None
            and n.reference == "FURNITURE"
            and ws[:1] == ["from"]
            and not d.furniture_relation(n.phrase)
            and prev.reference == "FURNITURE"
            and prev.direction in PROJECTIVE
        ):
            out[-1] = replace(prev, frame="relative", viewer_object=n.reference_object)
            continue
        out.append(n)
    return out
