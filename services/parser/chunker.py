"""Raw text to the nested chunk tree of the paper's Table I, with character spans.

Pipeline (``tokens``, ``phrases``, then this module): tokenise (contractions split, spans
kept) -> correct mild misspellings, drop fillers and false starts -> find mentions of rooms,
furniture and objects (longest match over the world's names) -> split into clauses
(sentences, conjunctions that start a new move, an imperative or a subject that starts a
clause without one; perspective clauses set apart) and clauses into phrases (each opened by
a preposition or relation word) -> label each phrase with a chunk type -> nest references
under the targets they qualify.

Conventions (also those of the gold corpus): a copula and the preposition right after it
belong to the object phrase ("the fork is in"); a motion clause's verb, direction and path
words form one chunk ("take a right through the door"); moves up to entering a room are
outside-room references (ORMRP), later ones inside-room references (IRMRP); a direction
right after the room ("the living room on the right", "the living room through the door on
the right") is ORMRP. A perspective clause ("when you walk in") is no chunk and no move.
The chunker never raises.
"""

from __future__ import annotations

from dataclasses import dataclass

from services.parser import vocabulary as V
from services.parser.phrases import Clause, Phrase, clauses, phrases
from services.parser.tokens import Tok, clean, mark_mentions, tokenize
from shared.schema import Chunk, Instruction

__all__ = ["ChunkResult", "chunk_text", "tokenize"]


@dataclass(frozen=True)
class ChunkResult:
    chunks: list[Chunk]
    ok: bool
    message: str


def _is_motion(clause: list[Tok]) -> bool:
    """Whether the clause is a move: a motion verb among its first words ("then you'll go")."""
    for t in [t for t in clause if not t.punct][:4]:
        if t.norm in V.MOTION_VERBS and not t.in_mention:
            return True
        if t.norm not in V.BEFORE_VERB:
            return False
    return False


def _label(cls: list[Clause]) -> list[Phrase]:
    """Phrases of every clause, labelled with chunk types; unlabelled ones dropped."""
    labelled: list[Phrase] = []
    entered = False  # the description has moved the addressee into a room
    turned = False
    arrived = False  # a perspective clause ("when you walk in") since the room was named
    for clause in cls:
        if clause.perspective:
            arrived = True
            entered = entered or any(t.norm in V.ENTERING | {"in"} for t in clause.toks)
            continue
        ps = phrases(clause.toks)
        if _is_motion(clause.toks):
            ps = _merge_motion(ps)
        ps = _join_paths(ps)
        for k, p in enumerate(ps):
            kinds = [m[0] for m in p.mentions]
            words = p.words()
            if "object" in kinds:
                p.kind = "OBTP"
                _absorb_copula(p, ps, k)
            elif "room" in kinds and words[0] in V.PASSING:
                p.kind = "IRMRP" if entered else "ORMRP"  # "go past the kitchen": the way
            elif "room" in kinds:
                p.kind = "ORMTP"
                entered, arrived = True, False
            elif "furniture" in kinds:
                p.kind = "FURTP" if _is_support([p.lost, *words] if p.lost else words) else "FURRP"
            elif p.motion:
                is_turn = any(w in ("left", "right") for w in words)
                enters = any(w in V.ENTERING for w in words)
                p.kind = "IRMRP" if entered else "ORMRP"
                if enters or (is_turn and not turned):
                    entered = True
                turned = turned or is_turn
            elif p.has_direction():
                after_room = bool(labelled) and labelled[-1].kind == "ORMTP" and not arrived
                if after_room and (p.path or not any(w in V.ROOM_REGION_WORDS for w in words)):
                    p.kind = "ORMRP"  # "the living room (through the door) on the right"
                elif p.path and not entered:
                    p.kind = "ORMRP"  # "it's the first door on the right": the room's side
                else:
                    p.kind = "IRMRP"
            if not p.kind:
                continue
            if p.toks[0].repair and labelled and labelled[-1].kind == p.kind:
                labelled.pop()  # "by the window, I mean by the armchair"
            labelled.append(p)
    # The target furniture is the support phrase; without one, the first furniture named.
    furn = [p for p in labelled if p.kind in ("FURTP", "FURRP")]
    if furn and not any(p.kind == "FURTP" for p in furn):
        furn[0].kind = "FURTP"
    seen_target = False
    for p in furn:
        if p.kind == "FURTP":
            if seen_target:
                p.kind = "FURRP"
            seen_target = True
    return labelled


def _is_side(p: Phrase) -> bool:
    """A side phrase: "on your right", "to the left", "on the left-hand side"."""
    words = p.words()
    return (
        not p.mentions
        and bool(words)
        and words[0] in ("on", "to")
        and len(words) <= 5
        and any(w in ("left", "right") for w in words)
    )


