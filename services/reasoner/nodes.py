"""RDT nodes of a description's chunks (paper section III.D, step 3): furniture relations
(FURRP), room regions (IRMRP) and, in a dynamic description, its moves in order. Each node
is built from its chunk's typed phrase (``Home.phrase``)."""

from __future__ import annotations

from dataclasses import replace

from services.reasoner.home import SIZES, Home
from shared.schema import Chunk, Phrase, RdtNode
from shared.world import ENTRY_DEPTH_M

MIN_STEP_M = 0.3  # a counted first step still moves at least this far


def furniture_node(home: Home, c: Chunk, target: str) -> RdtNode | None:
    p = home.phrase(c)
    refs = p.furniture
    if p.relation_negated:
        return _denied_node(home, p, c, target)
    if not refs:
        return None
    if not p.relation and p.introduces:
        return None  # "there's a couch", "you'll see the bed": a referent, no relation
    if p.names_room:
        return None  # "the room with the tv": which room, not where the object is
    if p.keeping:
        return None  # "keeping the bed on your left": guidance for the walk (kept_beside)
    if not p.relation and refs[0].split()[-1] == target.split()[-1]:
        # the support named again ("Table just inside. Remote in middle of table"), or in
        # other words of its kind ("on the bedside table ... - the little table right by
        # the head of the bed")
        return None
    direction = p.relation or "side"
    return RdtNode(
        reference="FURNITURE",
        direction=direction,
        target=target,
        reference_object=refs[0],
        second_reference_object=refs[1] if direction == "between" and len(refs) > 1 else "",
        phrase=c.text,
        chunk_type=c.type,
        frame="intrinsic" if direction in ("front", "back") and p.named_part else "",
    )


def _same_kind(home: Home, a: str, b: str) -> bool:
    """Whether two furniture names say the same kind here ("worktop" and "counter")."""
    if a.split()[-1] == b.split()[-1]:
        return True
    kind = home.lex.furniture_kind(a)
    if kind and kind == home.lex.furniture_kind(b):
        return True
    return bool({f.id for f in home.items_named(a)} & {f.id for f in home.items_named(b)})


def _denied_node(home: Home, p: Phrase, c: Chunk, target: str) -> RdtNode | None:
    """ "not the one by the stove", "not the counter along with the sink": the target is
    away from that item (a node the candidates score one less the degree of). The support's
    own kind said again is not the item denied ("not the counter ... the sink": the sink)."""
    refs = [r for r in p.furniture if not _same_kind(home, r, target)]
    if not refs or p.introduces or p.names_room or p.keeping:
        return None
    return RdtNode(
        reference="FURNITURE",
        direction=p.relation or "side",
        target=target,
        reference_object=refs[0],
        phrase=c.text,
        chunk_type=c.type,
        negated=True,
    )


def kept_beside(home: Home, c: Chunk, target: str, seq: list[Chunk]) -> RdtNode | None:
    """ "keep the bed on your right" (and go on to the wall): the walk passes on the bed's
    other side, so what it leads to is on that side of the bed as the walker sees it (its
    left, seen from where the walk begins); "keep it on your right" keeps the item named
    last before it. None when no side or item is said."""
    p = home.phrase(c)
    if not p.keeping or p.side not in MIRRORED:
        return None
    said = sorted((d for d in seq if d.start < c.start), key=lambda d: d.start)
    before = [n for d in said for n in home.phrase(d).furniture]
    item = (p.furniture or before[-1:] or [""])[0]
    if not item or item == target:
        return None
    return RdtNode(
        reference="FURNITURE",
        direction=MIRRORED[p.side],
        target=target,
        reference_object=item,
        phrase=c.text,
        chunk_type=c.type,
        frame="relative",
    )


