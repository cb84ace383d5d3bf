"""Phrases joined into one chunk: a move's words, a path and its side, an appositive.

``merge_motion`` joins a move's verb, direction and path words (a furniture item moved to
is the move's landmark); ``join_paths`` a way and the direction after it ("through the door"
+ "on the right"); ``join_appositives`` a furniture name restated after a comma ("the chair,
the desk chair"). Nothing joins across a negated phrase, and a self-repair joins nothing
before it (``repairs``).
"""

from __future__ import annotations

from services.parser import targets
from services.parser import vocabulary as V
from services.parser.phrases import Phrase


def is_side(p: Phrase) -> bool:
    """A side phrase: "on your right", "to the left", "on the left-hand side" (also after a
    degree or a lead: "slightly to the left", "over on the left", "off to the right")."""
    words = p.undegreed()
    while len(words) > 1 and words[0] in V.SIDE_LEADS:
        words = words[1:]
    return (
        not p.mentions
        and bool(words)
        and words[0] in V.SIDE_PREPOSITIONS
        and len(words) <= 5
        and any(w in V.SIDE_WORDS for w in words)
    )


def verb_at(toks: list, k: int) -> bool:
    """A motion verb at ``k`` (of tokens without marks), not a noun of that spelling before
    "of" ("head of the bed") nor a word of a name."""
    t = toks[k]
    nxt = toks[k + 1].norm if k + 1 < len(toks) else ""
    return t.norm in V.MOTION_VERBS and not t.in_mention and nxt != "of"


def _bare(p: Phrase) -> bool:
    """A move of a verb alone ("go", "keep going"): it joins the landmark it governs
    ("face the window" has its own object, "go down the hall" its path)."""
    words = [w for w in p.words() if w not in V.WAY_WORDS]  # "make your way", "get yourself"
    return not p.has_direction() and not any(
        w in V.PHRASE_STARTERS or w in V.DETERMINERS for w in words[1:]
    )


def merge_motion(ps: list[Phrase]) -> list[Phrase]:
    """A move's verb, direction and path words form one phrase; rooms and objects stay apart.

    A bare verb ("go", "head") joins the mention phrase after it: "go into the bedroom" is
    one room phrase, "look on the little table" one furniture phrase. A furniture item the
    move goes to, past or round is its landmark, and the phrase stays a move: "walk towards
    the dresser", "go past the desk chair", "turn left at the bed" (but not an item the
    object is on: "look on the table"). A door takes its side ("go in the door on your
    left"); after "and", a path phrase is a move of its own with the verb left out ("go up
    the hall and in the door on the right"). After the first landmark (but for path words:
    "walk past the couch through the door"), or a side phrase after a move that has its
    direction ("look at the back of the room" + "on your right"), the phrases are static
    again; so they are after a negated phrase. A self-repair after a move stays a phrase of
    its own, a move too unless it names an item the object is on ("go past the door, no
    wait, through it"; "go over to the bookcase, no, the armchair").
    """
    out: list[Phrase] = []
    for k, p in enumerate(ps):
        last = out[-1] if out else None
        if last is not None and last.motion and p.toks[0].repair:
            p.motion = not p.negated and (
                not p.mentions or (_landmark_of(p) and not targets.is_support(p.words()))
            )
            out.append(p)
            continue
        way = not p.mentions and not p.negated and p.words()[0] in V.PATH_PREPOSITIONS
        if last is not None and (
            (not last.motion and any(not q.motion for q in out))
            or (targets.landmark(last) and not way)  # "walk past the couch through the door"
        ):
            out.extend(ps[k:])
            break
        prev = last if last is not None and last.motion else None
        if p.negated:
            out.append(p)
        elif not p.mentions:
            if prev is not None and not (p.after_and and _opens_way(p)):
                if is_side(p) and prev.has_direction() and prev.words()[-1] not in V.DOORS:
                    out.extend(ps[k:])
                    break
                prev.toks.extend(p.toks)
            else:
                p.motion = True
                out.append(p)
        elif prev is not None and not p.after_comma and (_bare(prev) or _landmark_of(p)):
            prev.toks.extend(p.toks)
            prev.mentions = p.mentions
            prev.motion = _landmark_of(p) and not targets.is_support(prev.words())
        else:
            # "go round the back of the sofa": the verb and its landmark in one phrase
            p.motion = verb_at(p.toks, 0) and _landmark_of(p) and not targets.is_support(p.words())
            out.append(p)
    return out


def _opens_way(p: Phrase) -> bool:
    """A path phrase after "and" in a move: "and in the door", "and through the kitchen"."""
    return p.words()[0] in V.WAY_OPENERS


