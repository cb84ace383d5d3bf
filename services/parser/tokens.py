"""Tokens of a spoken or typed description: spans kept, noise set aside, names found.

``tokenize`` splits the text (contractions split, spans kept); ``clean`` corrects mild
misspellings, run-together words and words heard for others ("their" for "there"), drops
fillers, false starts and repair markers (flagging the word after one), and marks words
whose role differs from their spelling ("I left it": a verb; "right behind": an
intensifier); ``mark_mentions`` finds the world's names (longest match)."""

from __future__ import annotations

import re
from dataclasses import dataclass

from services.parser import vocabulary as V
from services.parser.disfluency import drop_false_starts, drop_fillers, tidy_commas
from services.parser.spelling import Spelling, compound, lexicon

_TOKEN = re.compile(r"\d+(?:st|nd|rd|th)\b|[A-Za-z]+|'[A-Za-z]+|\d+(?:\.\d+)?|[^\sA-Za-z\d]", re.I)
_APOSTROPHES = str.maketrans({"\u2019": "'", "\u2018": "'", "`": "'"})
# marks setting an aside or a list apart, read as a comma: "the big bedroom \u2014 on the
# nightstand", "main bedroom (door off kitchen), bedside table", "Book: ..."
_ASIDES = str.maketrans(dict.fromkeys("\u2014\u2013():", ","))
CLOSE_PUNCT = V.CLOSE_PUNCT
LEFT_VERB = "left~"  # "I left it on the table": not a direction


@dataclass
class Tok:
    norm: str  # lower case, spelling corrected: what the rules read
    start: int
    end: int
    punct: bool = False
    mention: tuple[str, str] | None = None  # (kind, canonical) on the mention's first token
    mention_len: int = 0
    in_mention: str = ""  # the kind of the mention the token is in
    repair: bool = False  # first word after a repair marker ("I mean", "no, sorry,")


def word_at(toks: list[Tok], i: int) -> str:
    """The word at ``i`` ("" for a mark or out of range)."""
    return toks[i].norm if 0 <= i < len(toks) and not toks[i].punct else ""


def tokenize(text: str) -> list[Tok]:
    norm_text = text.translate(_APOSTROPHES).translate(_ASIDES)
    toks = []
    for m in _TOKEN.finditer(norm_text):
        s = m.group(0)
        toks.append(
            Tok(
                norm=s.lower(),
                start=m.start(),
                end=m.end(),
                punct=not (s[0].isalnum() or s[0] == "'"),
            )
        )
    return _unclipped(toks)


def _unclipped(toks: list[Tok]) -> list[Tok]:
    """A word said clipped, its apostrophe right after it, is the word meant
    (``V.CLIPPED``): "in front o' the settee" (of), "wi' the vase" (with), "livin' room"
    (living: a word ending "in'" is its "ing" word); a plural's possessive ("the kids'
    room") is left as it is."""
    out: list[Tok] = []
    for t in toks:
        prev = out[-1] if out else None
        if t.norm == "'" and prev is not None and prev.end == t.start and prev.norm.isalpha():
            word = V.CLIPPED.get(prev.norm)
            if word is None and prev.norm.endswith("in") and len(prev.norm) > 3:
                word = prev.norm + "g"
            if word is not None:
                out[-1] = Tok(norm=word, start=prev.start, end=t.end)
                continue
        out.append(t)
    return out


def _respell(toks: list[Tok], lex: Spelling) -> list[Tok]:
    """Correct misspellings; split apostrophe-less contractions and run-together words."""
    out: list[Tok] = []
    for k, t in enumerate(toks):
        if t.punct or t.norm.startswith("'"):
            out.append(t)
            continue
        nxt = toks[k + 1].norm if k + 1 < len(toks) else ""
        parts = V.SPLIT_CONTRACTIONS.get(t.norm) or compound(t.norm, lex)
        if t.norm in V.SHORTHANDS and not (t.norm == "u" and (nxt == "-" or nxt in V.U_TURN_WORDS)):
            t.norm = V.SHORTHANDS[t.norm]  # "when u walk in", "go thru the door"
        elif nxt in V.PHRASE_STARTERS and t.norm[:-1] in lex.last_name_words:
            parts = (t.norm[:-1], "'s")  # "the mugs on the table": "the mug's on"
        if parts:
            k = t.start
            for part in parts:
                n = len(part) if not part.startswith("'") else len(part) - 1
                out.append(Tok(norm=part, start=k, end=k + n))
                k += n
            out[-1].end = t.end
            continue
        t.norm = lex.correct(t.norm)
        out.append(t)
    return _in_context(_joined(lex.respell_heard(out), lex))  # heard: "the guessed room"


