"""Clauses: where a description's moves begin and end.

A clause ends at a sentence mark, at a conjunction that starts a new move ("and turn",
"then you'll"), and where a new clause starts without one: an imperative motion verb
("go down the hall go through the door"), or a subject with its verb ("to the right you'll
find ..."). A clause about the addressee's own arrival ("when you walk in", "once you get
there") is a perspective clause: no chunk, no move; one of a posture ("if you sat in the
recliner", "if you were lying in bed") is an imagined viewpoint, kept apart. A clause's
phrases are found in ``phrases``. A condition whose consequence is an overshoot ("if you
hit the wall at the bottom you went way too far") bounds the walk beyond the target: both
clauses are dropped. So is the speaker's story of where they sat ("I was sitting at the
dining table when ..."), but for the rooms it names.
"""

from __future__ import annotations

from dataclasses import dataclass

from services.parser import vocabulary as V
from services.parser.tokens import CLOSE_PUNCT, Tok, word_at
from shared.lexicon import contains


@dataclass
class Clause:
    toks: list[Tok]
    subordinate: bool = False  # opened by "when/if/once ... you"
    perspective: bool = False  # "when you walk in": not a chunk
    imagined: bool = False  # "if you sat in the recliner": a viewpoint imagined in an item
    after: str = ""  # the mark before it: "." (or the text's start), "," or "" (none)


def _subordinator(toks: list[Tok], i: int) -> int:
    """Length of a subordinator of an addressee clause at ``i`` ("when you", "as soon as
    you", "once inside"), 0 if none."""
    words = [t.norm for t in toks[i : i + 4]]
    n = 0
    for phrase in V.SUBORDINATOR_PHRASES:
        if tuple(words[: len(phrase)]) == phrase:
            n = len(phrase)
    if not n and words and words[0] in V.SUBORDINATORS:
        n = 1
    if not n or toks[i].in_mention:
        return 0
    nxt = word_at(toks, i + n)
    if nxt in V.ADDRESSEES or (words[0] == "once" and nxt in V.PERSPECTIVE_PARTICLES):
        return n
    return 0


def _is_noun(toks: list[Tok], i: int) -> bool:
    """A motion word used as a noun: "a step", "the head of", "a sharp left turn", "a quick
    look" (but "on the left turn right": after a preposition's noun phrase, a verb)."""
    prev = word_at(toks, i - 1)
    if prev in V.DETERMINERS or prev.isdigit():
        return True
    if toks[i].norm not in V.NOUN_VERBS:
        return False
    j = i - 1
    while j >= 0 and word_at(toks, j) in V.TURN_ADJECTIVES:
        j -= 1
    return (
        j < i - 1
        and word_at(toks, j) in V.DETERMINERS
        and word_at(toks, j - 1) not in V.PHRASE_STARTERS
    )


def _opens_move(toks: list[Tok], i: int) -> bool:
    """An imperative verb starting a move without "and" or a comma: "... the hall go ..."."""
    t = toks[i]
    if t.in_mention or t.norm not in V.MOTION_VERBS | V.IMPERATIVE_OPENERS:
        return False
    prev = word_at(toks, i - 1)
    if not prev or _is_noun(toks, i):
        return False
    return prev not in (
        V.NO_MOVE_BEFORE
        | V.SUBJECTS
        | V.AUXILIARIES
        | V.DETERMINERS
        | V.MOTION_VERBS
        | V.IMPERATIVE_OPENERS
        | V.FIND_VERBS
        | V.CLAUSE_CONJUNCTIONS
    )


def _opens_subject(toks: list[Tok], i: int) -> bool:
    """A subject and its verb start a clause: "to your right you will find ...",
    "turn right it's on the table" (but not "the mug it's on", a resumptive pronoun)."""
    t = toks[i]
    if t.norm not in V.SUBJECTS or t.in_mention:
        return False
    nxt = word_at(toks, i + 1)
    if nxt not in V.AUXILIARIES | V.FIND_VERBS | V.MOTION_VERBS | V.COPULAS:
        return False
    if t.norm in V.PRONOUN_SUBJECTS and nxt not in V.COPULAS | V.AUXILIARIES:
        return False
    if i == 0:
        return False
    if toks[i - 1].punct:  # after a comma: a new clause, unless a resumptive pronoun
        before = toks[i - 2] if i >= 2 else None
        return not (
            t.norm in V.THING_PRONOUNS and before is not None and before.in_mention == "object"
        )
    if t.norm in V.THING_PRONOUNS and toks[i - 1].in_mention == "object":
        return False  # "the mug it's on": resumptive, joins the object phrase
    prev = toks[i - 1].norm
    return prev not in (
        V.PHRASE_STARTERS | V.CONTINUERS.keys() | V.FIND_VERBS | V.NO_MOVE_BEFORE | V.THANKS
    )


