"""What a description says across its phrases, read before its nodes are built or after:
which item "it" is, a viewer imagined in a seat, and a relation seen from another item.

Pure functions over chunks and RDT nodes; the translator calls them
(``services/reasoner/translator.py``).
"""

from __future__ import annotations

import re
from collections.abc import Callable, Mapping
from dataclasses import replace

from services.reasoner.home import Home, reading
from services.reasoner.said import said_after
from shared.lexicon import Lexicon, load_lexicon
from shared.phrase_reader import PROJECTIVE
from shared.schema import Chunk, Phrase, RdtNode

__all__ = [
    "PROJECTIVE",
    "imagined_viewer",
    "reading",
    "resolve_pronouns",
    "seen_from",
    "said_support",
]

# "of it", "behind it", "next to it": "it" as the ground of a relation; "its left side"
PRONOUN = re.compile(r"\b(?<!')it\b(?!')(?!\s*'s)")
ITS = re.compile(r"\bits\s+((?:[a-z]+-)?[a-z]+(?:\s+side|\s+end)?)")


def _imagined(lex: Lexicon) -> re.Pattern[str]:
    """A viewer imagined in a piece of furniture: "if you sat in the recliner", "if you were
    lying in bed" (the lexicon's verbs of posture)."""
    verbs = "|".join(sorted(lex.family("posture_verbs"), key=lambda v: (-len(v), v)))
    return re.compile(rf"\bif you(?: were| was)? (?:{verbs})\b[^,.;]*")


def _pronoun(text: str) -> bool:
    return bool(PRONOUN.search(text) or ITS.search(text))


def resolve_pronouns(
    seq: list[Chunk], target: str, home: Home, on_part_of: Chunk | None = None
) -> list[Chunk]:
    """ "along the back of it", "on its left-hand side", "right behind it": in a relation
    or region phrase naming no furniture, "it" is the furniture named last before it in
    the text (never the target itself: "the little table on its left" is left of
    something else). Such a phrase is then a furniture reference (FURRP) whose reading
    (``norm``) names the item, and whose typed phrase is that reading's; its text stays as
    said. ``on_part_of``: the object's phrase when the object is said to be on a part of
    its support ("the case is at its far end"): that part is the support's, no reference."""
    resolved: dict[int, Chunk] = {}
    last = ""
    part = _said_part(seq, on_part_of) if on_part_of is not None else None
    for c in sorted(seq, key=lambda c: c.start):
        if c is part:
            continue
        names = home.phrase(c).furniture
        text = reading(c)
        if c.type in ("FURRP", "IRMRP") and not names and last and _pronoun(text):
            ref = f"the {last}"
            text = PRONOUN.sub(ref, ITS.sub(rf"the \1 of {ref}", text))
            phrase = home.reader.read(text, "FURRP")  # words rewritten here: read again
            if phrase.relation:
                resolved[id(c)] = replace(c, type="FURRP", norm=text, phrase=phrase)
        for n in names:
            if n != target:
                last = n
    return [resolved.get(id(c), c) for c in seq if c is not part]


def _said_part(seq: list[Chunk], obj: Chunk) -> Chunk | None:
    """The chunk right after the object's phrase when it names a part of "its" support."""
    after = [c for c in seq if c.start >= obj.end]
    nxt = min(after, key=lambda c: c.start, default=None)
    return nxt if nxt is not None and ITS.match(reading(nxt)) else None


