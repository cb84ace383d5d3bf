"""Moves said in words, read by the lexicon for :mod:`shared.phrase_reader`: how far a step
goes ("about three meters", "2 m", "a few steps", "four and a half metres", "to the
opposite wall") and whether a turn goes all the way round ("turn yourself all the way
round"). Pure functions of a :class:`~shared.lexicon.Lexicon` and a phrase's words.
"""

from __future__ import annotations

import re

from shared.lexicon import Lexicon, contains

WALL_REACH = 4  # "to the opposite wall": the word of reaching at most this many words before
_COUNT_TOKEN = re.compile(r"\d+(?:\.\d+)?|[a-z]+")


def distance(lex: Lexicon, text: str, ws: list[str]) -> tuple[float | None, str, bool]:
    """(metres or None, until, counted) of a step ("about three meters", "2 m", "a few
    steps", "to the wall")."""
    metres = counted(lex, text)
    if metres > 0:
        return metres, "", True
    best: tuple[int, int, float, str] | None = None  # the earliest, then longest, cue
    for phrase, step_m, until in lex.distances:
        i = contains(ws, phrase)
        if i >= 0 and (best is None or (i, -len(phrase)) < best[:2]):
            best = (i, -len(phrase), step_m, until)
    if best is None:
        return None, to_a_wall(lex, ws), False
    return (best[2] if best[2] > 0 else None), best[3], False


def turn_around(lex: Lexicon, ws: list[str]) -> bool:
    """ "turn around", "about turn", and a turn with "round" after a few words that only
    say how far ("turn yourself all the way round"), not before what it goes round."""
    determiners = lex.family("determiners")
    if any(contains(ws, t) >= 0 for t in lex.phrase_family("turn_around")):
        return True
    fill, ends = lex.family("turn_around_fill"), lex.family("turn_around_ends")
    verbs = lex.family("turn_around_verbs")
    for i, w in enumerate(ws):
        if w in verbs:
            k = i + 1
            while k < len(ws) and ws[k] in fill:
                k += 1
            after = ws[k + 1] if k + 1 < len(ws) else ""
            if k > i + 1 and k < len(ws) and ws[k] in ends and after not in determiners:
                return True
    return False


def to_a_wall(lex: Lexicon, ws: list[str]) -> str:
    """ "wall" for a step to any wall the phrase table does not list ("over to the
    opposite wall", "till you reach the window wall"): a word of ``step_to_wall`` at
    most ``WALL_REACH`` words before "wall"; "" otherwise ("along the wall")."""
    to, walls = lex.family("step_to_wall"), lex.family("walls")
    for i, w in enumerate(ws):
        if w in walls and any(v in to for v in ws[max(0, i - WALL_REACH) : i]):
            return "wall"
    return ""


def counted(lex: Lexicon, text: str) -> float:
    """Metres of a counted distance, or -1."""
    toks = _COUNT_TOKEN.findall(text.lower())
    for i, unit in enumerate(toks):
        if unit not in lex.distance_units or i == 0:
            continue
        count = toks[i - 2] if toks[i - 1] == "of" and i >= 2 else toks[i - 1]
        n = lex.numbers.get(count)
        if count in lex.family("articles") and lex.distance_units[unit] < 1.0:
            continue  # "a step", "a foot": a short move of the phrase table, not counted
        if n is None and count in lex.vague_counts and lex.distance_units[unit] >= 0.9:
            n = lex.vague_counts[count]  # "a few meters"; "a few steps" is in the table
        if n is None:
            try:
                n = float(count)
            except ValueError:
                continue
        whole = number(lex, toks[i - 4]) if i >= 4 else None
        if count == "half" and toks[i - 3 : i - 1] == ["and", "a"] and whole is not None:
            n = whole + 0.5  # "about four and a half metres"
        elif toks[i + 1 : i + 4] == ["and", "a", "half"]:
            n += 0.5  # "a metre and a half", "two metres and a half"
        return n * lex.distance_units[unit]
    return -1.0


def number(lex: Lexicon, tok: str) -> float | None:
    """A count in words ("four") or figures ("4"), or None."""
    if tok in lex.numbers:
        return lex.numbers[tok]
    try:
        return float(tok)
    except ValueError:
        return None