def _opens_statement(toks: list[Tok], i: int) -> bool:
    """After a conjunction, a noun phrase and its copula: "face the window and the statue
    is on the table" (not "between the bed and the dresser")."""
    if word_at(toks, i + 1) not in V.DETERMINERS:
        return False
    for j in range(i + 2, min(i + 8, len(toks))):
        w = toks[j]
        if w.norm in V.COPULAS and not w.in_mention:
            return True
        if w.punct or w.norm in V.PHRASE_STARTERS or w.norm in V.CLAUSE_CONJUNCTIONS:
            return False
    return False


def _mark_before(toks: list[Tok], i: int) -> str:
    """The mark before ``toks[i]``: "." at a sentence mark or the start, "," or ""."""
    if i == 0 or (toks[i - 1].punct and toks[i - 1].norm in CLOSE_PUNCT):
        return "."
    return "," if toks[i - 1].punct else ""


def clauses(toks: list[Tok]) -> list[Clause]:
    out: list[Clause] = [Clause([], after=".")]
    between = False
    i = 0
    while i < len(toks):
        t = toks[i]
        if t.punct and t.norm in CLOSE_PUNCT:
            out.append(Clause([], after="."))
            between = False
            i += 1
            continue
        if t.norm == "between":
            between = True
        n = _subordinator(toks, i)
        if n:
            out.append(Clause([], subordinate=True, after=_mark_before(toks, i)))
            i += n
            continue
        nxt = word_at(toks, i + 1)
        starts_move = nxt in V.MOTION_VERBS | V.SUBJECTS | {"then"}
        if (
            t.norm in V.CLAUSE_CONJUNCTIONS
            and not t.in_mention
            and (starts_move or t.norm == "then" or _opens_statement(toks, i))
            and not (between and t.norm == "and")
        ):
            out.append(Clause([]))
            i += 1
            continue
        if t.punct and t.norm == "," and nxt in V.MOTION_VERBS:
            out.append(Clause([], after=","))
            i += 1
            continue
        if out[-1].toks and (_opens_move(toks, i) or _opens_subject(toks, i)):
            out.append(Clause([]))
        out[-1].toks.append(t)
        i += 1
    result: list[Clause] = []
    for c in _without_overshoots([_without_story(c) for c in out]):
        if c.subordinate:
            result.extend(_perspective(c))
        else:
            result.append(c)
    return [c for c in result if any(not t.punct for t in c.toks)]


def _without_story(c: Clause) -> Clause:
    """The clause without the speaker's story of where they sat or lay ("I was sitting at
    the dining table", "he'd been lying on the sofa"): from its subject to the next mark,
    conjunction or subordinator, but for the rooms it names."""
    toks = c.toks
    for i, t in enumerate(toks):
        if t.norm not in V.NARRATORS or t.in_mention:
            continue
        j = i + 1
        while j < len(toks) and toks[j].norm in V.POSTURE_BEFORE | V.AUXILIARIES:
            j += 1
        if j >= len(toks) or toks[j].norm not in V.POSTURE_VERBS or _puts(toks, j + 1):
            continue
        k = j + 1
        stops = V.CLAUSE_CONJUNCTIONS | V.SUBORDINATORS
        while k < len(toks) and not toks[k].punct and toks[k].norm not in stops:
            k += 1
        kept = _rooms_of(toks[i:k])
        return Clause(toks[:i] + kept + toks[k:], c.subordinate, c.perspective, c.imagined, c.after)
    return c


def _rooms_of(toks: list[Tok]) -> list[Tok]:
    """The rooms a story names, with their prepositions ("in the guest room"): where the
    speaker was is often where the object is, and a room's items tell the rest."""
    keep: set[int] = set()
    for n, t in enumerate(toks):
        if t.in_mention == "room":
            keep.add(n)
            m = n - 1
            while m >= 0 and m not in keep and toks[m].norm in V.DETERMINERS | V.PHRASE_STARTERS:
                keep.add(m)
                m -= 1
    return [t for n, t in enumerate(toks) if n in keep]


def _puts(toks: list[Tok], m: int) -> bool:
    """The posture verb takes the object ("I laid it on the bed", "she sat the vase on the
    shelf"): a placing, not a story of where someone sat."""
    while m < len(toks) and toks[m].norm in V.POSTURE_PARTICLES:
        m += 1
    if m < len(toks) and toks[m].norm in V.DETERMINERS:
        m += 1
    return m < len(toks) and (toks[m].norm in V.OBJECT_PRONOUNS or toks[m].in_mention == "object")


def _overshoots(c: Clause) -> bool:
    """The clause says the walk went too far ("you went way too far"; not "not too far")."""
    words = [t.norm for t in c.toks]
    for cue in V.OVERSHOOT:
        i = contains(words, cue)
        if i >= 0 and (i == 0 or words[i - 1] not in V.NEGATIONS):
            return True
    return False


def _without_overshoots(out: list[Clause]) -> list[Clause]:
    """The clauses without a condition that says where the walk has gone too far, nor its
    consequence ("if you reach the window, you've gone too far")."""
    drop: set[int] = set()
    for k, c in enumerate(out):
        if not _overshoots(c):
            continue
        if c.subordinate:
            drop.add(k)
        elif k and out[k - 1].subordinate and c.after != ".":
            drop |= {k - 1, k}
    return [c for k, c in enumerate(out) if k not in drop]


