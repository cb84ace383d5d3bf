"""Raw text to the nested chunk tree of the paper's Table I, with character spans.

Pipeline (``tokens``, ``phrases``, ``joins``, ``targets``, then this module): tokenise
(contractions split, spans kept) -> correct mild misspellings, drop fillers and false starts
-> find mentions of rooms, furniture and objects (longest match over the world's names) ->
split into clauses (sentences, conjunctions that start a new move, an imperative or a
subject that starts a clause without one; perspective clauses set apart) and clauses into
phrases (each opened by a preposition or relation word; a negation's scope is one phrase)
-> join a move's words, a path and its side, an appositive -> label each phrase with a
chunk type (a self-repair replacing a phrase before it: ``repairs``), choose the target
furniture -> nest references under the targets they qualify, each chunk with its typed phrase
(``shared.phrase_reader``: its words read once by the lexicon in the home).

Conventions (also those of the gold corpus): a copula and the preposition right after it
belong to the object phrase ("the fork is in"); a motion clause's verb, direction and path
words form one chunk ("take a right through the door"); moves up to entering a room are
outside-room references (ORMRP), later ones inside-room references (IRMRP); a direction
right after the room ("the living room on the right", "the living room through the door on
the right") is ORMRP, unless an arrival clause follows it ("the bedroom, on the left as you
come in": the view inside, IRMRP). A perspective clause ("when you walk in") is no chunk and
no move. A move to a furniture item ("walk towards the dresser") is a move, not the target;
the target furniture is chosen in ``targets``. A negated phrase ("not the big table") is kept
with its negation word, only ever as a reference (FURRP, IRMRP or OBRP) that the reasoner
reads as no constraint; a negated room or move is dropped. The item of an imagined viewpoint
("if you sat in the recliner, ... at your right hand") is a reference (FURRP), never the
target, so that "your right" may be read from it. A door and its side before entering
("Hall, first door right") is the room's side (ORMRP), and what follows is through that
door. The chunker never raises.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from services.parser import joins, repairs, targets
from services.parser import vocabulary as V
from services.parser.clauses import Clause, clauses
from services.parser.phrases import Phrase, phrases
from services.parser.places import read_places
from services.parser.telling import read_telling
from services.parser.tokens import Tok, clean, mark_mentions, tokenize
from shared.schema import Chunk, Instruction, PlaceCue, TellingCue

__all__ = ["ChunkResult", "chunk_text", "tokenize"]


@dataclass(frozen=True, kw_only=True)
class ChunkResult:
    chunks: list[Chunk]
    ok: bool
    message: str
    place: list[PlaceCue] = field(default_factory=list)  # where on its support the object is
    telling: list[TellingCue] = field(default_factory=list)  # what lies on the item, or not


def _is_motion(clause: list[Tok]) -> bool:
    """Whether the clause is a move: a motion verb among its first words ("then you'll go")."""
    words = [t for t in clause if not t.punct]
    for k, t in enumerate(words[:4]):
        if t.norm in V.MOTION_VERBS and not t.in_mention:
            return joins.verb_at(words, k)  # not "head of bed"
        if t.norm not in V.BEFORE_VERB:
            return False
    return False


def _label(cls: list[Clause]) -> list[Phrase]:
    """Phrases of every clause, labelled with chunk types; unlabelled ones dropped."""
    labelled: list[Phrase] = []
    entered = False  # the description has moved the addressee into a room
    turned = False
    arrived = False  # a perspective clause ("when you walk in") since the room was named
    item: Phrase | None = None  # the last furniture item a pronoun may refer back to
    referent: Phrase | None = None  # the item the object is said to be on ("on it")
    held: Phrase | None = None  # the first item said to have an object on it
    before: dict[int, tuple[Phrase, tuple[bool, bool, bool]]] = {}  # the route's state
    for ci, clause in enumerate(cls):
        if clause.perspective:
            arrived = True
            entered = entered or _enters(clause)
            continue
        ps = phrases(clause.toks)
        if clause.imagined:  # "if you sat in the recliner": the viewer's seat, a reference
            for p in ps:
                if any(m[0] == "furniture" for m in p.mentions):
                    p.kind, p.viewpoint = "FURRP", True
                    labelled.append(p)
            continue
        if _is_motion(clause.toks):
            ps = joins.merge_motion(ps)
        ps = joins.join_kept_sides(joins.join_coordinated(joins.join_paths(ps)))
        ps = joins.join_appositives(ps)
        described = False  # the clause describes a furniture item: "the sofa's on the right"
        passing = False  # a verb of passing said in the clause: the rooms it lists are passed
        item_before, named = item, []  # the item before the clause, and those it names
        for k, p in enumerate(ps):
            replaced = repairs.apply(labelled[-1], p) if repairs.is_repair(p) and labelled else ""
            state = (entered, turned, arrived)
            if replaced:
                prev = labelled.pop()
                item = None if item is prev else item
                got = before.get(id(prev))
                state = got[1] if got is not None and got[0] is prev else state
            if replaced == "slot":  # "go over to the bookcase, no, the armchair": its role
                before[id(p)] = (p, state)
                labelled.append(p)
                if targets.antecedent(p):
                    item = p
                    named.append(p)
                continue
            if replaced == "move":  # "go past the door, no wait, go through it"
                entered, turned, arrived = state  # the route again from the old move
            before[id(p)] = (p, (entered, turned, arrived))
            kinds = [m[0] for m in p.mentions]
            words = p.reading or p.words()
            if described and (not kinds or (kinds == ["furniture"] and p.after_and)):
                continue  # where that item (and one listed with it) is, not the object
            if labelled and labelled[-1].negated and _about_the_denied(words):
                continue  # "not the one with the plant on it, that's the near one"
            if p.negated:
                p.kind = _negated_kind(p)
            elif "object" in kinds:
                p.kind = "OBTP"
                _absorb_copula(p, ps, k)
            elif "room" in kinds and _room_wall(p):
                p.kind = "IRMRP"  # "the kitchen side of the bed": a side of the room it is in
            elif "room" in kinds and (
                words[0] in V.PASSING or (passing and not set(words) & V.INTO_WORDS)
            ):
                # "go past the kitchen", "you'll pass four doors: the living room, the
                # kitchen and the office": the way (read as passed: "past the kitchen")
                p.kind = "IRMRP" if entered else "ORMRP"
                if words[0] not in V.PASSING | V.PASSING_VERBS:
                    p.reading = [V.PASSED_READING, *words]
            elif "room" in kinds:
                p.kind = "ORMTP"
                entered, arrived = True, False
            elif "furniture" in kinds and not p.motion:
                support = targets.is_support([p.lost, *words] if p.lost else words)
                # "the sofa's on the right": furniture as a copula's subject is a landmark
                subject = not p.lost and words[-1] in V.COPULAS
                p.kind = "FURTP" if support and not subject else "FURRP"
                # "you'll have the fridge and the cooker on your right": items described too
                had = bool(set(targets.head(words)) & V.DESCRIBING_VERBS)
                described = described or subject or had
            elif p.motion:  # a move, also one to a furniture item ("walk towards the dresser")
                is_turn = any(w in V.SIDE_WORDS for w in words)
                enters = any(w in V.ENTERING for w in words)
                p.kind = "IRMRP" if entered else "ORMRP"
                if enters or (is_turn and not turned):
                    entered = True
                turned = turned or is_turn
            elif _relation_to_pronoun(words):
                p.kind = "FURRP"  # "next to it", "behind that": the reasoner resolves "it"
            elif _by_the_door(words) and (
                entered or (labelled and labelled[-1].kind in ("FURTP", "FURRP"))
            ):
                # "on the table by the door", "the bedside table nearest the door, in the
                # bedroom": the room's near side
                p.kind = "IRMRP"
            elif _gives_height(words):
                p.kind = "IRMRP"  # "about waist high": how high the support's top is
            elif p.has_direction():
                after_room = bool(labelled) and labelled[-1].kind == "ORMTP" and not arrived
                if after_room and (p.path or not any(w in V.ROOM_REGION_WORDS for w in words)):
                    p.kind = "ORMRP"  # "the living room (through the door) on the right"
                elif (p.path or _door_side(words)) and not entered:
                    p.kind = "ORMRP"  # "it's the first door on the right": the room's side
                    entered = True  # what follows is through that door
                else:
                    p.kind = "IRMRP"
            passing = passing or bool(set(words) & V.PASSING_VERBS)
            if not p.kind:
                continue
            if not replaced and repairs.is_repair(p) and labelled and labelled[-1].kind == p.kind:
                labelled.pop()  # "by the window, I mean by the armchair"
            labelled.append(p)
            if targets.antecedent(p) or (k == 0 and clause.after == "." and _named_alone(p)):
                item = p  # "Bedside tbl in L corner, phone on it": a note's item, named
                named.append(p)
        side = ps[-1] if ps and ps[-1].kind == "ORMRP" and not ps[-1].motion else None
        if side is not None and joins.is_side(side) and _arrival_follows(cls, ci):
            side.kind = "IRMRP"  # "the bedroom, on the left as you come in": the view inside
        back, at = targets.refers_back_at(clause.toks)
        # what the pronoun refers back to is named before it ("the remote is on the one in the
        # corner, on the side of the bed": the kind introduced before, not the bed)
        it = item
        if any(q is item for q in named) and item.start >= at:
            it = next((q for q in reversed(named) if q.start < at), item_before)
        if it is not None and (back == "it" or (back == "there" and targets.existential(it))):
            referent = it
        held = held or targets.holder(labelled, clause.toks)
    targets.choose(labelled, referent, held)
    return labelled


def _named_alone(p: Phrase) -> bool:
    """A furniture item named with no word before it but a determiner, opening a sentence
    ("Bedside table in the left corner."): a note's way of introducing it."""
    toks = [t for t in p.toks if t.norm not in V.DETERMINERS]
    return bool(toks) and toks[0].in_mention == "furniture" and not (p.negated or p.lost)


