"""Which room a description means (paper section III.D, step 2): the room it names (not
one passed on the way, left or waved off, nor the start room, nor one walked through on the
way to another, nor one that only tells where in another room: "the end nearest the hall"), else
the room the route's doors lead into, walked from the start
(:mod:`services.reasoner.walker`), else, for a route that takes no door, the room it starts
in, else the one room holding every furniture item it names, else the room the robot is in.

A room that cannot hold what the object is said to be on is not the goal ("through the
kitchen door, then the door at the far end, that's the spare room; it's on the desk" when
the kitchen has no desk): each of those steps keeps to the rooms that have the target
furniture, when one of them does, before taking a room without it. The room the robot is
in, named, is the goal when no other room named has the target; when no room is said to
hold it, the one room that has such an item is.
"""

from __future__ import annotations

import math
import re
from dataclasses import replace

from services.reasoner.home import Home, reading
from services.reasoner.said import said_after, sentence_before
from services.reasoner.walker import leaves, walk_route
from shared.geometry import wrap_angle
from shared.lexicon import words as lexicon_words
from shared.schema import Chunk, Phrase

ENTER_GAP = 4  # the most characters between a room named and the going in ("; go in")
DISMISSAL_CHARS = 40  # how far after a room its dismissal is looked for ("..., skip that one")


def room_on_side(home: Home, side: str, ordinal: int = 0, from_far_end: bool = False) -> str:
    """The room whose door is on ``side`` ('left'/'right', or '' for either) of the
    robot's start pose; ``ordinal`` counts those doors from the nearest (0 = first), or
    from the farthest when the robot has turned around at the far end."""
    r = home.world.robot
    doors = []
    for door in home.world.doors:
        dx, dy = door.center[0] - r.start_x_m, door.center[1] - r.start_y_m
        rel = wrap_angle(math.atan2(dy, dx) - r.start_yaw_rad)
        if not side or (rel < 0) == (side == "right"):
            doors.append((math.hypot(dx, dy), door))
    doors.sort(key=lambda d: -d[0] if from_far_end else d[0])
    if ordinal >= len(doors):
        return ""
    start = home.start
    return next(rm for rm in doors[ordinal][1].between if start is None or rm != start.id)


def _gone_into(home: Home, c: Chunk, seq: list[Chunk], text: str) -> bool:
    """The route goes into the room ``c`` names: its words go in ("into the study"), the
    next words said are the going in ("the dining room; go in"), or it names the room a door
    just taken leads into ("go in the door behind you on your left, that's the spare room":
    the last move before it in its sentence takes a door, and it opens with "that")."""
    if home.phrase(c).into or home.phrase(c).motion:
        return True
    after = said_after(c, seq)
    if after is not None and home.phrase(after).entering and after.start - c.end <= ENTER_GAP:
        return True
    sentence_start = c.start - len(sentence_before(c, text))
    moves = [d for d in seq if sentence_start <= d.start < c.start and home.phrase(d).motion]
    words = reading(c).lower().split()
    return (
        bool(moves)
        and home.phrase(max(moves, key=lambda d: d.start)).door
        and bool(words)
        and words[0] in home.lex.family("demonstratives")
    )


