"""Route phrases: which phrases are moves, the entering itself, a way in, and guidance for
the walk ("keeping the bed on your left", "until you reach the wall") that says how to walk,
not where the object is. Pure functions over chunks and their typed phrases
(``Chunk.phrase``); no word lists here."""

from __future__ import annotations

from services.reasoner.home import Home
from shared.schema import Chunk, RdtNode

MOTION_CHUNKS = ("ORMRP", "IRMRP")


def walk_guidance(home: Home, seq: list[Chunk]) -> dict[int, str]:
    """Phrases that tell how to walk, not where the object is (id -> note): "keeping the
    bed on your left" (and the side phrase after it) and "until you reach the wall"."""
    out: dict[int, str] = {}
    ordered = sorted(seq, key=lambda c: c.start)
    for k, c in enumerate(ordered):
        p = home.phrase(c)
        if p.keeping and c.type in ("FURTP", "FURRP", "IRMRP"):
            out[id(c)] = f"'{c.text}': how to walk, not where the object is"
            nxt = ordered[k + 1] if k + 1 < len(ordered) else None
            if nxt is not None and nxt.type == "IRMRP" and home.phrase(nxt).bare_side:
                out[id(nxt)] = f"'{nxt.text}': the side to keep it on"
        elif c.type == "IRMRP" and p.ends_move:
            out[id(c)] = f"'{c.text}': where a move ends"
    return out


def turns_in(home: Home, seq: list[Chunk]) -> dict[int, str]:
    """ "turn left into the bedroom", "turn right and go through it": a turn right before
    the room's name or the entering itself is the turn in at its door, not a move inside
    (id -> note)."""
    ordered = sorted(seq, key=lambda c: c.start)
    out = {}
    for c, nxt in zip(ordered, ordered[1:], strict=False):
        p = home.phrase(c)
        if c.type != "IRMRP" or not (p.motion and p.side):
            continue
        if nxt.type == "ORMTP" or (nxt.type == "IRMRP" and home.phrase(nxt).entering):
            out[id(c)] = f"'{c.text}': the turn in at the door"
    return out


def way_landmarks(
    home: Home, seq: list[Chunk], found: list[RdtNode], room: str
) -> tuple[list[RdtNode], list[str]]:
    """(nodes kept, notes): a furniture reference said on the way, before the description
    enters its last room ("with the dining table on your left, take the door on your right
    into the guest room", "a doorway with the bookcase beside it; go through"), or a move
    toward one ("walk up the dining room nearly to the sideboard, then ... into the
    office"), or an item said to be passed wherever it is said ("ur passing the end of the
    big table"), that the goal room lacks but another room holds is a landmark of the way,
    not of the goal: its node is dropped. Any other reference the room lacks stays (and the
    translation is refused for it)."""
    entries = [
        c.start
        for c in seq
        if c.type == "ORMTP"
        or (home.phrase(c).motion and home.phrase(c).rooms)
        or (home.phrase(c).motion and home.phrase(c).through)  # "go through", into the room
        or home.phrase(c).entering  # "... just before the hall table. Inside, it's on ..."
    ]
    if not room or not entries:
        return found, []
    last_entry = max(entries)
    starts = {c.text: c.start for c in seq}
    passed = {c.text for c in seq if home.phrase(c).passing}  # "you're passing the table"
    kept, said = [], []
    for n in found:
        refs = [r for r in (n.reference_object, n.second_reference_object) if r]
        lacking = [r for r in refs if room not in home.rooms_holding(r)]
        on_the_way = starts.get(n.phrase, last_entry) < last_entry or n.phrase in passed
        if (
            (n.reference == "FURNITURE" or n.direction == "toward")
            and lacking
            and on_the_way
            and all(home.rooms_holding(r) for r in lacking)
        ):
            said.append(f"'{n.phrase}': a landmark on the way, not in the {room}")
            continue
        kept.append(n)
    return kept, said
