"""Where on its support the object lies: "the left-hand end", "the end by the cooker", "the
cooker end", "the end away from the fridge", "the end that's pushed up against the wall",
"the end of it, in the corner", "up near the pillows"; and the end of another item that
tells which candidate is meant ("the little table at the end of the sofa, the end by the
door": ``PlaceCue.item``).

Read once from the description's tokens, after the support is first named. A *part phrase*
is a determiner (or a preposition), words saying which part (``place_left`` ...
``place_back``, or a name: "the cooker end", "the door end") and a part word
(``place_parts``), then perhaps "of it" or "of" the support, "as you face it", and an anchor
("nearest the door", "closest to you", "away from the fridge", "that's tucked into the
corner"). An end "of" another item is that item's, and a bare "the end by the door" said
after it goes on naming the same item's end; a part of anything else is not the support's
("the far end of the room", "the nightstand on the left side of the bed"), a part of
"your" is the robot's side, and a corner needs "of it" (a desk "in the corner" is where
the desk stands). "not" before a cue turns it round ("not the end by the door"), and so
does a contrast ("near the pillows rather than down at the foot"). A bare corner said right
after a cue goes on with it ("foot end, far corner"), and a far word is an anchor only with
"from" ("the end furthest from the door"). "its" of an item said to be at its own end
stands for the item named before ("there's the settee; the little table's at its left-hand
end"); left and right said sitting on the item ("as you sit on it") are its own. The
support's cues choose where the robot looks on the item the reasoner grounds, never the
item; ``services.reasoner.places`` puts them on its top, and turns another item's end into
how near each candidate stands to it. A door (or a room's door) said right after the item's
name tells which item instead ("the bedside table nearest the kitchen door", "not the one
by the door": ``part`` "item").
"""

from __future__ import annotations

from dataclasses import replace

from services.parser import vocabulary as V
from services.parser.tokens import Tok, furniture_ending
from shared.lexicon import contains
from shared.schema import PlaceCue

_F = V.LEX.family
PARTS = _F("place_parts")
TOWARD_WORDS = {
    **dict.fromkeys(_F("place_left"), "left"),
    **dict.fromkeys(_F("place_right"), "right"),
    **dict.fromkeys(_F("place_near"), "near"),
    **dict.fromkeys(_F("place_far"), "far"),
    **dict.fromkeys(_F("place_front"), "front"),
    **dict.fromkeys(_F("place_back"), "back"),
}
OPPOSITE = {"left": "right", "right": "left", "near": "far", "far": "near"}
OPPOSITE |= {"front": "back", "back": "front"}
BACK_NOUNS, FRONT_NOUNS = _F("place_back_nouns"), _F("place_front_nouns")
TOWARD, AWAY = _F("place_toward"), _F("place_away")
RELATIVE, RELATIVE_FILL = _F("place_relative"), _F("place_relative_fill")
CORNER, WALL, YOU = _F("place_anchor_corner"), _F("place_anchor_wall"), _F("place_anchor_you")
NOT_OF = _F("place_not_of")
CONTRASTS = {tuple(p.split()) for p in _F("place_contrast")}
PLACED_IN = _F("place_placed_in")
ITEM_NEAR, ITEM_ONES = _F("place_near") | _F("place_item_near"), _F("place_item_ones")
ITEM_FAR = _F("place_far") | AWAY
DOOR_TO = _F("place_door_to")
OPENERS = (V.DETERMINERS - {"your", "my", "our"}) | {"its"}
LINKS = {"from", "to", "of", "the", "a", "an", "your"}
FILL = {",", "over", "right", "down", "up", "just", "there"}
WINDOW = 8  # words of an anchor phrase, at most ("that's pushed up against the wall")