def _about_the_denied(words: list[str]) -> bool:
    """A phrase opening with a demonstrative and a copula ("that's the near one", "that one's
    by the door"): after a denied item, it says where the denied item is."""
    if not words or words[0] not in V.DEMONSTRATIVES:
        return False
    rest = words[2:] if words[1:2] == ["one"] else words[1:]
    return bool(rest) and rest[0] in V.COPULAS


def _relation_to_pronoun(words: list[str]) -> bool:
    """A relation to an item named before, by a pronoun: "next to it", "right behind it",
    "in front of that one", "at its foot" (not "on it": the object's support)."""
    if not words or words[0] in V.ON_WORDS:
        return False
    pronoun = words[-1] in V.ITEM_PRONOUNS or "its" in words
    return pronoun and bool(set(words) & V.RELATION_WORDS)


def _room_wall(p: Phrase) -> bool:
    """A room named for the side or wall facing it ("on the kitchen side of the bed", "near
    the lounge wall") or a wall between two rooms ("between the bedroom and the hall"): a
    place in the room the object is in, not a room to go to."""
    toks = p.toks
    rooms = [i for i, t in enumerate(toks) if t.mention and t.mention[0] == "room"]
    words = {t.norm for t in toks}
    if "between" in words and "and" in words and not any(m[0] == "furniture" for m in p.mentions):
        return True  # the start room ("the hall") is no mention: one room may be all there is
    for i in rooms:
        j = i + max(toks[i].mention_len, 1)
        if j < len(toks) and toks[j].norm in V.ROOM_SIDE_WORDS:
            return True
    return False


