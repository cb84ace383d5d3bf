"""The target furniture: which furniture phrase is the FURTP, the item the object is on.

In order of preference:

1. the item a pronoun of support refers back to: "there's a small table by the bed, the
   glasses are on it", "walk over to the end table, it's sitting on top" (the last item
   introduced, by "there is", "it's", a verb of seeing, a move to it, a support phrase, a
   copula it is the subject of ("the chest of drawers is against the wall") or "to" after a
   move ("..., around the chair, to the desk"), before "on it", "on that", "on top", "on
   the one in the corner", or a part said without its item ("the pills are on the left
   end"); an item named after the pronoun is not what it refers back to; "there" refers
   back only to an item introduced by "there is", as it may point at a region: "go to the
   far corner, past the couch; it's there"; the "on it" of an object telling an item
   apart, "not the one with the bowl on it", is no pronoun of the fetched object's
   support);
   then an item said to have an object on it ("the little table at the end of the sofa
   has the clicker on it", "a bedside table with the wallet on it"), unless the object is
   said to be on an item ("on the bed");
2. the object's own support, the support phrase right after the object phrase ("the statue's
   on the little table", "you'll find the mug on the desk"), over an item named before it
   ("over to the armchair, and the statue's on the little table next to it");
3. the first support phrase ("on the little table", "look on the round table"), one with
   its preposition or verb before a bare noun phrase;
4. an item introduced by "there is" ("there's a table by the window": no other support);
5. the first furniture named that is not the landmark of a move ("walk towards the dresser"
   is a move, never the target unless a pronoun of support refers back to it), and not one
   passed on the way ("past the dining table ... bedside table there"), if there is one.

Every other furniture phrase is a reference (FURRP); a negated one always is, and so is the
item of an imagined viewpoint ("if you sat in the recliner": ``Phrase.reference_only``).
"""

from __future__ import annotations

from services.parser import telling
from services.parser import vocabulary as V
from services.parser.phrases import Phrase
from services.parser.tokens import Tok


def head(words: list[str]) -> list[str]:
    """The words of a phrase before its noun phrase: "next to" of "next to the bed"; a
    motion idiom's own object is skipped ("make your way over to": make over to)."""
    out = []
    k = 0
    while k < len(words):
        w = words[k]
        if w in V.WAY_POSSESSIVES and words[k + 1 : k + 2] == ["way"]:
            k += 2
            continue
        if w in V.WAY_REFLEXIVES:
            k += 1
            continue
        if w in V.DETERMINERS:
            break
        out.append(w)
        k += 1
    return out


def is_support(words: list[str]) -> bool:
    """Whether a furniture phrase names what the object is on ("on the table", "on top of
    the desk", "look on the round table"), not a relation to it ("at the foot of the bed")."""
    h = head(words)
    verbs = 0
    while h and (h[0] in V.MOTION_VERBS or h[0] in V.FIND_VERBS):
        h.pop(0)  # "look on the table", "find it on the desk"
        verbs += 1
    rest = tuple(words[verbs:])
    if any(rest[: len(r)] == r for r in V.RELATION_PHRASES):
        return False  # "on the other side of the bed", "at the foot of the bed"
    if not h or h == ["in"]:
        return True
    return h[0] in V.SUPPORT_PREPOSITIONS and not (set(h) & V.RELATION_WORDS)


def introduced(p: Phrase) -> bool:
    """An item introduced by "there is", a verb of seeing or "it's", with no preposition:
    "there's a small table", "there are shelves", "you'll see a table", "it's the nightstand
    on your right"."""
    h = head(p.words())
    if len(h) == 2 and h[0] in V.ITEM_PRONOUNS and h[1] in V.COPULAS:
        return True  # "then it's the nightstand on your right": the item pointed out
    if not h or set(h) & (V.PHRASE_STARTERS | V.RELATION_WORDS):
        return False
    return existential(p) or bool(set(h) & (V.FIND_VERBS - V.MOTION_VERBS))


