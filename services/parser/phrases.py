"""Phrases: where a clause's spatial phrases begin and end.

Phrases are opened by prepositions and relation words (a degree before one, "slightly"
or "a little", opens the phrase with it), by a new noun phrase after a
complete one ("to the right" + "the fork") and by a self-repair ("no, sorry, the
armchair"), and closed by commas. A negation ("not the big table", "isn't on the desk")
makes one phrase of its scope, up to a comma, "but", "and" or the clause's end: nothing
joins across it, and it is only ever a reference (``chunker._negated_kind``). Clauses are
found in ``clauses``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from services.parser import vocabulary as V
from services.parser.clauses import Clause, clauses
from services.parser.tokens import Tok, word_at

__all__ = ["Clause", "Phrase", "clauses", "phrases"]


@dataclass
class Phrase:
    toks: list[Tok]
    kind: str = ""  # chunk type once labelled
    mentions: list[tuple[str, str]] = field(default_factory=list)
    motion: bool = False
    after_comma: bool = False
    lost: str = ""  # its preposition, taken by the copula of the object phrase before it
    path: bool = False  # a path phrase joined to its direction ("through the door on the right")
    after_and: bool = False  # opened after "and" ("go up the hall and in the door")
    negated: bool = False  # the scope of a negation ("not right up against a wall")
    viewpoint: bool = False  # the item of an imagined viewpoint ("if you sat in the recliner")
    reading: list[str] = field(default_factory=list)  # its words as meant, if not as said

    @property
    def reference_only(self) -> bool:
        """A negated phrase or an imagined viewpoint is never a target."""
        return self.negated or self.viewpoint

    @property
    def start(self) -> int:
        return self.toks[0].start

    @property
    def end(self) -> int:
        return self.toks[-1].end

    def words(self) -> list[str]:
        return [t.norm for t in self.toks]

    def undegreed(self) -> list[str]:
        """Its words without a leading degree ("slightly to the right": "to the right")."""
        ws = self.words()
        n = max((len(d) for d in V.SLIGHT if tuple(ws[: len(d)]) == d), default=0)
        return ws[n:]

    def has_direction(self) -> bool:
        return any(w in V.DIRECTION_WORDS for w in self.words())


def phrases(clause: list[Tok]) -> list[Phrase]:
    out: list[Phrase] = []
    cur: list[Tok] = []
    comma = False
    conj = False

    def close() -> None:
        nonlocal cur, comma, conj
        if cur:
            out.append(Phrase(cur, after_comma=comma, after_and=conj))
            comma = conj = False
        cur = []

    i = 0
    while i < len(clause):
        t = clause[i]
        if t.punct:  # a comma closes the phrase
            close()
            comma = True
            i += 1
            continue
        n = _litotes(clause, i)
        if n:
            close()
            cur.extend(clause[i : i + n])
            i += n
            continue
        n = _negation(clause, i)
        if n:
            close()
            out.append(Phrase(clause[i : i + n], after_comma=comma, negated=True))
            comma = conj = False
            i += n
            continue
        has_mention = any(c.mention for c in cur)
        content = [c.norm for c in cur if c.norm not in V.DETERMINERS]
        joined = bool(content) and content[-1] in V.COORDINATORS  # "between the bed and the"
        if has_mention and not joined and (t.mention or t.norm in V.DETERMINERS):
            close()
        elif t.norm in V.DETERMINERS and _ends_noun_phrase(cur):
            close()  # "to the right" + "the fork's in"
        elif t.repair:
            close()
        if t.mention:
            cur.extend(clause[i : i + t.mention_len])
            i += t.mention_len
            continue
        prev = cur[-1].norm if cur else ""
        continues = t.norm in V.CONTINUERS and (
            V.CONTINUERS[t.norm] is None or prev in V.CONTINUERS[t.norm]
        )
        only_starters = all(c.norm in V.PHRASE_STARTERS for c in cur)  # "in between", "over by"
        half = word_at(clause, i + 1) == "a" and word_at(clause, i + 2) == "half"
        if t.norm == "and" and not half and not any(c.norm == "between" for c in cur):
            close()
            conj = True
            i += 1
            continue
        adjective = prev in V.DETERMINERS  # "the near side", "the far end", "the back wall"
        slight = tuple(c.norm for c in cur) in V.SLIGHT  # "a little" + "to the left"
        if (
            t.norm in V.PHRASE_STARTERS
            and cur
            and not (continues or only_starters or adjective or slight)
        ):
            close()
        cur.append(t)
        i += 1
    close()
    for p in out:
        p.mentions = [t.mention for t in p.toks if t.mention]
    return out


def _negation(clause: list[Tok], i: int) -> int:
    """Length of the negated phrase at ``i``: "not" (or "never", "nowhere") or an auxiliary
    with "n't" ("isn't"), and the words after it up to a comma, a self-repair, "but",
    "and" (not in "between the bed and ...") or the clause's end; 0 if none. A "not" before
    a comma ("no, not, the one in the back") negates nothing after it, nor does a relation
    that opens with "not" ("not far from the door")."""
    t = clause[i]
    if t.punct or t.in_mention:
        return 0
    head = 2 if word_at(clause, i + 1) == "'t" and t.norm not in V.NEGATIONS else 1
    if head == 1 and t.norm not in V.NEGATIONS - {"'t"}:
        return 0
    j = i + head
    if not word_at(clause, j):
        return 0
    if _litotes(clause, i):
        return 0  # "not far from the door", "not too far from": a relation, no negation
    between = False
    while j < len(clause):
        w = clause[j]
        if w.punct or w.repair or (w.norm in V.NEGATION_ENDS and not w.in_mention and not between):
            break
        between = between or w.norm == "between"
        j += 1
    return j - i


def _litotes(clause: list[Tok], i: int) -> int:
    """Length of a relation opening with a negation at ``i`` ("not far from", "not too far
    from"), 0 if none: it opens a phrase of its own, as any relation does."""
    if clause[i].norm not in V.NEGATIONS:
        return 0
    ahead = tuple(c.norm for c in clause[i : i + 5])
    return next((len(r) for r in V.RELATION_PHRASES if ahead[: len(r)] == r), 0)


def _ends_noun_phrase(cur: list[Tok]) -> bool:
    """Whether the phrase so far ends in a complete noun phrase of a direction or region
    ("to the right", "at the back of the room"), so that a determiner opens a new one."""
    if len(cur) < 2 or cur[-1].mention:
        return False
    last = cur[-1].norm
    if last in V.OBJECT_PRONOUNS and cur[-2].norm in V.PHRASE_STARTERS | V.CONTINUERS.keys():
        return True  # "in front of you" + "the fork is on ..."
    if last in V.SIDES:  # "turn left" + "the mug is ...", "to the right" + "the fork's in"
        return True
    if last in V.PHRASE_STARTERS or last in V.CONTINUERS:
        return False
    return last in V.DIRECTION_WORDS | V.ROOM_REGION_WORDS | V.WAY_NOUNS and any(
        c.norm in V.DETERMINERS for c in cur[:-1]
    )