def _bare(p: Phrase) -> bool:
    """A move of a verb alone ("go", "keep going"): it joins the landmark it governs
    ("face the window" has its own object, "go down the hall" its path)."""
    words = p.words()
    return not p.has_direction() and not any(
        w in V.PHRASE_STARTERS or w in V.DETERMINERS for w in words[1:]
    )


def _merge_motion(ps: list[Phrase]) -> list[Phrase]:
    """A move's verb, direction and path words form one phrase; mentions stay apart.

    A bare verb ("go", "head") joins the mention phrase after it: "go into the bedroom" is
    one room phrase, "walk past the couch" one furniture phrase. After the first landmark,
    or a side phrase after a move that has its direction ("look at the back of the room" +
    "on your right"), the phrases are static again.
    """
    out: list[Phrase] = []
    for k, p in enumerate(ps):
        if out and not out[-1].motion and any(not q.motion for q in out):
            out.extend(ps[k:])
            break
        prev = out[-1] if out else None
        if not p.mentions:
            if prev is not None and prev.motion:
                if _is_side(p) and prev.has_direction():
                    out.extend(ps[k:])
                    break
                prev.toks.extend(p.toks)
            else:
                p.motion = True
                out.append(p)
            continue
        if prev is not None and prev.motion and _bare(prev) and not p.after_comma:
            prev.toks.extend(p.toks)
            prev.mentions, prev.motion = p.mentions, False
        else:
            out.append(p)
    return out


def _join_paths(ps: list[Phrase]) -> list[Phrase]:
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
            and not prev.has_direction()
            and _is_path(prev)
            and not p.mentions
            and not p.motion
            and p.has_direction()
        ):
            prev.toks.extend(p.toks)
            prev.path = True
            continue
        out.append(p)
    return out


def _is_path(p: Phrase) -> bool:
    """A way: "through the door", "down the hall", "the second door" (no locative
    preposition: "by the door" is a place)."""
    words = p.words()
    if words[0] in V.PATH_PREPOSITIONS:
        return True
    return any(w in V.DOORS for w in words) and not any(w in V.PHRASE_STARTERS for w in words)


def _absorb_copula(p: Phrase, ps: list[Phrase], k: int) -> None:
    """'the fork is' + 'in ...' -> 'the fork is in': the copula's preposition joins OBTP."""
    # "the mug, it's on ...": a resumptive pronoun and copula join the object phrase
    while (
        k + 1 < len(ps)
        and not ps[k + 1].mentions
        and set(ps[k + 1].words()) <= V.COPULAS | {"it", "that", "they", "there"}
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


def _is_support(words: list[str]) -> bool:
    """Whether a furniture phrase names what the object is on ("on the table", "on top of
    the desk", "look on the round table"), not a relation to it ("at the foot of the bed")."""
    head = []
    for w in words:
        if w in V.DETERMINERS:
            break
        head.append(w)
    while head and (head[0] in V.MOTION_VERBS or head[0] in V.FIND_VERBS):
        head.pop(0)  # "look on the table", "find it on the desk"
    if not head or head == ["in"]:
        return True
    return head[0] in V.SUPPORT_PREPOSITIONS and not (set(head) & V.RELATION_WORDS)


def _nest(phrases: list[Phrase], text: str) -> list[Chunk]:
    def chunk(p: Phrase, children: list[Chunk]) -> Chunk:
        return Chunk(
            type=p.kind,
            text=text[p.start : p.end],
            start=p.start,
            end=p.end,
            children=children,
            norm=" ".join(t.norm for t in p.toks if not t.punct),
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
            return ChunkResult([], False, "the description is not text")
        if len(text) > Instruction.MAX_TEXT_CHARS:
            return ChunkResult(
                [],
                False,
                f"description of {len(text)} characters exceeds {Instruction.MAX_TEXT_CHARS}",
            )
        toks = clean(tokenize(text), names)
        mark_mentions(toks, names)
        labelled = _label(clauses(toks))
        _mark_object_references(labelled)
        chunks = _nest(labelled, text)
        if not chunks:
            return ChunkResult([], False, "no spatial chunk found in the description")
        return ChunkResult(chunks, True, f"{len(labelled)} chunks")
    except Exception as exc:  # the contract is: never raise on any input
        return ChunkResult([], False, f"chunker fault: {type(exc).__name__}: {exc}")


def _mark_object_references(phrases: list[Phrase]) -> None:
    """A second small object named ('next to the lamp') is an object reference phrase."""
    seen = False
    for p in phrases:
        if p.kind == "OBTP":
            if seen:
                p.kind = "OBRP"
            seen = True