def read_places(toks: list[Tok], after: int, supports: frozenset[str]) -> list[PlaceCue]:
    """The cues of ``toks`` from character ``after`` on (where the support is first named);
    ``supports``: the names the support is called by."""
    out: list[PlaceCue] = []
    i = next((k for k, t in enumerate(toks) if t.start >= after), len(toks))
    item = ""  # the item whose end was named last ("at the end of the sofa")
    last = -1  # where the support's last cue ended
    while i < len(toks):
        # a corner said right after a cue of the support is the support's: "foot end, far
        # corner"
        going_on = last >= 0 and all(
            toks[k].punct or _word(toks, k) in FILL for k in range(last, i)
        )
        cues, j, bare = _part(toks, i, supports, going_on)
        if not cues:
            cues, j = _bed_end(toks, i, supports)
        if not cues:
            cues, j = _item_anchor(toks, i)
        if cues and bare and item and cues[0].part == "end":
            cues = [replace(c, item=item) for c in cues]  # "..., the end by the door"
        if cues and _negated(toks, i):
            cues = [_turned(c) for c in cues]
        item = cues[-1].item if cues else item
        out += [c for c in cues if c.toward or c.anchor]
        if cues:
            last = j if not cues[-1].item and cues[-1].part != "item" else -1
        i = max(j, i + 1)
    return _as_sat_on(out, toks)


# "if you were sitting on it", "as you sit on it": the frame of the item itself
SAT_ON = [p for p, frame in V.LEX.frame_cues if frame == "intrinsic" and p[-1:] == ("it",)]


def _as_sat_on(cues: list[PlaceCue], toks: list[Tok]) -> list[PlaceCue]:
    """Left and right said as one sits on (or lies in) the item ("the right-hand end of the
    couch, as you sit on it") are its own: the other way round from facing its front."""
    said = [t.norm for t in toks if not t.punct]
    if not any(contains(said, p) >= 0 for p in SAT_ON):
        return cues
    flip = {"left": "right", "right": "left"}
    return [replace(c, toward=flip.get(c.toward, c.toward)) for c in cues]


def _word(toks: list[Tok], i: int) -> str:
    return toks[i].norm if 0 <= i < len(toks) else ""


def _negated(toks: list[Tok], i: int) -> bool:
    """ "not" just before the cue ("not the end by the door"), or a contrast ("rather than
    down at the foot")."""
    if any(_word(toks, k) in V.NEGATIONS for k in (i - 1, i - 2)):
        return True
    k = i - 1
    while _word(toks, k) in FILL:
        k -= 1
    return (_word(toks, k - 1), _word(toks, k)) in CONTRASTS


def _turned(c: PlaceCue) -> PlaceCue:
    if c.anchor:
        return replace(c, away=not c.away)
    return replace(c, toward=OPPOSITE.get(c.toward, c.toward))


def _name_at(toks: list[Tok], k: int) -> tuple[str, int]:
    """(anchor, words) of a name at ``k``: a furniture item or room the home has, a door,
    a corner, a wall, or "you"; ("", 0) for none."""
    t = toks[k] if 0 <= k < len(toks) else None
    if t is None:
        return "", 0
    if t.mention and t.mention[0] in ("furniture", "room"):
        return t.mention[1], max(t.mention_len, 1)
    for words, anchor in ((V.DOORS, "door"), (CORNER, "corner"), (WALL, "wall"), (YOU, "you")):
        if t.norm in words:
            return anchor, 1
    return "", 0


def _of(toks: list[Tok], k: int, supports: frozenset[str]) -> tuple[int, str]:
    """(words, item) of an "of ..." after a part at ``k``: (0, "") without one; the support's
    ("of it", "of the desk"): (words, ""); another item's ("of the sofa"): (words, its
    name); a part of something else (a room): (-1, "")."""
    if _word(toks, k) != "of":
        return 0, ""
    j = k + 1
    if _word(toks, j) in V.ANAPHORS:
        return 2, ""
    j += _word(toks, j) in V.DETERMINERS
    t = toks[j] if j < len(toks) else None
    if t is not None and t.mention and t.mention[0] == "furniture":
        n = j - k + max(t.mention_len, 1)
        return n, ("" if t.mention[1] in supports else t.mention[1])
    return -1, ""