def _joined(toks: list[Tok], lex: Spelling) -> list[Tok]:
    """A name's word said as two ("the bed side table", "the work top") is that word."""
    out: list[Tok] = []
    for t in toks:  # the two words are letters only: a mark between them keeps them apart
        word = lex.split_apart.get((out[-1].norm, t.norm)) if out else None
        if word is None:
            out.append(t)
        else:
            out[-1] = Tok(norm=word, start=out[-1].start, end=t.end)
    return out


def _in_context(toks: list[Tok]) -> list[Tok]:
    """Real words that are slips for another where they cannot stand (``V.CONFUSIONS``):
    "though the door" (through), "in font of" (front), "go too the bed" (to), "on top off
    it" (of), "the case is their" (there). A possessive before a word no noun phrase starts
    with is the contraction heard for it (``V.SPLIT_BEFORE``): 'its on the table' (it's),
    "theirs a table", "your going to see it"; and "on you're left" is "your"."""
    out: list[Tok] = []
    for k, t in enumerate(toks):
        nxt = toks[k + 1].norm if k + 1 < len(toks) else ""
        prev = toks[k - 1].norm if k else ""
        for c in V.CONFUSIONS:
            if (
                t.norm == c.word
                and (c.before is None or prev in c.before)
                and (c.after is None or nxt in c.after)
            ):
                t.norm = c.meant
        split = V.SPLIT_BEFORE.get(t.norm)
        if split is not None and nxt in split[1]:
            (a, b), cut = split[0], t.start + len(split[0][0])
            out += [Tok(norm=a, start=t.start, end=cut), Tok(norm=b, start=cut, end=t.end)]
        elif (
            t.norm == "'re"
            and out
            and out[-1].norm == "you"
            and nxt in V.YOUR_SIDES
            and k >= 2
            and toks[k - 2].norm in V.PHRASE_STARTERS
        ):
            out[-1].norm, out[-1].end = "your", t.end  # "on you're left"
        else:
            out.append(t)
    return out


def clean(toks: list[Tok], names: V.Names) -> list[Tok]:
    """The tokens the rules read: spelling corrected, fillers and false starts dropped."""
    toks = _elided_verbs(_respell(toks, lexicon(names)))  # before fillers: "Right, so ..."
    n = -1
    while n != len(toks):  # "i uh, think", "you you know know": a filler inside a filler
        n = len(toks)
        toks = drop_fillers(toks)
    toks = drop_false_starts(toks)
    toks = tidy_commas(toks)
    return _disambiguate(toks)


ELIDED_MOVES, ELIDED_TURN_NEXT = V.LEX.family("elided_moves"), V.LEX.family("elided_turn_next")
SIDES, TURNING = V.LEX.family("elided_turn_sides"), V.LEX.family("turning_verbs")


def _elided_verbs(toks: list[Tok]) -> list[Tok]:
    """The verbs a terse route leaves out, put back (as words of no width): "Left, through
    the door" is "turn left, go through the door". A side alone where a clause opens (the
    text's start, or after a mark) is a turn when a move follows ("Right, so ...", "Right,
    turn round": none); "through" or "into" a door opening it is a move."""
    out: list[Tok] = []
    for k, t in enumerate(toks):
        opens = k == 0 or toks[k - 1].punct
        alone = k + 1 < len(toks) and toks[k + 1].punct  # "Left," "Left."
        after = toks[k + 2].norm if k + 2 < len(toks) else ""
        if k == 0 and t.norm in SIDES and alone and after in TURNING:
            continue  # "Right, turn yourself round": "right" says "well", no side
        if opens and t.norm in SIDES and alone and after in ELIDED_TURN_NEXT:
            out.append(Tok(norm="turn", start=t.start, end=t.start))
        elif opens and t.norm in ELIDED_MOVES and _opens_door(toks, k + 1):
            out.append(Tok(norm="go", start=t.start, end=t.start))
        out.append(t)
    return out