def choose_room(home: Home, seq: list[Chunk], text: str = "", target: str = "") -> tuple[str, str]:
    """(room id, why) of the description's chunks, or ("", "") when none can be derived;
    ``target`` names the furniture the object is on ("" when the description names none)."""
    holding = home.rooms_answering(target) if target else None

    def fits(room: str) -> bool:
        return holding is None or room in holding

    named_rooms = [(room, c) for c in seq if c.type == "ORMTP" for room in home.phrase(c).rooms]
    # the room the robot starts in is the way ("down the hall"), not the goal; nor is a
    # room passed on the way ("go past the family room door", "walk by the bedroom"), nor
    # one a place is told by ("the end nearest the hall", "near the kitchen door"), nor one
    # waved off ("that's the spare room, skip that one")
    goals = [
        (room, c)
        for room, c in named_rooms
        if (home.start is None or room != home.start.id)
        and not home.phrase(c).passing
        and not home.phrase(c).relation
        and not _told_from(home, c, text)
        and not _dismissed(home, c, text)
    ]
    # "go through the kitchen into the dining room", "across the spare room to the door":
    # a room walked through is the way, as is one gone into before the route goes into
    # another ("into the spare room, then the door on your left into the family room ...
    # into the study")
    goals.sort(key=lambda g: g[1].start)
    into = [(room, c) for room, c in goals if _gone_into(home, c, seq, text)]
    # a room walked along before another is named is the way too ("down hall ... lounge
    # door on your left. In")
    ways = {id(c) for _, c in goals[:-1] if home.phrase(c).through or home.phrase(c).path}
    # ... and a room gone into before another is named ("through the door into the hall ...
    # the kitchen's the door across ... in you go")
    ways |= {id(c) for room, c in into if any(g.start > c.start and r != room for r, g in goals)}
    if goals:  # "the door to the spare room ... into the main bedroom": the way
        last_room, last = goals[-1]
        ways |= {
            id(c)
            for room, c in goals
            if c.start < last.start
            and (home.phrase(c).door or home.phrase(c).toward)
            and room != last_room
        }
    goals = [(room, c) for room, c in goals if id(c) not in ways] or goals
    for room, c in [g for g in goals if fits(g[0])]:
        return room, f"named in '{c.text}'"
    walked = walk_route(home, seq)
    if walked[0] and fits(walked[0]):
        return walked
    start = home.start.id if home.start is not None else ""
    left = any(leaves(home.phrase(c), start) for c in seq)
    stays = start and not walked[0] and not goals and not left and _walks(home, seq)
    if stays and _holds_kind(home, start, target):
        # "go straight down the hall to the end, the phone's on the little table there": a
        # route that takes no door, names no room and does not leave ("come out of the
        # bedroom") ends in the room it starts in
        return start, "the route takes no door (the room the robot is in)"
    for room, c in _item_rooms(home, seq):  # "on the guest bed", "the kitchen table"
        if fits(room):
            return room, f"the room of the item in '{c.text}'"
    for room, c in named_rooms:  # "it's in the kitchen" said in the kitchen
        if room == start and fits(room):
            return room, f"named in '{c.text}' (the room the robot is in)"
    said = [g for g in goals if not (home.phrase(g[1]).door or home.phrase(g[1]).toward)]
    if holding is not None and len(holding) == 1 and not said:
        # no room is said to hold it (a room's door or a way toward one is not): the one
        # room that can
        room = next(iter(holding))
        return room, f"the only room with a {target}"
    for room, c in goals or [(r, c) for r, c in named_rooms if not _told_from(home, c, text)]:
        return room, f"named in '{c.text}'"
    if walked[0]:
        return walked
    named = [n for c in seq if c.type in ("FURTP", "FURRP") for n in home.phrase(c).furniture]
    candidates = None
    for n in named:
        rooms = home.rooms_answering(n)
        candidates = rooms if candidates is None else candidates & rooms
    if candidates and len(candidates) == 1:
        return next(iter(candidates)), f"the only room with {', '.join(named)}"
    # nothing says another room: the object is where the robot is ("it's right in front
    # of you", "just go forward a couple of steps"), unless the description names a kind
    # of room this home lacks
    lacks = missing_room(home, text or " ".join(c.norm or c.text for c in seq))
    here = candidates is None or (home.start is not None and home.start.id in candidates)
    says = any(_says_where(home.phrase(c)) for c in seq)
    if home.start is not None and says and not lacks and here:
        return home.start.id, "the room the robot is in (the description names no other)"
    return "", ""


def _item_rooms(home: Home, seq: list[Chunk]) -> list[tuple[str, Chunk]]:
    """Rooms an item is named by ("the guest bed", "the spare room's nightstand") that
    hold an item of that name; not a room a side of the item faces ("the kitchen side of
    the bed") nor one passed."""
    out = []
    for c in seq:
        p = home.phrase(c)
        if c.type not in ("FURTP", "FURRP") or p.passing or p.room_wall or not p.furniture:
            continue
        holding = home.rooms_holding(p.furniture[0])
        out += [(room, c) for room in p.rooms if room in holding]
    return out