def said_support(obj: Chunk, seq: list[Chunk], text: str, home: Home) -> str:
    """The item the object is said to be on, when its phrase ends in a support preposition
    ("the keys are on"): the furniture phrase right after it ("... the worktop"), or, when
    the words after it are a pronoun ("the mug's on that", "on top of it", "on its left
    end") or none ("the mug is on top."), or a part of one ("on the end closest to you"),
    the item named last before
    it (not one passed on the way). "" when the description does not say so."""
    lex = home.lex
    supports = lex.family("support_prepositions")
    pronouns = lex.family("anaphors") | lex.family("anaphoric_places")
    words = reading(obj).lower().split()
    if not words or words[-1] not in supports or not text:
        return ""
    sentence = re.split(r"[.;!?]", text[obj.end :], maxsplit=1)[0]
    said = re.findall(r"[a-z']+", sentence.lower())
    after = [w for w in said[:4] if w not in supports and w != "of"]  # "on top of it"
    # "... on top of it", "... is on top.", "... on its right-hand end"
    if not after or after[0] in pronouns | lex.family("item_possessives"):
        return _antecedent(obj, seq, text, home)
    nxt = said_after(obj, seq)
    if (
        nxt is not None
        and not text[obj.end : nxt.start].strip(" ,")
        and nxt.type in ("FURTP", "FURRP")
        and home.phrase(nxt).furniture
    ):  # "... the side table": a name, even one that opens with a part word
        return "" if home.phrase(nxt).passing else home.phrase(nxt).furniture[0]
    # "the purse is on the end closest to you": a part of the item named before
    bare = [w for w in said if w not in lex.family("determiners")]
    if bare and bare[0] in lex.family("place_parts") and bare[1:2] != ["of"]:
        return _antecedent(obj, seq, text, home)
    return ""


def _antecedent(obj: Chunk, seq: list[Chunk], text: str, home: Home) -> str:
    """The item "it"/"that" stands for in "the keys are on top of it": of the items named
    before, one that can hold things (not one passed on the way, nor one that only tells
    another apart: "the one with the chair in front of it", nor the reference of a relation:
    "the small table before the dresser"), the last one described ("the chest of drawers is
    on your left") or else the last one named."""
    lex = home.lex
    subjects = lex.family("subject_verbs")
    named: list[tuple[str, bool]] = []
    for d in sorted(seq, key=lambda d: d.start):
        p = home.phrase(d)
        if d.start >= obj.start or not p.furniture or p.passing:
            continue
        if home.tells_apart(d, text):
            continue
        words = reading(d).lower().split()
        # "the chest of drawers is on your left", "the nightstand is there": its copula
        described = p.introduces or any(w in subjects for w in words[1:])
        if d.type == "FURRP" and p.relation and not described:
            continue  # "before the dresser": the reference of a relation
        for n in p.furniture:
            if home.holds_things(n):
                named.append((n, described))
    told = [n for n, described in named if described]
    return (told or [n for n, _ in named] or [""])[-1]


def imagined_viewer(
    nodes: list[RdtNode],
    text: str,
    furniture_in: Callable[[str], list[str]],
    phrases: Mapping[str, Phrase],
    lex: Lexicon | None = None,
) -> tuple[list[RdtNode], str]:
    """ "If you sat in the recliner, the statue would be on the table at your right hand":
    the viewer is imagined in that item, so "your right" is the item's own right (a
    furniture relation in its intrinsic frame), and "in the recliner" is no relation.
    ``phrases``: the typed phrase of each node's chunk, by the chunk's text."""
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
        elif n.reference == "FURNITURE" and n.reference_object == seat and _of(n, phrases).seat:
            continue  # "in the recliner": where the viewer sits
        out.append(n)
    return out, seat


def _of(n: RdtNode, phrases: Mapping[str, Phrase]) -> Phrase:
    return phrases.get(n.phrase) or Phrase()


def seen_from(nodes: list[RdtNode], phrases: Mapping[str, Phrase]) -> list[RdtNode]:
    """ "on the other side of the bed from the dresser": a relation followed by "from
    <item>" alone is seen from that item (relative frame, viewer the item). ``phrases``: the
    typed phrase of each node's chunk, by the chunk's text."""
    out: list[RdtNode] = []
    for n in nodes:
        prev = out[-1] if out else None
        p = _of(n, phrases)
        if (
            prev is not None
            and n.reference == "FURNITURE"
            and p.from_item
            and not p.relation
            and prev.reference == "FURNITURE"
            and prev.direction in PROJECTIVE
        ):
            out[-1] = replace(prev, frame="relative", viewer_object=n.reference_object)
            continue
        out.append(n)
    return out
