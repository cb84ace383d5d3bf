"""Route words: which phrases are moves, the entering itself, a way in, and guidance for
the walk ("keeping the bed on your left", "until you reach the wall") that says how to walk,
not where the object is. Pure functions over chunks; their words are the lexicon's."""

from __future__ import annotations

from services.reasoner.dictionary import words
from services.reasoner.discourse import reading
from services.reasoner.home import Home
from shared.schema import Chunk

MOTION_CHUNKS = ("ORMRP", "IRMRP")


def keeping(home: Home, c: Chunk) -> bool:
    """ "keeping the bed on your left", "keep the sofa to your right": how to walk, not where
    the object is ("keep going straight" is a move)."""
    ws = words(reading(c))
    if set(ws) & home.family("keeping_words"):
        return True
    return (
        "keep" in ws and "your" in ws and bool(home.family("sides") & set(ws)) and "going" not in ws
    )


def bare_side(home: Home, c: Chunk) -> bool:
    """A side phrase and nothing else: "on your left", "to the right-hand side"."""
    ws = words(reading(c))
    return (
        len(ws) <= 4
        and bool(home.family("sides") & set(ws))
        and not set(ws) - home.family("bare_side_words")
    )


def door_side(home: Home, ws: list[str]) -> str:
    """The side a phrase gives a door: the left/right word nearest a door word ("take a
    right through the door", "until there's a door on your right"), else its first."""
    sides = [(i, w) for i, w in enumerate(ws) if w in home.family("sides")]
    if not sides:
        return ""
    doors = [i for i, w in enumerate(ws) if w in home.family("doors")]
    if not doors:
        return sides[0][1]
    return min(sides, key=lambda s: min(abs(s[0] - d) for d in doors))[1]


def is_motion(home: Home, text: str) -> bool:
    """A move: a verb of turning or travelling among its first words."""
    ws = words(text)
    verbs = home.d.turn_verbs | home.d.move_verbs
    return bool(ws) and any(w in verbs for w in ws[:3])


def entering(home: Home, ws: list[str]) -> bool:
    """Only a motion verb and "in"/"inside"/"through (that door)": entering, which the
    robot has just done."""
    return (
        bool(ws)
        and bool(set(ws) & home.family("into_words"))
        and all(w in home.d.move_verbs | home.family("entering_only") for w in ws)
    )


def a_way_in(home: Home, text: str) -> bool:
    """ "it's the only door on the left", "the second door": the way into the room, which
    the room's choice already used, not a region inside it."""
    ws = set(words(text))
    counted = "one" in ws and bool(ws & home.family("ordinals"))  # "the second one"
    return bool(ws & home.family("doors") or counted) and (
        bool(ws & home.family("sides"))
        or home.d.door_ordinal(text) > 0
        or bool(ws & home.family("door_picks"))
    )


def walk_guidance(home: Home, seq: list[Chunk]) -> dict[int, str]:
    """Phrases that tell how to walk, not where the object is (id -> note): "keeping the
    bed on your left" (and the side phrase after it) and "until you reach the wall"."""
    out: dict[int, str] = {}
    ordered = sorted(seq, key=lambda c: c.start)
    for k, c in enumerate(ordered):
        ws = words(reading(c))
        if keeping(home, c) and c.type in ("FURRP", "IRMRP"):
            out[id(c)] = f"'{c.text}': how to walk, not where the object is"
            nxt = ordered[k + 1] if k + 1 < len(ordered) else None
            if nxt is not None and nxt.type == "IRMRP" and bare_side(home, nxt):
                out[id(nxt)] = f"'{nxt.text}': the side to keep it on"
        elif c.type == "IRMRP" and ws[:1] and ws[0] in home.family("until_words"):
            out[id(c)] = f"'{c.text}': where a move ends"
    return out


def turns_in(home: Home, seq: list[Chunk]) -> dict[int, str]:
    """ "turn left into the bedroom": a turn right before the room's name is the turn in
    at its door, not a move inside (id -> note)."""
    ordered = sorted(seq, key=lambda c: c.start)
    out = {}
    for c, nxt in zip(ordered, ordered[1:], strict=False):
        if (
            c.type == "IRMRP"
            and nxt.type == "ORMTP"
            and is_motion(home, reading(c))
            and set(words(reading(c))) & home.family("sides")
        ):
            out[id(c)] = f"'{c.text}': the turn in at the door"
    return out