def _anchor(toks: list[Tok], k: int) -> tuple[str, bool, int]:
    """(anchor, away, end) of an anchor phrase at ``k`` ("nearest the door", "away from the
    fridge", "that's pushed up against the wall"); ("", False, k) for none."""
    j, fills = k, 0
    while _word(toks, j) in FILL and fills < 2:
        j, fills = j + 1, fills + 1
    if _word(toks, j) in RELATIVE:
        j += 1
        while _word(toks, j) in RELATIVE_FILL:
            j += 1
    w = _word(toks, j)
    if w not in TOWARD and w not in AWAY and TOWARD_WORDS.get(w) not in ("near", "far"):
        return "", False, k
    away = w in AWAY or TOWARD_WORDS.get(w) == "far"
    if TOWARD_WORDS.get(w) == "far" and _word(toks, j + 1) != "from":
        return "", False, k  # "the foot end, far corner": another cue, not "far from"
    j += 1
    while _word(toks, j) in LINKS:
        j += 1
    name, n = _name_at(toks, j)
    if name and w in PLACED_IN and toks[j].mention and toks[j].mention[0] == "room":
        return "", False, k  # "the end of the settee in the lounge": where it stands
    if not name and _word(toks, j + 1) in V.DOORS:
        name, n = "door", 2  # "the study door", "the back door"
    if not name:
        return "", False, k
    return name, away, j + n


def _part(
    toks: list[Tok], i: int, supports: frozenset[str], going_on: bool = False
) -> tuple[list[PlaceCue], int, bool]:
    """(cues, end, bare) of a part phrase at ``i``; ``bare``: it says no "of ...";
    ``going_on``: it follows a cue of the support, so a bare corner is the support's."""
    w = _word(toks, i)
    if w in OPENERS:
        k = i + 1
    elif (w in TOWARD_WORDS or w in PARTS) and _word(toks, i - 1) in TOWARD | V.ON_WORDS | {","}:
        k = i  # "at left end of desk", ", right end of it", "at end of sofa"
    else:
        return [], i, False
    towards: list[str] = []
    before = ""
    while k < len(toks) and k < i + 4:
        w = _word(toks, k)
        if w in TOWARD_WORDS:
            towards.append(TOWARD_WORDS[w])
            k += 1
        elif w == "hand" and towards:
            k += 1
        else:
            name, n = _name_at(toks, k)
            if not name or name == "you" or _word(toks, k + n) not in PARTS:
                break
            before, k = name, k + n  # "the cooker end", "the door end"
    part = _word(toks, k)
    if part not in PARTS:
        return [], i, False
    k += 1
    of, item = _of(toks, k, supports)
    if _word(toks, i) == "its" and not of:
        item = _its_owner(toks, i)  # "the little table's at its left-hand end"
    if of < 0 or _word(toks, k + 2) in NOT_OF or _word(toks, k + 1) in NOT_OF:
        return [], k, False
    if (part == "corner" and not of and not going_on) or (item and part != "end"):
        return [], k, False  # the desk "in the corner": where it stands; "the side of the bed"
    k += of
    phrase_end = k
    anchor, away, end = _anchor(toks, k)
    if anchor and end - k <= WINDOW:
        k = end
    else:
        anchor, away = before, False
    said = " ".join(t.norm for t in toks[i:k] if not t.punct)
    if anchor == "you":
        towards, anchor = ["far" if away else "near"], ""
    if anchor:
        cue = PlaceCue(toward="", anchor=anchor, away=away, part=part, phrase=said, item=item)
        return [cue], k, not of
    cues = [PlaceCue(toward=t, part=part, phrase=said, item=item) for t in dict.fromkeys(towards)]
    if item and not cues:  # "at the end of the sofa": which end, said next ("the end by ...")
        cues = [PlaceCue(toward="", part=part, phrase=said, item=item)]
    return cues, (k if cues else phrase_end), not of


