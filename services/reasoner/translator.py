"""Chunk tree to target room, target object and RDT chain (paper section III.D).

1. Pre-order traverse the tree and list the chunks.
2. Room from ORMTP (a room's name) or ORMRP (the side whose door it is, seen from the start
   pose; or the room every named furniture item belongs to); object from OBTP.
3. Navigation from IRMRP, FURRP and FURTP: static descriptions are reordered into sequential
   order (room regions, then furniture references, then the target); dynamic ones keep
   their moves in order. A node without a target defaults to a table-like item ("table").
Every result carries the phrases it came from.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

from services.reasoner import discourse
from services.reasoner.dictionary import Dictionary, contains, words
from services.reasoner.discourse import reading as _read
from shared.geometry import wrap_angle
from shared.schema import Chunk, RdtChain, RdtNode, Status
from shared.world import ENTRY_DEPTH_M, World

DEFAULT_TARGET = "table"
MOTION_CHUNKS = ("ORMRP", "IRMRP")
MIN_STEP_M = 0.3  # a counted first step still moves at least this far
DOOR_WORDS = {"door", "doorway", "doors"}
DOOR_COUNTS = {"first", "second", "third", "one"}  # "take the second one on your left"
# the robot faces back the way it came: later sides swap
TURN_AROUND = (
    ("turn", "around"),
    ("turn", "round"),
    ("turn", "back"),
    ("about", "turn"),
    ("about", "face"),
    ("u", "turn"),
)
PASSING_WORDS = {"past", "passing", "beyond", "pass"}
ENTERING_WORDS = {"in", "inside", "just", "then", "and", "now", "on", "right", "through", "into"}
ENTERING_EXTRA = {"that", "it", "the", "door", "doorway", "there", "room"}  # "go through that"


@dataclass
class Translation:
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


def _keeping(c: Chunk) -> bool:
    """ "keeping the bed on your left", "keep the sofa to your right": how to walk, not where
    the object is ("keep going straight" is a move)."""
    ws = words(_read(c))
    if "keeping" in ws:
        return True
    return (
        "keep" in ws and "your" in ws and bool({"left", "right"} & set(ws)) and ("going" not in ws)
    )


def _bare_side(c: Chunk) -> bool:
    ws = words(_read(c))
    return (
        len(ws) <= 4
        and bool({"left", "right"} & set(ws))
        and not set(ws) - {"on", "to", "your", "the", "left", "right", "hand", "side", "of", "you"}
    )


def _door_side(ws: list[str]) -> str:
    """The side a phrase gives a door: the left/right word nearest the word "door" ("take a
    right through the door", "until there's a door on your right"), else its first."""
    sides = [(i, w) for i, w in enumerate(ws) if w in ("left", "right")]
    if not sides:
        return ""
    doors = [i for i, w in enumerate(ws) if w in DOOR_WORDS]
    if not doors:
        return sides[0][1]
    return min(sides, key=lambda s: min(abs(s[0] - d) for d in doors))[1]


def preorder(chunks: list[Chunk]) -> list[Chunk]:
    out: list[Chunk] = []
    for c in chunks:
        out.append(c)
        out.extend(preorder(c.children))
    return out


class Translator:
    def __init__(self, world: World, dictionary: Dictionary | None = None) -> None:
        self.world = world
        self.d = dictionary or Dictionary.load()
        self.room_names = sorted(
            ((tuple(n.lower().split()), r.id) for r in world.rooms for n in r.names),
            key=lambda x: -len(x[0]),
        )
        self.furniture_names = sorted(
            {
                (tuple(n.lower().split()), n.lower())
                for f in world.furniture
                for n in (*f.names, f.category)
            },
            key=lambda x: -len(x[0]),
        )
        self.object_names = sorted(
            [
                (tuple(n.lower().split()), s.target.object)
                for s in world.scenarios
                for n in (*s.target.names, s.target.object)
            ]
            + [(tuple(p.object.lower().split()), p.object) for p in world.distractors],
            key=lambda x: -len(x[0]),
        )

    # --- lookups -----------------------------------------------------------------------
    @staticmethod
    def _find(text: str, table: list[tuple[tuple[str, ...], str]]) -> list[str]:
        ws = words(text)
        found, i = [], 0
        while i < len(ws):
            for name, canon in table:
                if tuple(ws[i : i + len(name)]) == name:
                    found.append(canon)
                    i += len(name) - 1
                    break
            i += 1
        return found

    def rooms_in(self, text: str) -> list[str]:
        return self._find(text, self.room_names)

    def furniture_in(self, text: str) -> list[str]:
        return self._find(text, self.furniture_names)

    def room_on_side(self, side: str, ordinal: int = 0, from_far_end: bool = False) -> str:
        """The room whose door is on ``side`` ('left'/'right', or '' for either) of the
        robot's start pose; ``ordinal`` counts those doors from the nearest (0 = first), or
        from the farthest when the robot has turned around at the far end."""
        r = self.world.robot
        start = self.world.room_at(r.start_x_m, r.start_y_m)
        doors = []
        for door in self.world.doors:
            dx, dy = door.center[0] - r.start_x_m, door.center[1] - r.start_y_m
            rel = wrap_angle(math.atan2(dy, dx) - r.start_yaw_rad)
            if not side or (rel < 0) == (side == "right"):
                doors.append((math.hypot(dx, dy), door))
        doors.sort(key=lambda d: -d[0] if from_far_end else d[0])
        if ordinal >= len(doors):
            return ""
        return next(rm for rm in doors[ordinal][1].between if start is None or rm != start.id)

    def rooms_holding(self, furniture_name: str) -> set[str]:
        return {
            f.room
            for f in self.world.furniture
            if furniture_name in {n.lower() for n in (*f.names, f.category)}
        }

    # --- translation -------------------------------------------------------------------
    def translate(self, chunks: list[Chunk], text: str = "") -> Translation:
        """The translation of a chunk tree; ``text``, the whole description, may state the
        frame of its furniture relations in words outside any chunk ("as you face it")."""
        seq = preorder(chunks)
        if not seq:
            return Translation(Status.UNPARSEABLE, "no chunks to translate")
        sources = [f"{c.type}: {c.text}" for c in seq]
        motions = [c for c in seq if c.type in MOTION_CHUNKS and self._is_motion(_read(c))]
        kind = "dynamic" if motions else "static"

        obj = ""
        for c in seq:
            if c.type == "OBTP":
                found = self._find(_read(c), self.object_names)
                obj = found[0] if found else ""
                break

        target = DEFAULT_TARGET
        for c in seq:
            if c.type == "FURTP":
                names = self.furniture_in(_read(c))
                target = names[0] if names else DEFAULT_TARGET
                break

        seq = discourse.resolve_pronouns(seq, target, self.furniture_in, self.d)
        room, why = self._room(seq, target)
        guidance = self._walk_guidance(seq)
        guidance.update(self._turns_in(seq))
        placed = [c for c in seq if id(c) not in guidance]
        placed = [self._inside(c, room) for c in placed]
        nodes = (
            self._dynamic_nodes(placed, target)
            if kind == "dynamic"
            else self._static_nodes(placed, target)
        )
        nodes = discourse.seen_from(nodes, self.d)
        nodes, imagined = discourse.imagined_viewer(nodes, text, self.furniture_in)
        frame = self.d.stated_frame(text or " ".join(_read(c) for c in seq))
        if frame:
            nodes = [
                replace(n, frame=frame)
                if n.reference == "FURNITURE"
                and n.direction in discourse.PROJECTIVE
                and not n.frame
                else n
                for n in nodes
            ]
        notes = [guidance[id(c)] for c in seq if id(c) in guidance]
        notes += self._notes(placed, nodes)
        if imagined:
            notes.append(f"'your' left and right are those of someone in the {imagined}")
        if frame and any(n.frame for n in nodes):
            notes.append(f"the description states the {frame} frame")
        result = self._checked(kind, room, why, obj, nodes, sources, target)
        if not room and (missing := self._rooms_not_here(text)):
            rooms = ", ".join(r.names[0] for r in self.world.rooms)
            result.message = f"this home has no {missing} (its rooms: {rooms})"
        result.notes = notes
        if notes and result.status == Status.RUNNING:
            result.message += "; " + "; ".join(notes)
        return result

    def _notes(self, seq: list[Chunk], nodes: list[RdtNode]) -> list[str]:
        """What a person should know about phrases the dictionary could not fully read."""
        used = {n.phrase for n in nodes}
        viewers = {n.viewer_object for n in nodes if n.viewer_object}

        def viewpoint(c: Chunk) -> bool:
            return words(_read(c))[:1] == ["from"] and bool(
                set(self.furniture_in(_read(c))) & viewers
            )

        out = []
        for c in seq:
            rel = self.d.furniture_relation(_read(c)) if c.type == "FURRP" else None
            if c.type in ("FURRP", "IRMRP") and self.d.negated(_read(c), rel[1] if rel else ""):
                out.append(f"'{c.text}' is negated: it states no constraint, ignored")
            elif c.type == "FURRP" and viewpoint(c):
                out.append(f"'{c.text}': the relation before it is seen from there")
            elif c.type == "FURRP":
                if not self.furniture_in(_read(c)):
                    out.append(f"'{c.text}' names no furniture of this home: ignored")
                elif not rel and self._introduces(_read(c)):
                    out.append(f"'{c.text}' introduces an item: no relation to it")
                elif discourse.names_room(c):
                    out.append(f"'{c.text}' tells the room by what it holds")
                elif not rel:
                    out.append(f"'{c.text}': relation not in the dictionary, read as near it")
            elif c.type == "IRMRP" and c.text not in used:
                if self._entering(words(_read(c))):
                    continue  # "go in", "step inside": the entering itself
                if self.d.stated_frame(_read(c)):
                    out.append(f"'{c.text}' states the viewpoint")
                    continue
                if self._a_way_in(_read(c)):
                    continue  # the door the room was chosen by
                out.append(f"'{c.text}' not understood: ignored")
        return out

    def _rooms_not_here(self, text: str) -> str:
        """A kind of room the description names that this home does not have ("the fork is
        in the kitchen"), or ""."""
        ws = words(text)
        known = {n for r in self.world.rooms for n in r.names}
        for name in self.d.other_rooms:
            if name not in known and contains(ws, name.split()) >= 0:
                return name
        return ""

    def _checked(
        self,
        kind: str,
        room: str,
        why: str,
        obj: str,
        nodes: list[RdtNode],
        sources: list[str],
        target: str,
    ) -> Translation:
        """The translation, or why it cannot be grounded in this home."""
        if not room:
            return Translation(
                Status.UNGROUNDED,
                "no room could be derived from the description",
                kind,
                "",
                obj,
                nodes,
                sources,
                target,
            )
        if target != DEFAULT_TARGET and room not in self.rooms_holding(target):
            return Translation(
                Status.UNGROUNDED,
                f"there is no {target} in the {room}",
                kind,
                room,
                obj,
                nodes,
                sources,
                target,
            )
        for n in nodes:
            for ref in (n.reference_object, n.second_reference_object):
                if ref and room not in self.rooms_holding(ref):
                    return Translation(
                        Status.UNGROUNDED,
                        f"there is no {ref} in the {room}",
                        kind,
                        room,
                        obj,
                        nodes,
                        sources,
                        target,
                    )
        return Translation(
            Status.RUNNING,
            f"room {room} ({why}), target {target}",
            kind,
            room,
            obj,
            nodes,
            sources,
            target,
        )

    def _a_way_in(self, text: str) -> bool:
        """ "it's the only door on the left", "the second door": the way into the room, which
        the room's choice already used, not a region inside it."""
        ws = words(text)
        counted = "one" in ws and bool(set(ws) & (DOOR_COUNTS - {"one"}))  # "the second one"
        return bool(set(ws) & DOOR_WORDS or counted) and (
            bool(set(ws) & {"left", "right"})
            or self.d.door_ordinal(text) > 0
            or bool(set(ws) & {"first", "only", "next", "second", "third"})
        )

    @staticmethod
    def _introduces(text: str) -> bool:
        ws = words(text)
        subject = bool(ws) and ws[-1] in ("s", "is", "are", "sits", "stands")  # "the sofa's"
        return bool(ws) and (ws[0] == "there" or "see" in ws or "notice" in ws or subject)

    def _entering(self, ws: list[str]) -> bool:
        """Only a motion verb and "in"/"inside"/"through (that door)": entering, which the
        robot has just done."""
        return (
            bool(ws)
            and bool(set(ws) & {"in", "inside", "through", "into"})
            and all(w in self.d.move_verbs | ENTERING_WORDS | ENTERING_EXTRA for w in ws)
        )

    def _is_motion(self, text: str) -> bool:
        ws = words(text)
        return bool(ws) and (
            ws[0] in self.d.turn_verbs | self.d.move_verbs
            or any(w in self.d.turn_verbs | self.d.move_verbs for w in ws[:3])
        )

    def _room(self, seq: list[Chunk], target: str) -> tuple[str, str]:
        r = self.world.robot
        start = self.world.room_at(r.start_x_m, r.start_y_m)
        named_rooms = [
            (room, c) for c in seq if c.type == "ORMTP" for room in self.rooms_in(_read(c))
        ]
        # the room the robot starts in is the way ("down the hall"), not the goal; nor is a
        # room passed on the way ("go past the family room door")
        goals = [
            (room, c)
            for room, c in named_rooms
            if (start is None or room != start.id) and not set(words(_read(c))) & PASSING_WORDS
        ]
        for room, c in goals or named_rooms:
            return room, f"named in '{c.text}'"
        door = self._room_by_door(seq)
        if door[0]:
            return door
        named = [
            n for c in seq if c.type in ("FURTP", "FURRP") for n in self.furniture_in(_read(c))
        ]
        candidates = None
        for n in named:
            rooms = self.rooms_holding(n)
            candidates = rooms if candidates is None else candidates & rooms
        if candidates and len(candidates) == 1:
            return next(iter(candidates)), f"the only room with {', '.join(named)}"
        return "", ""

    @staticmethod
    def _walk_guidance(seq: list[Chunk]) -> dict[int, str]:
        """Phrases that tell how to walk, not where the object is (id -> note): "keeping the
        bed on your left" (and the side phrase after it) and "until you reach the wall"."""
        out: dict[int, str] = {}
        ordered = sorted(seq, key=lambda c: c.start)
        for k, c in enumerate(ordered):
            ws = words(_read(c))
            if _keeping(c) and c.type in ("FURRP", "IRMRP"):
                out[id(c)] = f"'{c.text}': how to walk, not where the object is"
                nxt = ordered[k + 1] if k + 1 < len(ordered) else None
                if nxt is not None and nxt.type == "IRMRP" and _bare_side(nxt):
                    out[id(nxt)] = f"'{nxt.text}': the side to keep it on"
            elif c.type == "IRMRP" and ws[:1] in (["until"], ["till"], ["til"]):
                out[id(c)] = f"'{c.text}': where a move ends"
        return out

    def _turns_in(self, seq: list[Chunk]) -> dict[int, str]:
        """ "turn left into the bedroom": a turn right before the room's name is the turn in
        at its door, not a move inside (id -> note)."""
        ordered = sorted(seq, key=lambda c: c.start)
        out = {}
        for c, nxt in zip(ordered, ordered[1:], strict=False):
            ws = words(_read(c))
            if (
                c.type == "IRMRP"
                and nxt.type == "ORMTP"
                and self._is_motion(_read(c))
                and set(ws) & {"left", "right"}
            ):
                out[id(c)] = f"'{c.text}': the turn in at the door"
        return out

    def _inside(self, c: Chunk, room: str) -> Chunk:
        """A side phrase taken for the room's side that cannot be ("the bedroom, then it's
        over to your right" when the bedroom's door is on the left) says where inside."""
        if c.type != "ORMRP" or not room or self._is_motion(_read(c)):
            return c
        ws = words(_read(c))
        side = _door_side(ws)
        if (
            not side
            or set(ws) & DOOR_WORDS
            or not self.room_on_side(side)
            or (self.room_on_side(side) == room)
        ):
            return c
        return replace(c, type="IRMRP")

    def _room_by_door(self, seq: list[Chunk]) -> tuple[str, str]:
        """The room whose door the route takes, read in the order said: the side (and count)
        of a door phrase or of the route's ORMRP ("through the door on the right", "Hall,
        first door right", "until there's a door on your right"); failing that, the first
        side said before going in ("straight up the hall, on your left, go in"). After
        "turn around" left and right swap and doors count from the far end."""
        flipped, first_side = False, ""
        for c in sorted(seq, key=lambda c: c.start):
            text, ws = _read(c), words(_read(c))
            if any(contains(ws, t) >= 0 for t in TURN_AROUND):
                flipped = not flipped
            side = _door_side(ws)
            ordinal = self.d.door_ordinal(text)  # "the second door", "past the first"
            if (c.type == "ORMRP" or set(ws) & DOOR_WORDS) and (side or ordinal > 0):
                return self._door_room(side, ordinal, flipped, c)
            if not first_side and side and c.type in MOTION_CHUNKS + ("IRMRP",):
                first_side = side
            if first_side and self._entering(ws):
                return self._door_room(first_side, 0, flipped, c)
        return "", ""

    def _door_room(self, side: str, ordinal: int, flipped: bool, c: Chunk) -> tuple[str, str]:
        if flipped and side:
            side = "left" if side == "right" else "right"
        room = self.room_on_side(side, ordinal, from_far_end=flipped)
        where = f"door {ordinal + 1} on the {side or 'way'}"
        if not room and ordinal > 0:  # no such door: the nearest one that side
            room = self.room_on_side(side, 0, from_far_end=flipped)
            where = f"no door {ordinal + 1} on the {side or 'way'}, so the first"
        if flipped:
            where += " (turned around)"
        return room, f"{where}: '{c.text}'"

    def _furniture_node(self, c: Chunk, target: str) -> RdtNode | None:
        rel = self.d.furniture_relation(_read(c))
        refs = self.furniture_in(_read(c))
        if not refs or self.d.negated(_read(c), rel[1] if rel else ""):
            return None
        if not rel and self._introduces(_read(c)):
            return None  # "there's a couch", "you'll see the bed": a referent, no relation
        if discourse.names_room(c):
            return None  # "the room with the tv": which room, not where the object is
        if _keeping(c):
            return None  # "keeping the bed on your left": guidance for the walk
        direction = rel[0] if rel else "side"
        return RdtNode(
            reference="FURNITURE",
            direction=direction,
            target=target,
            reference_object=refs[0],
            second_reference_object=refs[1] if direction == "between" and len(refs) > 1 else "",
            phrase=c.text,
            chunk_type=c.type,
            frame="intrinsic" if direction in ("front", "back") and discourse.names_part(c) else "",
        )

    def _region_nodes(self, c: Chunk, target: str) -> list[RdtNode]:
        """One node per direction a region phrase names ("the back right corner": two).

        "halfway to the end wall" is the middle, not the wall; "right of the middle" is the
        right half near the centre line, so the side alone; a phrase that only states the
        viewpoint ("as you look in from the door") is no region."""
        text = _read(c)
        if self.d.negated(text) or self.d.stated_frame(text) or self._a_way_in(text):
            return []
        if _keeping(c):
            return []  # "keeping the bed on your left": guidance for the walk
        reference = self.d.region_reference(text)
        directions = (
            self.d.region_directions(text)
            if reference in ("ROOM", "WALL")
            else self.d.directions_in(text)
        )
        ws = words(text)
        if "halfway" in ws and reference == "WALL":
            reference = "ROOM"
            directions = ["middle"] + [d for d in directions if d in ("left", "right")]
        sides = [d for d in directions if d in ("left", "right", "front", "back")]
        if "middle" in directions and sides and contains(ws, ("of", "the")) >= 0:
            directions = sides  # "left of the middle", "to the right of center"
        return [
            RdtNode(
                reference=reference, direction=d, target=target, phrase=c.text, chunk_type=c.type
            )
            for d in directions
        ]

    def _static_nodes(self, seq: list[Chunk], target: str) -> list[RdtNode]:
        # a region phrase taken for a room reference ("the bedroom, across from the door")
        placed = [
            c
            for c in seq
            if c.type == "IRMRP" or (c.type == "ORMRP" and self.d.region_phrase(_read(c)))
        ]
        regions = [n for c in placed for n in self._region_nodes(c, target)]
        refs = [n for c in seq if c.type == "FURRP" if (n := self._furniture_node(c, target))]
        return regions + refs

    def _dynamic_nodes(self, seq: list[Chunk], target: str) -> list[RdtNode]:
        nodes: list[RdtNode] = []
        for c in seq:
            if c.type == "IRMRP" and self._is_motion(_read(c)):
                ws = words(_read(c))
                direction = self.d.direction(_read(c)) or "front"
                turn = direction in ("left", "right") and (
                    ws[0] in self.d.turn_verbs or "turn" in ws
                )
                metres, until = (-1.0, "") if turn else self.d.distance(_read(c))
                counted = not turn and self.d.counted_distance(_read(c)) > 0
                if counted and not any(n.reference == "NONE" for n in nodes):
                    # "walk in about three metres": counted from the door, and the robot
                    # already stands ENTRY_DEPTH_M inside
                    metres = max(MIN_STEP_M, metres - ENTRY_DEPTH_M)
                landmark = self.furniture_in(_read(c))
                toward = not turn and bool(landmark) and self.d.toward(_read(c))
                if not turn and not landmark and self._entering(ws):
                    continue  # "step in", "go inside": the entering the planner does anyway
                if turn and set(ws) & (DOOR_WORDS | DOOR_COUNTS):
                    continue  # "take the second one, on your left": the turn in at the door
                nodes.append(
                    RdtNode(
                        reference="NONE",
                        direction="toward" if toward else direction if turn else "front",
                        target=target,
                        reference_object=landmark[0] if toward else "",
                        distance_m=metres,
                        until=until,
                        phrase=c.text,
                        chunk_type=c.type,
                    )
                )
            elif c.type == "IRMRP":
                nodes.extend(self._region_nodes(c, target))
            elif c.type == "FURRP" and (n := self._furniture_node(c, target)):
                nodes.append(n)
        return nodes
