"""Disfluencies of speech set aside: fillers ("um", "you know"), repair markers ("no wait",
"I mean": the word after one is flagged) and false starts ("go to the, go past the
door"), and the commas they leave behind. Used by :func:`services.parser.tokens.clean`."""

from __future__ import annotations

from typing import TYPE_CHECKING

from services.parser import vocabulary as V

if TYPE_CHECKING:
    from services.parser.tokens import Tok


def _match(words: list[str], i: int, phrases: list[tuple[str, ...]]) -> int:
    for phrase in phrases:
        if tuple(words[i : i + len(phrase)]) == phrase:
            return len(phrase)
    return 0


def drop_fillers(toks: list[Tok]) -> list[Tok]:
    """Fillers ("um", "you know", "like"), dashes and other marks go; so does the comma of
    a filler's pause ("uh, the door"). A repair marker ("I mean", "no, sorry,") goes too and
    flags the word after it, if that word can open a replacement (``_repair_marker``)."""
    out: list[Tok] = []
    words = [t.norm for t in toks]
    i = 0
    repair = False
    while i < len(toks):
        t = toks[i]
        n = _match(words, i, V.FILLER_PHRASES)
        r = _repair_marker(words, i, repair)
        filler = t.norm in V.FILLERS and not (
            t.norm == "like" and i + 1 < len(toks) and toks[i + 1].norm in V.ARTICLES
        )
        if n or r or filler:
            repair = repair or bool(r)
            i += max(n, r, 1)
            if i < len(toks) and toks[i].norm == ",":
                i += 1  # the filler's pause
            continue
        if t.punct and t.norm not in ".,;!?-":  # a dash marks a cut-off word: kept for now
            i += 1
            continue
        if repair and (t.punct or t.norm not in V.NOT_A_REPAIR):
            t.repair = not t.punct  # not across a sentence mark: "..., I mean. Go in"
        repair = False
        out.append(t)
        i += 1
    return out


def _repair_marker(words: list[str], i: int, chained: bool) -> int:
    """Length of a repair marker at ``i``, 0 if none: one of ``V.REPAIR_MARKERS``, or a
    word that is one only in context: "no" before a pause, another marker, a determiner or
    a side ("go left, no, right", "no your right"; not "the one with no lamp"); "wait"
    before a pause; "actually" after a pause or another marker ("the desk, actually, the
    dresser"; elsewhere a filler). ``chained``: a marker came right before."""
    r = _match(words, i, V.REPAIR_MARKERS)
    if r:
        return r
    w = words[i]
    nxt = words[i + 1] if i + 1 < len(words) else ""
    prev = words[i - 1] if i else ""
    if w == "no" and (
        nxt == "," or nxt in V.REPAIR_NO_BEFORE or _match(words, i + 1, V.REPAIR_MARKERS)
    ):
        return 1
    if w == "wait" and nxt == ",":
        return 1
    if w == "actually" and (prev == "," or chained):
        return 1
    return 0


def drop_false_starts(toks: list[Tok]) -> list[Tok]:
    """ "the, the table", "go- go forward", "on the- on the table", "bedr- bedroom": the first
    copy goes, with the pause after it. Not across a sentence mark; "of you you'll see" keeps
    both (object, then subject)."""
    drop: set[int] = set()
    words = [(k, t) for k, t in enumerate(toks) if not t.punct or t.norm in V.CLOSE_PUNCT]
    for w in range(len(words)):
        k, t = words[w]
        if t.punct or k in drop:
            continue
        for n in (1, 2, 3):
            a = words[w : w + n]
            b = words[w + n : w + 2 * n]
            if len(b) < n or any(x.punct for _, x in a + b):
                break
            if [x.norm for _, x in a] != [x.norm for _, x in b]:
                continue
            if n > 1 and a[0][1].norm in V.MOTION_VERBS:
                continue  # "turn left turn left" may be two moves; "on the- on the" is not
            prev = words[w - 1][1].norm if w else ""
            after = words[w + 2][1].norm if w + 2 < len(words) else ""
            if (
                n == 1
                and t.norm in V.SUBJECTS
                and prev in V.PHRASE_STARTERS | {"of"}
                and after in V.AUXILIARIES | V.FIND_VERBS
            ):
                continue  # "in front of you you'll see": object, then subject
            drop.update(x for x, _ in a)
            break
    # a cut-off word: "bedr- bedroom"
    for k in range(len(toks) - 2):
        t, dash, nxt = toks[k], toks[k + 1], toks[k + 2]
        if (
            not t.punct
            and dash.norm == "-"
            and not nxt.punct
            and len(t.norm) >= 2
            and nxt.norm != t.norm
            and nxt.norm.startswith(t.norm)
        ):
            drop.add(k)
    out = []
    for k, t in enumerate(toks):
        if k in drop:
            continue
        if t.punct and t.norm in ",-" and k - 1 in drop:
            drop.add(k)  # the pause after an abandoned word
            continue
        out.append(t)
    return [t for t in out if not (t.punct and t.norm == "-")]


def tidy_commas(toks: list[Tok]) -> list[Tok]:
    """A comma at the start or after another mark is noise."""
    return [
        t
        for k, t in enumerate(toks)
        if not (t.punct and t.norm == "," and (k == 0 or toks[k - 1].punct))
    ]