def _bed_end(toks: list[Tok], i: int, supports: frozenset[str]) -> tuple[list[PlaceCue], int]:
    """ "near the pillows", "at the head of it", "by the foot of the bed" (the support)."""
    if _word(toks, i) not in TOWARD:
        return [], i
    k = i + 1
    k += _word(toks, k) in V.DETERMINERS
    w = _word(toks, k)
    if w not in BACK_NOUNS and w not in FRONT_NOUNS or _word(toks, k + 1) in PARTS:
        return [], i  # "at the foot end of it": a part phrase (:func:`_part`)
    of, item = _of(toks, k + 1, supports)
    if of < 0 or item:
        return [], k + 1  # "at the head of the bed" for a nightstand: a relation
    toward = "back" if w in BACK_NOUNS else "front"
    end = k + 1 + of
    said = " ".join(t.norm for t in toks[i:end] if not t.punct)
    return [PlaceCue(toward=toward, part="end", phrase=said)], end


def _item_anchor(toks: list[Tok], i: int) -> tuple[list[PlaceCue], int]:
    """ "the bedside table nearest the kitchen door", "the one by the door", "not the one
    next to the door": right after the support's name (or "the one"), a door or a room (its
    door) the item stands near, or away from. It tells which item (``part`` "item"), not
    where on it; "not" before the item's phrase turns it round."""
    start = _item_before(toks, i)
    if start is None:
        return [], i
    anchor, away, end = _anchor(toks, i)
    j = next((k for k in range(i, end) if _word(toks, k) in ITEM_NEAR | ITEM_FAR), None)
    if j is None or not (anchor == "door" or _is_room(toks, end, anchor)):
        return [], i
    end += anchor != "door" and _word(toks, end) in V.DOORS  # "the kitchen door"
    away = _word(toks, j) in ITEM_FAR
    if anchor == "door":  # "the door to the hall", "the door in from the spare room"
        anchor, end = _door_to(toks, end)
    if any(_word(toks, k) in V.NEGATIONS for k in (start - 1, start - 2)):
        away = not away
    said = " ".join(t.norm for t in toks[i:end] if not t.punct)
    return [PlaceCue(toward="", anchor=anchor, away=away, part="item", phrase=said)], end


def _item_before(toks: list[Tok], i: int) -> int | None:
    """Where the item's phrase ending just before ``i`` starts (its determiner): the
    support's name, "one", or an item the support stands by ("on the side of the bed
    nearest the door": near the door too); None when no such phrase ends there."""
    k = i - 1 if _word(toks, i - 1) in ITEM_ONES else furniture_ending(toks, i)
    return None if k is None else k - (_word(toks, k - 1) in OPENERS)


def _is_room(toks: list[Tok], end: int, anchor: str) -> bool:
    """The anchor read up to ``end`` is a room's name (not an item's)."""
    return any(t.mention == ("room", anchor) for t in toks[max(0, end - 4) : end])


def _door_to(toks: list[Tok], end: int) -> tuple[str, int]:
    """(anchor, end) of a door said with the room it leads to ("the door to the hall", "the
    door in from the spare room"): that room; else ("door", end)."""
    k = end
    while _word(toks, k) in DOOR_TO:
        k += 1
    t = toks[k] if k < len(toks) else None
    if k > end and t is not None and t.mention and t.mention[0] == "room":
        return t.mention[1], k + max(t.mention_len, 1)
    return "door", end


def _its_owner(toks: list[Tok], i: int) -> str:
    """The item "its" at ``i`` stands for when an item is the subject ("there's the settee;
    the little table's at its left-hand end": the settee's end, as a thing is not at its
    own): the last other item named before that one; "" otherwise."""
    j = i - 1
    while _word(toks, j) in TOWARD | V.ON_WORDS:
        j -= 1
    if _word(toks, j) not in V.COPULAS:
        return ""
    subject = _item_before(toks, j)
    first = subject + (_word(toks, subject) in OPENERS) if subject is not None else -1
    named = toks[first].mention if first >= 0 else None
    if not named or named[0] != "furniture":
        return ""
    others = [
        t.mention[1]
        for t in toks[:first]
        if t.mention and t.mention[0] == "furniture" and t.mention[1] != named[1]
    ]
    return others[-1] if others else ""
