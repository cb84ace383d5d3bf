"""What lies on the target item, said to tell it apart from others of its kind: "the table
with the fruit bowl on it", "not the one with the tissues on it", "the other one has a photo
frame on it".

Read once from the description's tokens: a small object the home has, named within a few
words after a word of ``telling_apart`` ("with", "without") or of ``telling_has`` ("has",
"got"). The cue is negated after a negation just before ("not the one with", "NOT the one w
the remote"), after "without", and when the item that has the object is "the other one".
The object the description fetches is never a cue (the reasoner drops it), nor what is said
right after another item's name than the support's ("go past the coffee table with the lamp
on it": that item's).
"""

from __future__ import annotations

from services.parser import vocabulary as V
from services.parser.tokens import Tok, furniture_ending
from shared.schema import TellingCue

TELLING = V.LEX.family("telling_apart")
HAS = V.LEX.family("telling_has")
WITHOUT = V.LEX.family("telling_without")
OTHER = V.LEX.family("telling_other")
REACH = 4  # words from the telling word to the object's name, at most
BEFORE = 4  # words before it a negation or "other" may stand


def read_telling(toks: list[Tok], supports: frozenset[str] = frozenset()) -> list[TellingCue]:
    """The cues of ``toks``; ``supports``: the names the support is called by, when named
    (a cue right after another item's name tells that item apart: "past the coffee table
    with the lamp on it")."""
    out: list[TellingCue] = []
    for i, t in enumerate(toks):
        if t.norm not in TELLING and t.norm not in HAS:
            continue
        other = furniture_ending(toks, i) if supports else None
        if other is not None and toks[other].mention[1] not in supports:
            continue
        k = next(
            (k for k in range(i + 1, min(i + 1 + REACH, len(toks))) if names_object(toks[k])),
            None,
        )
        if k is None or any(toks[j].punct for j in range(i + 1, k)):
            continue
        before = [toks[j].norm for j in range(max(0, i - BEFORE), i) if not toks[j].punct]
        negated = (
            t.norm in WITHOUT
            or any(w in V.NEGATIONS for w in before)
            or (t.norm in HAS and any(w in OTHER for w in before))
        )
        said = " ".join(x.norm for x in toks[i : k + max(toks[k].mention_len, 1)])
        out.append(TellingCue(object=toks[k].mention[1], negated=negated, phrase=said))
    return out


def names_object(t: Tok) -> bool:
    """The token opens a small object's name."""
    return t.mention is not None and t.mention[0] == "object"