def existential(p: Phrase) -> bool:
    """ "there's a small table", "there are shelves" ("theres" is split to there + 's)."""
    words = p.words()
    return len(words) > 2 and words[0] == "there" and words[1] in V.EXISTENTIAL_VERBS


def landmark(p: Phrase) -> bool:
    """A move to a furniture item: "walk towards the dresser", "go past the desk chair"."""
    return p.motion and _names_item(p)


def antecedent(p: Phrase) -> bool:
    """A phrase a pronoun of support may refer back to: an item introduced, moved to,
    named as a support or said where it stands ("the chest of drawers is against the wall";
    "sideboard's there"); not a relation ("by the bed" qualifies the item before it)."""
    if p.reference_only or not _names_item(p):
        return False
    if landmark(p) or introduced(p) or (p.kind == "FURTP" and is_support(p.words())):
        return True
    return subject(p) or destination(p)


def destination(p: Phrase) -> bool:
    """An item a move ends at, its verb said before ("go about five feet, around the chair,
    to the desk"; "over, with the bed on your right, to the nearer of the two bedside
    tables"): "to" or "towards" before it, no relation ("next to", "close to")."""
    h = head(p.words())
    return bool(h) and h[-1] in V.DESTINATIONS and not set(h) & V.RELATION_WORDS


def subject(p: Phrase) -> bool:
    """A furniture item as a copula's subject, with no preposition: "the bed's", "the
    chest of drawers is", "dresser will be"."""
    words = p.words()
    if p.lost or len(words) < 2 or words[-1] not in V.COPULAS:
        return False
    first = next((t for t in p.toks if t.norm not in V.DETERMINERS), None)
    return first is not None and first.in_mention == "furniture"


def refers_back(toks: list[Tok]) -> str:
    """:func:`refers_back_at` without where."""
    return refers_back_at(toks)[0]


def refers_back_at(toks: list[Tok]) -> tuple[str, int]:
    """How a clause puts the object on an item named before: "it" for a pronoun of support
    after a copula or the object ("the cup's on it", "the monitor's on that", "it's sitting
    on top", "grab the vase off it", "you'll find the mug on top of it", "the case is there,
    on top of it", "the laptop's on the left side of it"), "there" for "the vase is there",
    "" if it does not; and where (the character) its support word stands. The pronoun ends
    its clause or comes before a mark ("on the one in the corner" needs neither); the "on it"
    of an object that tells an item apart ("the one with the bowl on it") is none."""
    n = len(toks)

    def ends(j: int) -> bool:
        return j >= n or toks[j].punct or toks[j].norm in V.CLAUSE_CONJUNCTIONS

    def support(j: int, words: set[str]) -> bool:
        """ "on it", "on top", "on top of that", "on the left side of it" (a part of the
        item; or "off it" in ``words``) at ``j``."""
        if j >= n or toks[j].norm not in words:
            return False
        j += 1
        if j + 1 < n and toks[j].norm in V.DETERMINERS and toks[j + 1].norm == "one":
            return True  # "on the one in the back corner": the kind named before
        top = j < n and toks[j].norm == "top"
        j += top
        part = j < n and toks[j].norm in V.DETERMINERS
        k = j + part
        while part and k < n and k < j + 4 and toks[k].norm in V.SUPPORT_PARTS:
            k += 1
        if part and k > j + 1 and k + 1 < n and toks[k].norm == "of":
            top, j = True, k  # "on the left side" + "of it": a part of the item
        elif part and {t.norm for t in toks[j + 1 : k]} & ITEM_PARTS:
            # "the pills are on the left end.", "on the end closest to you": a part said
            # without its item, the one named before
            return ends(k) or toks[k].norm in PART_QUALIFIERS
        if top and j < n and toks[j].norm == "of":
            j += 1
        pronoun = j < n and toks[j].norm in V.ANAPHORS
        return (top or pronoun) and ends(j + pronoun)

    for c, t in enumerate(toks):
        after_object = t.in_mention == "object" and (c + 1 >= n or toks[c + 1].in_mention == "")
        after_object = after_object and not _telling(toks, c)
        if not after_object and (t.norm not in V.COPULAS or t.in_mention):
            continue
        j = c + 1
        while j < n and toks[j].norm in V.COPULAS | V.AFTER_COPULA:
            j += 1  # "it's sitting on top", "the mug is just there"
        w = toks[j].norm if j < n else ""
        if w in V.ANAPHORIC_PLACES and not after_object and ends(j + 1):
            # "there, on top of it": the place restated as a pronoun of support
            after_mark = j + 1 < n and toks[j + 1].norm == ","
            return ("it" if after_mark and support(j + 2, V.ON_WORDS) else "there"), toks[j].start
        if support(j, V.ON_WORDS | V.TAKEN_FROM if after_object else V.ON_WORDS):
            return "it", toks[j].start
    return "", toks[-1].end if toks else 0