def wall_named(found: list[RdtNode]) -> list[RdtNode]:
    """ "close to the wall, the one between the bedroom and the hall": when a wall is named
    by the room behind it, "the wall" said without one is that wall, not any wall."""
    if not any(n.reference == "WALL" and n.direction == "shared" for n in found):
        return found
    return [n for n in found if not (n.reference == "WALL" and n.direction == "any")]


MIRRORED = {"left": "right", "right": "left"}


def sides_as_called(home: Home, n: RdtNode) -> RdtNode:
    """ "the left side of the bed": for a kind whose sides are called as seen facing its
    front (``sides: facing``), the left is its own right. With no frame stated, the node
    then reads in the item's own frame; a stated frame ("as you face it") is kept."""
    if (
        n.reference == "FURNITURE"
        and n.direction in MIRRORED
        and not n.frame
        and not n.viewer_object
        and home.sides_facing(n.reference_object)
    ):
        return replace(n, direction=MIRRORED[n.direction], frame="intrinsic")
    return n


def size_nodes(home: Home, c: Chunk, target: str, words: list[str] | None = None) -> list[RdtNode]:
    """ "the little table", "the long narrow table": one SIZE node per size or shape word of
    the target phrase (the lexicon's ``size_*`` families); ``words``: those words, when not
    the phrase's modifiers (the words of a name read as a description)."""
    words = home.phrase(c).modifiers if words is None else words
    return [
        RdtNode(reference="SIZE", direction=size, target=target, phrase=c.text, chunk_type=c.type)
        for size in SIZES
        if any(w in home.lex.family(f"size_{size}") for w in words)
    ]


AMONG_SIDES = ("left", "right", "front", "back")


def among_nodes(home: Home, c: Chunk, target: str) -> list[RdtNode]:
    """ "the left nightstand", "the far counter", "the left-hand one of the two bedside
    cabinets", "the bedside table furthest from you": which of the items of its kind the
    target is, by the side said, seen from the way in (an AMONG node per side). A part of
    the support ("the left end of the dresser", "the far side of the bed": a relation of the
    phrase) says where the object lies on it, not which item it is; the sides of a move to
    it ("walk straight ahead, slightly left, to the counter") are the walk's."""
    p = home.phrase(c)
    if p.relation or p.named_part or p.of_part or p.frame or p.way_in or p.keeping:
        return []
    if p.negated or p.motion or p.turn or p.distance_m is not None:
        return []
    return [
        RdtNode(reference="AMONG", direction=d, target=target, phrase=c.text, chunk_type=c.type)
        for d in dict.fromkeys(p.region)
        if d in AMONG_SIDES
    ]


def height_nodes(home: Home, seq: list[Chunk], target: str) -> list[RdtNode]:
    """ "about waist high", "the table at knee height": a SIZE node for the first height the
    description gives the support (not a reference's: "next to the knee-high stool")."""
    for c in seq:
        p = home.phrase(c)
        if p.height_m is not None and not p.negated and c.type in ("FURTP", "IRMRP"):
            node = RdtNode(reference="SIZE", direction="height", target=target, phrase=c.text)
            return [replace(node, chunk_type=c.type, height_m=p.height_m)]
    return []


def room_wall_node(p: Phrase, c: Chunk, target: str) -> RdtNode:
    """The wall of this room facing a room the phrase names ("the kitchen side of the bed",
    "the wall between the bedroom and the hall"): ``room_walls`` picks the room that is not
    this one."""
    second = p.rooms[1] if len(p.rooms) > 1 else ""
    node = RdtNode(reference="WALL", direction="shared", target=target, phrase=c.text)
    return replace(
        node, chunk_type=c.type, reference_object=p.rooms[0], second_reference_object=second
    )


def _furniture_nodes(home: Home, c: Chunk, target: str) -> list[RdtNode]:
    """A furniture reference's node, and the wall a room names in it ("on the hall side of
    the bed": near the bed, on the side facing the hall)."""
    p = home.phrase(c)
    out = [n] if (n := furniture_node(home, c, target)) else []
    if out and p.room_wall and p.rooms:
        out.append(room_wall_node(p, c, target))
    return out