def _perspective(c: Clause) -> list[Clause]:
    """'when you walk in, look ...': the addressee's arrival is a perspective clause (no
    chunk); 'if you go into the living room ...' names a room, so its move is kept (without
    "if you"). What follows the arrival's particles starts a clause of its own."""
    toks = c.toks
    i = 0
    while i < len(toks) and toks[i].norm in V.SUBJECTS | V.AUXILIARIES:
        i += 1  # "you", "you'll", "you're"
    imagined = _imagined(c, i)
    if imagined:
        return imagined
    body = toks[i:]
    head = body[0].norm if body else ""
    if head not in V.ARRIVAL_VERBS | V.PERSPECTIVE_PARTICLES:
        return [Clause(body, subordinate=True, after=c.after)]  # "if you look right": a move
    j = 0 if head in V.PERSPECTIVE_PARTICLES else 1
    while j < len(body) and body[j].norm in V.PERSPECTIVE_PARTICLES and not body[j].mention:
        if _existential(body, j):
            break  # "before you get there" + "there's a small table"
        j += 1
    j = _origin_end(body, j)
    nxt = body[j] if j < len(body) else None
    if nxt is not None and _subject_of_next(body, j):
        while j > 1 and body[j - 1].norm in V.DETERMINERS:
            j -= 1  # "when you walk in" + "the glasses case is on ..."
    elif nxt is not None and not nxt.punct:
        last = body[j - 1].norm if j else ""
        if (
            (nxt.mention and nxt.mention[0] in ("room", "furniture"))
            or last in V.DETERMINERS
            or last in V.INTO_ROOM_WORDS
        ):
            return [Clause(body, subordinate=True, after=c.after)]  # "if you go into the den"
    rest = body[j:]
    mark = ""
    while rest and rest[0].punct:
        mark, rest = ",", rest[1:]
    return [
        Clause(body[:j], subordinate=True, perspective=True, after=c.after),
        Clause(rest, after=mark),
    ]


def _origin_end(body: list[Tok], j: int) -> int:
    """Past where the arrival comes from, when its clause ends there ("as you come in from
    the dining room", "when you walk in from the hall"): part of the arrival. The words
    after "from" are a short noun phrase (a room or a door: the start room is no mention),
    naming no item and no direction."""
    if j >= len(body) or body[j].norm not in V.ORIGIN_WORDS:
        return j
    k = j + 1
    while k < len(body) and not body[k].punct:
        t = body[k]
        if t.in_mention in ("furniture", "object") or t.norm in V.DIRECTION_WORDS:
            return j
        k += 1
    words = [t.norm for t in body[j + 1 : k] if t.norm not in V.DETERMINERS]
    return k if 0 < len(words) <= ORIGIN_MAX_WORDS else j


ORIGIN_MAX_WORDS = 3  # "from the hall", "from the dining room door"


def _imagined(c: Clause, i: int) -> list[Clause]:
    """ "if you sat in the recliner, the statue would be on ...", "if you were lying in bed":
    a viewpoint imagined in an item. Its clause (after the posture verb and its particles,
    up to a mark or the subject of what follows) is kept apart as ``imagined``: its item is
    a reference, never the target. [] if the clause is no such thing."""
    toks = c.toks
    while i < len(toks) and toks[i].norm in V.POSTURE_BEFORE:
        i += 1
    if i >= len(toks) or toks[i].norm not in V.POSTURE_VERBS or toks[i].in_mention:
        return []
    i += 1
    while i < len(toks) and toks[i].norm in V.POSTURE_PARTICLES:
        i += 1
    j = i
    while j < len(toks) and not toks[j].punct and not _subject_at(toks, j):
        j += toks[j].mention_len or 1
    rest = toks[j:]
    mark = ""
    while rest and rest[0].punct:
        mark, rest = ",", rest[1:]
    return [
        Clause(toks[i:j], subordinate=True, imagined=True, after=c.after),
        Clause(rest, after=mark),
    ]


def _subject_at(toks: list[Tok], j: int) -> bool:
    """A noun phrase at ``j`` that is the subject of what follows: "the statue would be",
    "the mug's" (an object, or a name followed by a copula or an auxiliary)."""
    k = j
    while k < len(toks) and toks[k].norm in V.DETERMINERS and not toks[k].mention:
        k += 1
    if k == j and not toks[j].mention:
        return False
    return k < len(toks) and _subject_of_next(toks, k)


def _existential(toks: list[Tok], i: int) -> bool:
    """ "there" + a copula at ``i``: "there's a table", "there are shelves"."""
    return word_at(toks, i) == "there" and word_at(toks, i + 1) in V.EXISTENTIAL_VERBS


def _subject_of_next(body: list[Tok], j: int) -> bool:
    """Whether the mention at ``j`` is the subject of what follows ("... the mug is on"):
    an object always is, a room or furniture item when a verb follows it."""
    t = body[j]
    if t.mention is None:
        return False
    if t.mention[0] == "object":
        return True
    after = body[j + t.mention_len].norm if j + t.mention_len < len(body) else ""
    return after in V.COPULAS | V.AUXILIARIES