def _gives_height(words: list[str]) -> bool:
    """ "about waist high", "at knee height": a height the body gives."""
    pairs = zip(words, words[1:], strict=False)
    return any(w in V.BODY_HEIGHTS and nxt in V.HEIGHT_WORDS for w, nxt in pairs)


def _door_side(words: list[str]) -> bool:
    """A door and its side in one phrase: "first door right", "the left door" (terse)."""
    return any(w in V.DOORS for w in words) and any(w in V.SIDE_WORDS for w in words)


def _by_the_door(words: list[str]) -> bool:
    """A place in the room by its door: "by the door", "near the doorway", "close to the
    entrance" (not a way through it: "through the door")."""
    return len(words) >= 2 and words[0] in V.NEAR_DOOR and words[-1] in V.DOORS


def _enters(clause: Clause) -> bool:
    """A perspective clause of entering: "as you come in", "when you walk through the door"."""
    return any(t.norm in V.ENTERING_PERSPECTIVE for t in clause.toks)


def _arrival_follows(cls: list[Clause], ci: int) -> bool:
    """Whether an arrival clause qualifies the end of clause ``ci``: right after it ("on the
    left as you come in", "on your right when you walk in, out in the room"), or after a
    comma when it ends the sentence ("on the left, as you walk in."). After a sentence mark,
    or when it runs on into the next clause ("on your left when you walk in look right";
    "..., when you walk in, look right"), it leads into what follows."""
    if ci + 1 >= len(cls) or not cls[ci + 1].perspective or not _enters(cls[ci + 1]):
        return False
    after = cls[ci + 2].after if ci + 2 < len(cls) else "."
    if cls[ci + 1].after == "":
        return after != ""
    return cls[ci + 1].after == "," and after == "."


def _negated_kind(p: Phrase) -> str:
    """A negated phrase is only a reference, kept with its negation word ("not the big
    table": FURRP; "not right up against a wall": IRMRP; "not the one with the lamp": OBRP),
    so that it never becomes a target, a room side or a move; a negated room or move ("not
    the den", "don't turn left") is dropped."""
    kinds = {m[0] for m in p.mentions}
    words = [t.norm for t in p.toks if not t.in_mention]
    if "room" in kinds or any(w in V.MOTION_VERBS for w in words):
        return ""
    if "furniture" in kinds:
        return "FURRP"
    if "object" in kinds:
        return "OBRP"
    if p.has_direction() or any(w in V.ROOM_REGION_WORDS for w in words):
        return "IRMRP"
    return ""