def _landmark_of(p: Phrase) -> bool:
    """A phrase naming furniture only, not an item the object is on ("on the table")."""
    return all(m[0] == "furniture" for m in p.mentions) and p.words()[0] not in V.ON_WORDS


def join_paths(ps: list[Phrase]) -> list[Phrase]:
    """A path phrase without a direction joins the direction phrase after it: "through the
    door" + "on the right" is one reference ("the living room through the door on the
    right")."""
    out: list[Phrase] = []
    for p in ps:
        prev = out[-1] if out else None
        if (
            prev is not None
            and not prev.motion
            and not prev.mentions
            and not prev.negated
            and _is_path(prev)
            and not p.mentions
            and not p.motion
            and not p.negated
            and not p.toks[0].repair
            and p.has_direction()
        ):
            prev.toks.extend(p.toks)
            prev.path = True
            continue
        out.append(p)
    return out


def _is_path(p: Phrase) -> bool:
    """A way without a direction of its own: "through the door", "down the hall", "the
    second door", "in the door", "in through the doorway" (no locative preposition: "by the
    door" is a place; the "in" of a door phrase is the way in, not a direction)."""
    words = p.words()
    if words[0] in V.WAYS_IN and words[-1] in V.DOORS:
        words = words[1:]
    elif p.has_direction():
        return False
    if any(w in V.DIRECTION_WORDS for w in words):
        return False
    if words[0] in V.PATH_PREPOSITIONS:
        return True
    return any(w in V.DOORS for w in words) and not any(w in V.PHRASE_STARTERS for w in words)


def _merged(ps: list[Phrase], belongs) -> list[Phrase]:
    """The phrases, each that ``belongs(prev, p)`` to the one before it joined to it (its
    words and mentions appended)."""
    out: list[Phrase] = []
    for p in ps:
        if out and belongs(out[-1], p):
            out[-1].toks.extend(p.toks)
            out[-1].mentions = out[-1].mentions + p.mentions
            continue
        out.append(p)
    return out


def _ends_in_furniture(p: Phrase) -> bool:
    return bool(p.mentions) and p.mentions[-1][0] == "furniture"


def join_coordinated(ps: list[Phrase]) -> list[Phrase]:
    """ "opposite the sink" + "and the cooker": an item named after "and" with nothing of
    its own shares the relation before it (one phrase; the relation's first item is its
    reference)."""

    def shares(prev: Phrase, p: Phrase) -> bool:
        own = [t.norm for t in p.toks if not t.in_mention]
        return (
            p.after_and
            and not (p.negated or prev.negated)
            and [m[0] for m in p.mentions] == ["furniture"]
            and all(w in V.DETERMINERS for w in own)
            and _ends_in_furniture(prev)
            and bool(set(prev.words()) & V.RELATION_WORDS)
        )

    return _merged(ps, shares)


def join_kept_sides(ps: list[Phrase]) -> list[Phrase]:
    """ "keep the bed" + "on your right": the item a walk keeps on one side and that side are
    one phrase (the walk's guidance)."""

    def kept(prev: Phrase, p: Phrase) -> bool:
        return (
            not p.negated
            and bool(set(prev.words()[:2]) & V.KEEPING_VERBS)
            and any(m[0] == "furniture" for m in prev.mentions)
            and is_side(p)
        )

    return _merged(ps, kept)


def join_appositives(ps: list[Phrase]) -> list[Phrase]:
    """A furniture name after a comma, without a preposition or verb of its own, restates
    the item before it and joins its phrase: "go past the chair, the desk chair", "on the
    table, the round table", "on the table, the tall skinny one" (not "the one closer to the
    desk", a relation, nor "the couch is behind it", a statement of its own)."""

    def restated(prev: Phrase, p: Phrase) -> bool:
        return (
            p.after_comma
            and not (prev.negated or p.negated or p.toks[0].repair)
            and _ends_in_furniture(prev)
            and _restates(p)
        )

    return _merged(ps, restated)


def _restates(p: Phrase) -> bool:
    """A determiner, adjectives and one furniture name, nothing after it: "the desk chair";
    or adjectives and "one": "the tall skinny one"."""
    own = [t.norm for t in p.toks if not t.in_mention]
    if not own or own[0] not in V.DETERMINERS:
        return False
    if not p.mentions:  # "one" is a word of no adjective: only its last
        return len(own) > 2 and own[-1] == "one" and not set(own[1:-1]) & V.NOT_ADJECTIVES
    return (
        not set(own) & V.NOT_ADJECTIVES
        and [m[0] for m in p.mentions] == ["furniture"]
        and p.toks[-1].in_mention == "furniture"
    )