def region_nodes(home: Home, c: Chunk, target: str) -> list[RdtNode]:
    """One node per direction a region phrase names ("the back right corner": two), denied
    when the phrase is ("not the one in the corner"); a phrase that only states the
    viewpoint ("as you look in from the door") is no region."""
    p = home.phrase(c)
    if p.frame or p.way_in or p.keeping:
        return []  # a viewpoint, the way in, or guidance for the walk
    denied = p.relation_negated
    if p.negated and not denied and not p.room_place:
        # "not far from the cabinet": its "not" and "far" are its relation's words (a whole
        # region phrase, "not far from the door", reads them as a region)
        return []
    if p.room_wall and p.rooms:  # "the kitchen side of the bed", "near the lounge wall"
        return [replace(room_wall_node(p, c, target), negated=denied)]
    if denied and len(p.region) != 1:
        return []  # "not the back left corner": which of its parts is denied is not said
    return [
        RdtNode(
            reference=p.reference,
            direction=x,
            target=target,
            phrase=c.text,
            chunk_type=c.type,
            slight=p.slight,
            negated=denied,  # "not the one in the corner": away from it
        )
        for x in p.region
    ]


def static_nodes(home: Home, seq: list[Chunk], target: str) -> list[RdtNode]:
    """Room regions, then furniture references (the paper's sequential order)."""
    # a region phrase taken for a room reference ("the bedroom, across from the door")
    placed = [
        c for c in seq if c.type == "IRMRP" or (c.type == "ORMRP" and home.phrase(c).room_place)
    ]
    regions = [n for c in placed for n in region_nodes(home, c, target)]
    refs = [n for c in seq if c.type == "FURRP" for n in _furniture_nodes(home, c, target)]
    return regions + refs


def _move(home: Home, c: Chunk, target: str, first: bool) -> RdtNode | None:
    """The node of a move ("go forward about three metres", "turn left", "walk towards the
    dresser"), None for the entering itself or the turn in at a door."""
    p = home.phrase(c)
    direction = (p.directions or ["front"])[0]
    metres = -1.0 if p.turn or p.distance_m is None else p.distance_m
    until = "" if p.turn else p.until
    if p.counted_distance and not p.turn and first:
        # "walk in about three metres": counted from the door, and the robot already stands
        # ENTRY_DEPTH_M inside
        metres = max(MIN_STEP_M, metres - ENTRY_DEPTH_M)
    landmark = p.furniture
    toward = not p.turn and bool(landmark) and p.toward
    if not p.turn and not landmark and p.entering:
        return None  # "step in", "go inside": the entering the planner does anyway
    if p.turn and p.door_count:
        return None  # "take the second one, on your left": the turn in at the door
    turn = p.turn
    if p.turn_around and not p.turn:  # "turn yourself round, so you face the other way"
        direction, turn, toward, metres, until = "around", True, False, -1.0, ""
    return RdtNode(
        reference="NONE",
        direction="toward" if toward else direction if turn else "front",
        target=target,
        reference_object=landmark[0] if toward else "",
        distance_m=metres,
        until=until,
        phrase=c.text,
        chunk_type=c.type,
    )


def dynamic_nodes(home: Home, seq: list[Chunk], target: str) -> list[RdtNode]:
    """Moves, regions and furniture references in the order said."""
    nodes: list[RdtNode] = []
    for c in seq:
        if c.type == "IRMRP" and home.phrase(c).motion:
            first = not any(n.reference == "NONE" for n in nodes)
            if (n := _move(home, c, target, first)) is not None:
                nodes.append(n)
        elif c.type == "IRMRP":
            nodes.extend(region_nodes(home, c, target))
        elif c.type == "FURRP":
            nodes.extend(_furniture_nodes(home, c, target))
    return nodes
