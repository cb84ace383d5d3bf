"""Self-repairs: the phrase after a repair marker replaces a phrase before it.

``tokens`` drops the marker ("I mean", "sorry", "no wait", "no, sorry,", "or rather",
"actually" after a pause) and flags the word after it; the flagged word opens a phrase
(``phrases``) that joins no other (``joins``). ``replacement`` says how it replaces the
phrase labelled before it:

1. "slot": a bare noun phrase, side or ordinal fills the slot of the same sort in the phrase
   before: a name of the same kind ("go over to the bookcase, no, sorry, the armchair"), a
   side ("go through the door on your left, no, your right") or an ordinal ("the first
   door, sorry, the second"). The repair takes that phrase's role (chunk type, move) and
   reads (its ``reading``, the chunk's ``norm``) as that phrase with the slot filled: "go
   over to the armchair". Its text stays as said ("the armchair").
2. "move": a move replaces the move before it ("go past the first door on the right, no
   wait, go through it"): the route is labelled again from where the old move began, and a
   pronoun the new move ends with is the old move's landmark: "go through it" reads "go
   through the first door on the right" (so the room's side survives).
3. "": otherwise the repair replaces the phrase before it if both get the same chunk type
   ("on the table by the window, I mean by the armchair"; ``chunker``).
"""

from __future__ import annotations

from services.parser import targets
from services.parser import vocabulary as V
from services.parser.phrases import Phrase

_SIDES = V.SIDE_WORDS


def is_repair(p: Phrase) -> bool:
    return bool(p.toks) and p.toks[0].repair


def apply(prev: Phrase, p: Phrase) -> str:
    """How the repair ``p`` replaces ``prev`` (``replacement``), with ``p`` given the role
    and reading it takes from ``prev``; the caller drops ``prev`` if the answer is not ""."""
    how = replacement(prev, p)
    if how == "slot":
        take_role(prev, p)
    elif how == "move":
        resolve(prev, p)
    return how


def replacement(prev: Phrase, p: Phrase) -> str:
    """How the repair ``p`` replaces ``prev``, the phrase labelled before it: "slot",
    "move" or "" (see the module's docstring)."""
    if prev.kind != "OBTP" and _slot(prev, p) is not None:
        return "slot"
    if prev.motion and p.motion:
        return "move"
    return ""


def take_role(prev: Phrase, p: Phrase) -> None:
    """The bare repair ``p`` takes the role of ``prev`` and reads as it with the slot
    filled ("go over to the bookcase" + "the armchair": "go over to the armchair")."""
    span = _slot(prev, p)
    if span is None:
        return
    a, b = span
    words = prev.reading or prev.words()
    p.reading = words[:a] + p.words() + words[b:]
    p.kind, p.motion, p.lost, p.path = prev.kind, prev.motion, prev.lost, prev.path


def resolve(prev: Phrase, p: Phrase) -> None:
    """A pronoun the repair move ``p`` ends with is the landmark of the move it replaces:
    "go past the first door on the right" + "go through it": "go through the first door
    on the right"."""
    words = p.words()
    if len(words) < 2 or words[-1] not in V.ITEM_PRONOUNS:
        return
    old = prev.reading or prev.words()
    landmark = old[len(targets.head(old)) :]
    if landmark:
        p.reading = words[:-1] + landmark


_STOPS = (
    V.PHRASE_STARTERS
    | V.CONTINUERS.keys()
    | V.MOTION_VERBS
    | V.FIND_VERBS
    | V.COPULAS
    | V.AUXILIARIES
    | V.SUBJECTS
    | V.CLAUSE_CONJUNCTIONS
)


def _bare(p: Phrase) -> bool:
    """A noun phrase without a preposition, verb or copula of its own, that ends in its
    slot word: "the armchair", "your right", "the second one" (not "right of the middle")."""
    own = [t.norm for t in p.toks if not t.in_mention]
    words = p.words()
    if not 0 < len(words) <= 5 or set(own) & _STOPS:
        return False
    if p.mentions:
        return bool(p.toks[-1].in_mention)
    last = words[-2] if len(words) > 1 and words[-1] == "one" else words[-1]
    return last in _SIDES | V.ORDINALS


def _slot(prev: Phrase, p: Phrase) -> tuple[int, int] | None:
    """The words of ``prev`` (indices into its reading) that the bare repair ``p`` fills:
    the last name of the kind ``p`` names, else its last side or ordinal, from the
    determiner before it when ``p`` opens with one; None if there is none."""
    if not _bare(p) or prev.negated:
        return None
    if prev.reading:
        return None  # a repair of a repair: the reading no longer matches the tokens
    words = p.words()
    if p.mentions:
        kind = p.mentions[-1][0]
        hits = [
            (k, k + t.mention_len)
            for k, t in enumerate(prev.toks)
            if t.mention is not None and t.mention[0] == kind
        ]
    else:
        last = words[-2] if words[-1] == "one" else words[-1]
        sort = _SIDES if last in _SIDES else V.ORDINALS
        hits = [(k, k + 1) for k, t in enumerate(prev.toks) if t.norm in sort]
    if not hits:
        return None
    a, b = hits[-1]
    if words[0] in V.DETERMINERS:
        j = a
        while j > 0 and prev.toks[j - 1].norm not in V.PHRASE_STARTERS | V.MOTION_VERBS:
            j -= 1
            if prev.toks[j].norm in V.DETERMINERS:
                a = j
                break
    return a, b