def _walks(home: Home, seq: list[Chunk]) -> bool:
    """The description walks somewhere: a move along, through or a distance (not only a
    turn)."""
    for c in seq:
        p = home.phrase(c)
        if p.motion and not p.turn and (p.forward or p.path or p.to_end or p.distance_m):
            return True
    return False


def _told_from(home: Home, c: Chunk, text: str) -> bool:
    """A room a place is told from, not the goal: "the end furthest from the guest room",
    "that's away from the hall", "if you're looking in from the hall door"; but for the room
    the object is brought from ("bring the mug back from the guest room": a verb of
    fetching before "from" in its sentence)."""
    words = reading(c).lower().split()
    at = next((k for k, w in enumerate(words) if w in home.lex.family("origin_words")), -1)
    if at < 0:
        return False
    sentence = sentence_before(c, text).lower()
    before = {*re.findall(r"[a-z]+", sentence), *words[:at]}
    return not before & home.lex.family("brought_from")


def _dismissed(home: Home, c: Chunk, text: str) -> bool:
    """The room is waved off: by the words right after it ("the first door on your left is
    the spare room, skip that one, the next one along is my bedroom"), or as what a door
    turned down leads to, in a sentence that opens with a negation ("through the second
    doorway. Not the first one, that is the spare room"). Passed, not the goal."""
    after = lexicon_words(text[c.end : c.end + DISMISSAL_CHARS])
    while after and after[0] in home.lex.family("dismissal_leads"):
        after = after[1:]
    if any(tuple(after[: len(p)]) == p for p in home.lex.phrase_family("dismissals")):
        return True
    sentence = lexicon_words(sentence_before(c, text))
    words = reading(c).lower().split()
    return (
        bool(sentence and words)
        and sentence[0] in home.lex.family("negations")
        and words[0] in home.lex.family("demonstratives")
    )


def _holds_kind(home: Home, room: str, target: str) -> bool:
    """The room holds an item of the target's name or of its kind's head word ("the
    little table": a table), or the description names no support. A kind's name is that
    kind only ("coffee table" is not "table" where the home has coffee tables)."""
    if not target:
        return True
    if any(f.category.lower() == target.lower() for f in home.world.furniture):
        return room in home.rooms_holding(target)
    return room in home.rooms_answering(target) or room in home.rooms_holding(target.split()[-1])


def _says_where(p: Phrase) -> bool:
    """The phrase tells something of a place: an item, a side, a region, a relation, a
    move or a distance (not words the lexicon cannot read)."""
    return bool(p.objects or p.furniture or p.directions or p.region or p.relation or p.motion) or (
        p.distance_m is not None
    )


def moves_at_home(home: Home, seq: list[Chunk], room: str) -> list[Chunk]:
    """A route in the room the robot starts in, through no door ("turn around and go
    straight to the wall, the keys are a bit to your left"): its moves are moves inside
    that room, walked there, not the way to another."""
    r = home.world.robot
    start = home.world.room_at(r.start_x_m, r.start_y_m)
    if start is None or start.id != room:
        return seq
    phrases = [home.phrase(c) for c in seq]
    if any(p.door or p.entering or p.rooms for p in phrases if p.motion):
        return seq
    return [
        replace(c, type="IRMRP") if c.type == "ORMRP" and p.motion else c
        for c, p in zip(seq, phrases, strict=True)
    ]


def inside(home: Home, c: Chunk, room: str) -> Chunk:
    """A side phrase taken for the room's side that cannot be ("the bedroom, then it's
    over to your right" when the bedroom's door is on the left) says where inside."""
    p = home.phrase(c)
    if c.type != "ORMRP" or not room or p.motion or not p.side or p.door:
        return c
    on_side = room_on_side(home, p.side)
    if not on_side or on_side == room:
        return c
    return replace(c, type="IRMRP")


def missing_room(home: Home, text: str) -> str:
    """A kind of room the description names that this home does not have ("the fork is
    in the kitchen"), or ""."""
    return home.reader.missing_room(text)