def holder(labelled: list[Phrase], toks: list[Tok]) -> Phrase | None:
    """The item said to have a small object on it, in a clause ("the little table at the
    end of the sofa has the clicker on it", "is a bedside table with the wallet on it",
    "the table at the back with my cup on it"): the support, whether the object is the one
    fetched or one that tells the support apart. After "has" the holder is the clause's
    subject, its first item; after "with" the item named last before it. Not a holder: one
    denied ("not the one with the lamp on it", "the other one has a plant on it"), one passed
    ("past the coffee table with the lamp on it") or one the object is by ("next to the
    little table with my plant on it")."""
    n = len(toks)
    for i, t in enumerate(toks):
        if t.norm not in telling.HAS and t.norm not in telling.TELLING:
            continue
        reach = range(i + 1, min(i + 1 + telling.REACH, n))
        k = next((k for k in reach if telling.names_object(toks[k])), -1)
        if k < 0 or any(toks[j].punct for j in range(i + 1, k)):
            continue
        j = k + max(toks[k].mention_len, 1)
        on = j < n and toks[j].norm in V.ON_WORDS
        if not on or not (j + 1 >= n or toks[j + 1].norm in V.ANAPHORS | {"top"}):
            continue
        before = [x.norm for x in toks[max(0, i - telling.REACH) : i] if not x.punct]
        if set(before) & (V.NEGATIONS | telling.OTHER) or t.norm in telling.WITHOUT:
            continue
        items = [p for p in labelled if _names_item(p) and p.toks and p.toks[0].start < t.start]
        items = [p for p in items if p.toks[0].start >= _sentence_start(toks, i)]
        if not items:
            continue
        got = items[0] if t.norm in telling.HAS else items[-1]
        if got.negated or got.reference_only or landmark(got):
            continue
        lead = _lead(got, first=t.norm in telling.HAS)
        if not lead & (V.RELATION_WORDS | V.PASSING | V.PASSING_VERBS):
            return got
    return None


def _lead(p: Phrase, first: bool) -> set[str]:
    """The words before the phrase's item (its first or its last), from its last copula
    on: "next to the" of "next to the little table", "a" of "up by the headboard is a
    nightstand" (a copula restarts: the nightstand is no relation's)."""
    starts = [k for k, t in enumerate(p.toks) if t.mention and t.mention[0] == "furniture"]
    before: list[str] = []
    for t in p.toks[: starts[0] if first else starts[-1]]:
        before = [] if t.norm in V.COPULAS else [*before, t.norm]
    return set(before)


def _names_item(p: Phrase) -> bool:
    return any(m[0] == "furniture" for m in p.mentions)


def _sentence_start(toks: list[Tok], i: int) -> int:
    """Where the sentence holding token ``i`` starts (a character)."""
    k = i
    while k > 0 and not (toks[k - 1].punct and toks[k - 1].norm in V.CLOSE_PUNCT):
        k -= 1
    return toks[k].start if toks else 0


ITEM_PARTS = V.LEX.family("item_parts")  # parts only an item has: "the left end", "the top"
PART_QUALIFIERS = V.LEX.family("part_qualifiers")  # "the end nearest the door"
TELLING_WORDS = telling.TELLING | telling.HAS


