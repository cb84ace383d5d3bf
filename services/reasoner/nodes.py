"""RDT nodes of a description's chunks (paper section III.D, step 3): furniture relations
(FURRP), room regions (IRMRP) and, in a dynamic description, its moves in order."""

from __future__ import annotations

from services.reasoner import discourse
from services.reasoner.dictionary import contains, words
from services.reasoner.discourse import reading
from services.reasoner.home import Home
from services.reasoner.routes import a_way_in, entering, is_motion, keeping
from shared.schema import Chunk, RdtNode
from shared.world import ENTRY_DEPTH_M

MIN_STEP_M = 0.3  # a counted first step still moves at least this far


def introduces(home: Home, text: str) -> bool:
    """ "there's a couch", "you'll see the bed", "the sofa's on the right": a referent."""
    ws = words(text)
    subject = bool(ws) and ws[-1] in home.family("subject_verbs")  # "the sofa's"
    seen = bool(set(ws) & home.family("introducing_verbs"))
    return bool(ws) and (ws[0] == "there" or seen or subject)


def furniture_node(home: Home, c: Chunk, target: str) -> RdtNode | None:
    text = reading(c)
    rel = home.d.furniture_relation(text)
    refs = home.furniture_in(text)
    if not refs or home.d.negated(text, rel[1] if rel else ""):
        return None
    if not rel and introduces(home, text):
        return None  # "there's a couch", "you'll see the bed": a referent, no relation
    if discourse.names_room(c, home.lex):
        return None  # "the room with the tv": which room, not where the object is
    if keeping(home, c):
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
        frame="intrinsic"
        if direction in ("front", "back") and discourse.names_part(c, home.lex)
        else "",
    )


def region_nodes(home: Home, c: Chunk, target: str) -> list[RdtNode]:
    """One node per direction a region phrase names ("the back right corner": two).

    "halfway to the end wall" is the middle, not the wall; "right of the middle" is the
    right half near the centre line, so the side alone; a phrase that only states the
    viewpoint ("as you look in from the door") is no region."""
    text = reading(c)
    d = home.d
    if d.negated(text) or d.stated_frame(text) or a_way_in(home, text):
        return []
    if keeping(home, c):
        return []  # "keeping the bed on your left": guidance for the walk
    reference = d.region_reference(text)
    directions = (
        d.region_directions(text) if reference in ("ROOM", "WALL") else d.directions_in(text)
    )
    ws = words(text)
    if "halfway" in ws and reference == "WALL":
        reference = "ROOM"
        directions = ["middle"] + [x for x in directions if x in ("left", "right")]
    sides = [x for x in directions if x in ("left", "right", "front", "back")]
    if "middle" in directions and sides and contains(ws, ("of", "the")) >= 0:
        directions = sides  # "left of the middle", "to the right of center"
    return [
        RdtNode(reference=reference, direction=x, target=target, phrase=c.text, chunk_type=c.type)
        for x in directions
    ]


def static_nodes(home: Home, seq: list[Chunk], target: str) -> list[RdtNode]:
    """Room regions, then furniture references (the paper's sequential order)."""
    # a region phrase taken for a room reference ("the bedroom, across from the door")
    placed = [
        c
        for c in seq
        if c.type == "IRMRP" or (c.type == "ORMRP" and home.d.region_phrase(reading(c)))
    ]
    regions = [n for c in placed for n in region_nodes(home, c, target)]
    refs = [n for c in seq if c.type == "FURRP" if (n := furniture_node(home, c, target))]
    return regions + refs


def _move(home: Home, c: Chunk, target: str, first: bool) -> RdtNode | None:
    """The node of a move ("go forward about three metres", "turn left", "walk towards the
    dresser"), None for the entering itself or the turn in at a door."""
    text = reading(c)
    d = home.d
    ws = words(text)
    direction = d.direction(text) or "front"
    turn = direction in ("left", "right") and (ws[0] in d.turn_verbs or "turn" in ws)
    metres, until = (-1.0, "") if turn else d.distance(text)
    counted = not turn and d.counted_distance(text) > 0
    if counted and first:
        # "walk in about three metres": counted from the door, and the robot already stands
        # ENTRY_DEPTH_M inside
        metres = max(MIN_STEP_M, metres - ENTRY_DEPTH_M)
    landmark = home.furniture_in(text)
    toward = not turn and bool(landmark) and d.toward(text)
    if not turn and not landmark and entering(home, ws):
        return None  # "step in", "go inside": the entering the planner does anyway
    if turn and set(ws) & (home.family("doors") | home.family("door_counts")):
        return None  # "take the second one, on your left": the turn in at the door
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
        if c.type == "IRMRP" and is_motion(home, reading(c)):
            first = not any(n.reference == "NONE" for n in nodes)
            if (n := _move(home, c, target, first)) is not None:
                nodes.append(n)
        elif c.type == "IRMRP":
            nodes.extend(region_nodes(home, c, target))
        elif c.type == "FURRP" and (n := furniture_node(home, c, target)):
            nodes.append(n)
    return nodes