def _absorb_copula(p: Phrase, ps: list[Phrase], k: int) -> None:
    """'the fork is' + 'in ...' -> 'the fork is in': the copula's preposition joins OBTP."""
    # "the mug, it's on ...": a resumptive pronoun and copula join the object phrase
    while (
        k + 1 < len(ps)
        and not ps[k + 1].mentions
        and set(ps[k + 1].words()) <= V.COPULAS | V.RESUMPTIVE
    ):
        p.toks.extend(ps.pop(k + 1).toks)
    if k + 1 >= len(ps) or p.toks[-1].norm not in V.COPULAS:
        return
    nxt = ps[k + 1]
    first = nxt.toks[0] if nxt.toks else None
    if (
        first is not None
        and first.norm in V.PHRASE_STARTERS
        and first.norm not in V.ADVERB_STARTERS
        and not first.mention
    ):
        p.toks.append(nxt.toks.pop(0))
        nxt.lost = first.norm  # "the vase is behind" + "the sofa": still a relation
        if not nxt.toks:
            ps.pop(k + 1)


def _nest(phrases: list[Phrase], text: str, names: V.Names) -> list[Chunk]:
    def chunk(p: Phrase, children: list[Chunk]) -> Chunk:
        said = text[p.start : p.end]
        norm = " ".join(p.reading or [t.norm for t in p.toks if not t.punct])
        return Chunk(
            type=p.kind,
            text=said,
            start=p.start,
            end=p.end,
            children=children,
            norm=norm,
            phrase=names.reader.read(norm or said, p.kind),  # the lexicon's one reading
        )

    ormtp = next((p for p in phrases if p.kind == "ORMTP"), None)
    furtp = next((p for p in phrases if p.kind == "FURTP"), None)
    obtp = next((p for p in phrases if p.kind == "OBTP"), None)
    parent_of: dict[int, Phrase] = {}
    for p in phrases:
        if p.kind == "ORMRP" and ormtp is not None and not p.motion:
            parent_of[id(p)] = ormtp
        elif p.kind in ("FURRP", "IRMRP") and furtp is not None and not p.motion:
            parent_of[id(p)] = furtp
        elif p.kind == "OBRP" and obtp is not None:
            parent_of[id(p)] = obtp
    kids: dict[int, list[Phrase]] = {}
    for p in phrases:
        if id(p) in parent_of:
            kids.setdefault(id(parent_of[id(p)]), []).append(p)
    return [
        chunk(p, [chunk(c, []) for c in kids.get(id(p), [])])
        for p in phrases
        if id(p) not in parent_of
    ]


def chunk_text(text: str, names: V.Names) -> ChunkResult:
    """Chunk ``text``; never raises. ``ok`` is False (with a reason) when nothing is found."""
    try:
        if not isinstance(text, str):
            return ChunkResult(chunks=[], ok=False, message="the description is not text")
        if len(text) > Instruction.MAX_TEXT_CHARS:
            limit = Instruction.MAX_TEXT_CHARS
            message = f"description of {len(text)} characters exceeds {limit}"
            return ChunkResult(chunks=[], ok=False, message=message)
        toks = clean(tokenize(text), names)
        mark_mentions(toks, names)
        labelled = _label(clauses(toks))
        _mark_object_references(labelled)
        chunks = _nest(labelled, text, names)
        if not chunks:
            return ChunkResult(
                chunks=[], ok=False, message="no spatial chunk found in the description"
            )
        furtp = next((p for p in labelled if p.kind == "FURTP"), None)
        place, supports = [], frozenset()
        if furtp is not None:
            supports = frozenset(c for k, c in furtp.mentions if k == "furniture")
            place = read_places(toks, furtp.start, supports)
        telling = read_telling(toks, supports)
        message = f"{len(labelled)} chunks"
        return ChunkResult(chunks=chunks, ok=True, message=message, place=place, telling=telling)
    except Exception as exc:  # the contract is: never raise on any input
        return ChunkResult(
            chunks=[], ok=False, message=f"chunker fault: {type(exc).__name__}: {exc}"
        )


def _mark_object_references(phrases: list[Phrase]) -> None:
    """A second small object named ('next to the lamp') is an object reference phrase."""
    seen = False
    for p in phrases:
        if p.kind == "OBTP":
            if seen:
                p.kind = "OBRP"
            seen = True