def _telling(toks: list[Tok], c: int) -> bool:
    """The object named up to token ``c`` tells an item apart ("not the nightstand with the
    bowl on it", "the one that has the lamp on it"): its "on it" is that item's, not a
    pronoun of the fetched object's support."""
    k = c
    while k > 0 and toks[k - 1].in_mention == "object":
        k -= 1
    return any(toks[j].norm in TELLING_WORDS for j in range(max(0, k - telling.REACH), k))


def choose(labelled: list[Phrase], referent: Phrase | None, held: Phrase | None = None) -> None:
    """Set the FURTP among the labelled phrases (see the module's docstring); ``referent``
    is the item a pronoun of support refers back to, if any; ``held`` the item said to have
    an object on it (:func:`holder`), the support unless the object is said to be on an
    item ("it's on the bed ... the dresser with the plant on it is past the other side")."""
    furn = [p for p in labelled if p.kind in ("FURTP", "FURRP")]
    target = referent if referent is not None and referent in labelled else None
    if target is None and held is not None and held in labelled:
        on = [p for p in furn if p is not held and p.kind == "FURTP" and _on_support(p)]
        target = None if on else held
    if target is None:
        target = _object_support(labelled)
    for rule in (
        lambda p: p.kind == "FURTP" and not p.reference_only and _stated(p),
        lambda p: p.kind == "FURTP" and not p.reference_only,
        lambda p: existential(p) and not p.reference_only,
        lambda p: not p.reference_only and not _passed(p),
        lambda p: not p.reference_only,
    ):
        if target is None:
            target = next((p for p in furn if rule(p)), None)
    for p in furn:
        p.kind = "FURRP"
    if target is not None:
        target.kind, target.motion = "FURTP", False


def _on_support(p: Phrase) -> bool:
    """A support phrase with "on" ("on the bed", "it's on top of the dresser")."""
    return bool(set(head(p.words())) & V.ON_WORDS) and not p.reference_only


def _passed(p: Phrase) -> bool:
    """An item passed on the way ("past the dining table"): the target only if no other is."""
    return bool(set(p.words()) & (V.PASSING | V.PASSING_VERBS))


def _stated(p: Phrase) -> bool:
    """A support phrase with its preposition or verb ("on that long table", "the table"
    after "the fork is on"), not a bare noun phrase ("the settee's ...")."""
    return bool(p.lost or p.reading or head(p.words()))


def _object_support(labelled: list[Phrase]) -> Phrase | None:
    """The support phrase right after the (first) object phrase, if there is one, stated
    with its preposition or verb (not a bare noun phrase: "the mug, the bed's unmade"); after
    a self-repair ("on the nightstand. Hang on, no, that's the tissue box. The pill box is on
    the little side table"), the support the object is said to be on after it."""
    first = next((k for k, p in enumerate(labelled) if p.kind == "OBTP"), -1)
    repaired = [
        k
        for k, p in enumerate(labelled)
        if k > first >= 0 and p.kind in ("OBTP", "OBRP") and _after_repair(labelled, first, k)
    ]
    for k in [*reversed(repaired), first]:
        got = _support_after(labelled, k)
        if got is not None:
            return got
    return None


def _support_after(labelled: list[Phrase], k: int) -> Phrase | None:
    nxt = labelled[k + 1] if 0 <= k < len(labelled) - 1 else None
    if nxt is None or nxt.kind != "FURTP" or nxt.reference_only or not _stated(nxt):
        return None
    return nxt if is_support([nxt.lost, *nxt.words()] if nxt.lost else nxt.words()) else None


def _after_repair(labelled: list[Phrase], first: int, k: int) -> bool:
    """A self-repair ("no, sorry", "hang on, no", "I mean") opens a phrase between the
    object's first phrase and its phrase at ``k``."""
    return any(t.repair for p in labelled[first + 1 : k + 1] for t in p.toks[:1])
