"""Chunk tree to target room, target object and RDT chain (paper section III.D).

1. Pre-order traverse the tree and list the chunks.
2. Room from ORMTP (a room's name) or ORMRP (the side whose door it is, seen from the start
   pose; or the room every named furniture item belongs to); object from OBTP
   (``rooms``).
3. Navigation from IRMRP, FURRP and FURTP: static descriptions are reordered into sequential
   order (room regions, then furniture references, then the target); dynamic ones keep
   their moves in order (``nodes``). A node without a target defaults to a table-like item
   ("table"). Phrases telling how to walk are guidance, not nodes (``routes``).
Every result carries the phrases it came from and notes on what was read loosely
(``notes``). Each chunk is read from its typed phrase (``Chunk.phrase``: its words read once,
by the parser, through the shared lexicon in the home); ``Home.phrase`` is the one fallback
for a chunk without one. The whole description's text is read only for what a speaker
may say outside any chunk: a stated frame, a viewer imagined in a seat, a missing room.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

from services.reasoner import discourse, nodes, notes, rooms, routes
from services.reasoner.home import Home
from services.reasoner.said import said_after
from shared.grounding import UNNAMED_TARGET
from shared.lexicon import Lexicon
from shared.schema import Chunk, RdtChain, RdtNode, Status
from shared.world import World

DEFAULT_TARGET = UNNAMED_TARGET
SIDE_GAP_CHARS = 8  # the most characters between an item and the side said of it ("just ")


@dataclass(frozen=True, kw_only=True)
class Translation:
    """A translated description."""

    status: str
    message: str
    instruction_kind: str = "static"
    room: str = ""
    object: str = ""
    nodes: list[RdtNode] = field(default_factory=list)
    sources: list[str] = field(default_factory=list)
    target: str = DEFAULT_TARGET
    notes: list[str] = field(default_factory=list)  # phrases read loosely or not at all

    def chain(self, robot: str, trial: str, stamp_s: float = 0.0) -> RdtChain:
        """The translation as the message the reasoner publishes."""
        return RdtChain(
            robot=robot,
            trial=trial,
            stamp_s=stamp_s,
            status=self.status,
            message=self.message,
            instruction_kind=self.instruction_kind,
            room=self.room,
            object=self.object,
            nodes=self.nodes,
            target=self.target,
            sources=self.sources,
            notes=self.notes,
        )


def _fetched(seq: list[Chunk], text: str, home: Home) -> list[Chunk]:
    """The object phrases, those that name the object to fetch first (target phrases,
    then reference phrases): an object named right after "with" ("the table with the
    fruit bowl on it") tells an item apart."""
    objects = [c for c in seq if c.type == "OBTP"] + [c for c in seq if c.type == "OBRP"]
    telling = {id(c) for c in objects if home.tells_apart(c, text)}
    return [c for c in objects if id(c) not in telling] + [c for c in objects if id(c) in telling]


def _described_kind(home: Home, target: str, room: str) -> str:
    """The last word of a target name the room has no item of ("little table"), when the
    room has items of that word's name ("table") and the words before it only describe
    (the lexicon's modifiers); else ""."""
    ws = target.split()
    if len(ws) < 2 or not room or room in home.rooms_holding(target):
        return ""
    if not all(w in home.lex.family("modifiers") for w in ws[:-1]):
        return ""
    return ws[-1] if room in home.rooms_holding(ws[-1]) else ""


def _on_the_way(c: Chunk, seq: list[Chunk], home: Home) -> bool:
    """An item a route names on the robot's side as it goes, with a move said after it: a
    landmark of the way ("bookcase just to your right. Straight on a couple of metres").
    Text order decides (a chunk's children may be gathered from elsewhere in the text)."""
    side = said_after(c, seq)
    if side is None or side.type != "IRMRP" or not home.phrase(side).bare_side:
        return False
    if side.start - c.end > SIDE_GAP_CHARS:
        return False  # the side is not said of the item ("the bookcase ... on your right")
    return any(
        d.type in routes.MOTION_CHUNKS
        and d.start >= side.end
        and ((p := home.phrase(d)).motion or (p.forward and p.distance_m is not None))
        for d in seq
    )


def preorder(chunks: list[Chunk]) -> list[Chunk]:
    out: list[Chunk] = []
    for c in chunks:
        out.append(c)
        out.extend(preorder(c.children))
    return out


class Translator:
    def __init__(self, world: World, lexicon: Lexicon | None = None) -> None:
        self.world = world
        self.home = Home(world, lexicon)
        self.reader = self.home.reader

    def rooms_in(self, text: str) -> list[str]:
        return self.home.rooms_in(text)

    def furniture_in(self, text: str) -> list[str]:
        return self.home.furniture_in(text)

    def rooms_holding(self, furniture_name: str) -> set[str]:
        return self.home.rooms_holding(furniture_name)

    def room_on_side(self, side: str, ordinal: int = 0, from_far_end: bool = False) -> str:
        return rooms.room_on_side(self.home, side, ordinal, from_far_end)

    def translate(self, chunks: list[Chunk], text: str = "") -> Translation:
        """The translation of a chunk tree; ``text``, the whole description, may state the
        frame of its furniture relations in words outside any chunk ("as you face it")."""
        home = self.home
        seq = preorder(chunks)
        if not seq:
            return Translation(status=Status.UNPARSEABLE, message="no chunks to translate")
        sources = [f"{c.type}: {c.text}" for c in seq]
        motions = [c for c in seq if c.type in routes.MOTION_CHUNKS and home.phrase(c).motion]
        kind = "dynamic" if motions else "static"
        fetched = _fetched(seq, text, home)
        obj = next((home.phrase(c).objects[:1] for c in fetched), [""])
        # what the object is on: not an item passed on the way ("go past the island, the
        # pills are on the cupboard"), and rather an item introduced than one passed ("past
        # the bookcase ... the coffee table's ahead, and the case is on it"); when only
        # items passed are named, the object lies beyond them on a support not named
        # ("past the bookcase, and it's a bit further along on the right")
        held = [c for c in seq if c.type == "FURTP" and home.phrase(c).furniture]
        introduced = [
            c
            for c in seq
            if c.type == "FURRP" and home.phrase(c).introduces and home.phrase(c).furniture
        ]
        passed = [
            c
            for c in held
            if home.phrase(c).passing or home.phrase(c).keeping or _on_the_way(c, seq, home)
        ]
        held = [c for c in held if c not in passed] or introduced
        target = home.phrase(held[0]).furniture[:1] if held else [DEFAULT_TARGET]
        sized = nodes.size_nodes(home, held[0], (target or [DEFAULT_TARGET])[0]) if held else []
        said_on = discourse.said_support(fetched[0], seq, text, home) if fetched else ""
        if said_on and [said_on] != target:  # the sizes said are of another item
            target, sized = [said_on], []
        obj_name, target_name = (obj or [""])[0], (target or [DEFAULT_TARGET])[0]

        seq = discourse.resolve_pronouns(
            seq, target_name, home, fetched[0] if said_on and fetched else None
        )
        room, why = rooms.choose_room(
            home, seq, text, target_name if target_name != DEFAULT_TARGET else ""
        )
        if held and (head := _described_kind(home, target_name, room)):
            # "the little table" in a kitchen whose table no one calls little: its table,
            # the little one
            said_words = target_name.split()[:-1]
            target_name, sized = head, nodes.size_nodes(home, held[0], head, said_words)
        seq = rooms.moves_at_home(home, seq, room)
        guidance = routes.walk_guidance(home, seq)
        guidance.update(routes.turns_in(home, seq))
        placed = [rooms.inside(home, c, room) for c in seq if id(c) not in guidance]
        build = nodes.dynamic_nodes if kind == "dynamic" else nodes.static_nodes
        typed = {c.text: home.phrase(c) for c in placed}
        found = discourse.seen_from(build(home, placed, target_name), typed)
        found += [replace(n, target=target_name) for n in sized]
        if held:
            found += nodes.among_nodes(home, held[0], target_name)
        found += nodes.height_nodes(home, placed, target_name)
        kept = [c for c in seq if id(c) in guidance and home.phrase(c).keeping]
        beside = nodes.kept_beside(home, kept[-1], target_name, seq) if kept else None
        if beside is not None:
            found.append(beside)  # the last item the walk keeps on one side
        found, imagined = discourse.imagined_viewer(found, text, home.furniture_in, typed, home.lex)
        frame = self.reader.stated_frame(text or " ".join(c.norm or c.text for c in seq))
        if frame:
            found = [
                replace(n, frame=frame)
                if n.reference == "FURNITURE"
                and n.direction in discourse.PROJECTIVE
                and not n.frame
                else n
                for n in found
            ]
        found = nodes.wall_named([nodes.sides_as_called(home, n) for n in found])
        found, on_the_way = routes.way_landmarks(home, seq, found, room)
        said = [guidance[id(c)] for c in seq if id(c) in guidance] + on_the_way
        said += notes.notes(home, placed, found, target_name)
        if imagined:
            said.append(f"'your' left and right are those of someone in the {imagined}")
        if frame and any(n.frame for n in found):
            said.append(f"the description states the {frame} frame")
        status, message = self._checked(room, why, found, target_name)
        result = Translation(
            status=status,
            message=message,
            instruction_kind=kind,
            room=room,
            object=obj_name,
            nodes=found,
            sources=sources,
            target=target_name,
            notes=said,
        )
        if not room and (missing := rooms.missing_room(home, text)):
            names = ", ".join(r.names[0] for r in self.world.rooms)
            result = replace(result, message=f"this home has no {missing} (its rooms: {names})")
        if said and result.status == Status.RUNNING:
            result = replace(result, message=result.message + "; " + "; ".join(said))
        return result

    def _checked(self, room: str, why: str, found: list[RdtNode], target: str) -> tuple[str, str]:
        """(status, message): running, or why the translation cannot be grounded here."""
        if not room:
            return Status.UNGROUNDED, "no room could be derived from the description"
        if target != DEFAULT_TARGET and room not in self.home.rooms_holding(target):
            return Status.UNGROUNDED, f"there is no {target} in the {room}"
        for n in found:
            if n.reference == "WALL":
                continue  # a side named by another room ("the kitchen side of the bed")
            for ref in (n.reference_object, n.second_reference_object):
                if ref and room not in self.home.rooms_holding(ref):
                    return Status.UNGROUNDED, f"there is no {ref} in the {room}"
        return Status.RUNNING, f"room {room} ({why}), target {target}"
