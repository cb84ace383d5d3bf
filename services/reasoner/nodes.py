"""RDT nodes of a description's chunks (paper section III.D, step 3): furniture relations
(FURRP), room regions (IRMRP) and, in a dynamic description, its moves in order. Each node
is built from its chunk's typed phrase (``Home.phrase``)."""

from __future__ import annotations

from services.reasoner.home import Home
from shared.schema import Chunk, RdtNode
from shared.world import ENTRY_DEPTH_M

MIN_STEP_M = 0.3  # a counted first step still moves at least this far


def furniture_node(home: Home, c: Chunk, target: str) -> RdtNode | None:
    p = home.phrase(c)
    refs = p.furniture
    if not refs or p.relation_negated:
        return None
    if not p.relation and p.introduces:
        return None  # "there's a couch", "you'll see the bed": a referent, no relation
    if p.names_room:
        return None  # "the room with the tv": which room, not where the object is
    if p.keeping:
        return None  # "keeping the bed on your left": guidance for the walk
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


SIZES = ("small", "large", "long", "narrow")


def size_nodes(home: Home, c: Chunk, target: str) -> list[RdtNode]:
    """ "the little table", "the long narrow table": one SIZE node per size or shape word of
    the target phrase (the lexicon's ``size_*`` families)."""
    words = home.phrase(c).modifiers
    return [
        RdtNode(reference="SIZE", direction=size, target=target, phrase=c.text, chunk_type=c.type)
        for size in SIZES
        if any(w in home.lex.family(f"size_{size}") for w in words)
    ]


def region_nodes(home: Home, c: Chunk, target: str) -> list[RdtNode]:
    """One node per direction a region phrase names ("the back right corner": two); a
    phrase that only states the viewpoint ("as you look in from the door") is no region."""
    p = home.phrase(c)
    if p.negated or p.frame or p.way_in or p.keeping:
        return []  # no constraint, a viewpoint, the way in, or guidance for the walk
    return [
        RdtNode(reference=p.reference, direction=x, target=target, phrase=c.text, chunk_type=c.type)
        for x in p.region
    ]


def static_nodes(home: Home, seq: list[Chunk], target: str) -> list[RdtNode]:
    """Room regions, then furniture references (the paper's sequential order)."""
    # a region phrase taken for a room reference ("the bedroom, across from the door")
    placed = [
        c for c in seq if c.type == "IRMRP" or (c.type == "ORMRP" and home.phrase(c).room_place)
    ]
    regions = [n for c in placed for n in region_nodes(home, c, target)]
    refs = [n for c in seq if c.type == "FURRP" if (n := furniture_node(home, c, target))]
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
    return RdtNode(
        reference="NONE",
        direction="toward" if toward else direction if p.turn else "front",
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
        elif c.type == "FURRP" and (n := furniture_node(home, c, target)):
            nodes.append(n)
    return nodes