def _opens_door(toks: list[Tok], k: int) -> bool:
    """A door phrase at ``k``: "the door", "the doorway on your left"."""
    while k < len(toks) and toks[k].norm in V.DETERMINERS:
        k += 1
    return k < len(toks) and toks[k].norm in V.DOORS


def _disambiguate(toks: list[Tok]) -> list[Tok]:
    """'I left it': a verb, not a direction. 'it's right behind the sofa': "right" only
    intensifies the preposition, so it is dropped like "just"."""
    out: list[Tok] = []
    for k, t in enumerate(toks):
        prev = toks[k - 1].norm if k else ""
        nxt = toks[k + 1].norm if k + 1 < len(toks) else ""
        if t.norm == "left" and prev in V.LEFT_VERB_SUBJECTS:
            t.norm = LEFT_VERB
        if (
            t.norm == "right"
            and nxt in V.INTENSIFIED
            and prev
            and prev
            not in V.DETERMINERS | V.PHRASE_STARTERS | V.MOTION_VERBS | V.INTENSIFIER_BLOCKERS
            and not toks[k - 1].punct
        ):
            continue
        if t.norm == "right" and (_intensifies_up(toks, k) or _intensifies_end(toks, k)):
            continue
        out.append(t)
    return out


def _intensifies_up(toks: list[Tok], k: int) -> bool:
    """ "right up against the wall", "right up next to the bed", "walk right up to it", "go
    right over to the window": before "up" (or "over", "down", "across", "back") and a
    preposition "right" is an intensifier, wherever it stands (after a comma, a
    motion verb or "not"), but not as a side ("on the right up against the wall") or the
    direction of a turn ("turn right up to the door" reads as a turn)."""
    after = [t.norm for t in toks[k + 1 : k + 3]]
    if len(after) < 2 or after[0] not in V.UP_PARTICLES or after[1] not in V.INTENSIFIED_AFTER_UP:
        return False
    return _may_intensify(toks, k)


def _intensifies_end(toks: list[Tok], k: int) -> bool:
    """ "go past the bedroom, right to the end", "it's right at the far end": before a way
    to the end "right" is an intensifier, unless it is the direction of a turn or a side
    ("turn right to the end of the hall", "on the right at the end")."""
    after = tuple(t.norm for t in toks[k + 1 : k + 5])
    if not any(after[: len(p)] == p for p in V.RIGHT_TO_THE_END):
        return False
    return _may_intensify(toks, k)


def _may_intensify(toks: list[Tok], k: int) -> bool:
    """ "right" at ``k`` is not a side ("on the right") nor the direction of a turn ("turn
    right"): the word before it, if any, is a mark or not a determiner or turning verb."""
    prev = toks[k - 1] if k else None
    return (
        prev is None
        or prev.punct
        or prev.norm not in V.DETERMINERS | V.TURNING | V.INTENSIFIER_BLOCKERS
    )


# --- names -----------------------------------------------------------------------------------


def mark_mentions(toks: list[Tok], names: V.Names) -> None:
    """Longest match of the world's names over the (corrected) words."""
    tables = (("object", names.objects), ("room", names.rooms), ("furniture", names.furniture))
    longest = max((len(k) for _, tab in tables for k in tab), default=1)
    i = 0
    while i < len(toks):
        found = None
        for n in range(min(longest, len(toks) - i), 0, -1):
            span = toks[i : i + n]
            if any(t.punct for t in span):
                continue
            key = tuple(t.norm for t in span)
            for kind, tab in tables:
                if key in tab:
                    found = (kind, tab[key], n)
                    break
            if found:
                break
        if found:
            kind, canon, n = found
            prev = toks[i - 1].norm if i > 0 else ""
            if kind == "object" and canon == "" and prev not in V.DETERMINERS:
                i += 1  # "target" alone is not a mention
                continue
            if kind == "room" and canon == "":  # the start room ("down the hall") is a path
                i += n
                continue
            toks[i].mention, toks[i].mention_len = (kind, canon), n
            for t in toks[i : i + n]:
                t.in_mention = kind
            i += n
        else:
            i += 1


def furniture_ending(toks: list[Tok], i: int) -> int | None:
    """The first token of the furniture mention that ends just before ``i``, or None."""
    for k in range(max(0, i - 4), i):
        t = toks[k]
        if t.mention and t.mention[0] == "furniture" and k + max(t.mention_len, 1) == i:
            return k
    return None
