"""Which room a route leads to, walked on the home's map from the robot's start pose.

The route's motion phrases are read in the order said, with a pose that moves as the words
do, so a door "on your left" is judged from where the robot is at that point of the route
and the way it faces then, not from the start:

- a door phrase ("the door on your right", "the second door on the left", "through the
  door ahead", "out the door behind you") takes that door of the room the robot is in:
  doors on that side and not behind it, counted by how far ahead they are;
- a bare turn ("take a right") after walking along, or right before going in, is the turn
  in at the next door on that side; otherwise it turns the robot where it stands;
- "turn around" after walking along happens at the far end of the room;
- walking "down the hall" (a room named, or "to the end") in a long room turns the robot
  along it, toward the end ahead, from whatever angle it stood at;
- passing a room or its door ("past the dining room door") walks on to just beyond that
  door, so the next door counted is one after it;
- a door phrase without a side takes the side said right after it ("the third door, on
  your left");
- "the last door on the left", or a door taken after walking "all the way" or "to the end"
  of the room, is the farthest ahead on that side (an ordinal said counts from the nearest);
- a walk of so many metres ("go up the hall two, three metres") moves the robot that far,
  short of the wall: a door counted after it is counted from there, and one the walk has
  just passed (``WALK_SLACK`` of its length: people's metres are rough) is still reached;
- walking through a door puts the robot just inside the room beyond it, facing in, so a
  later door phrase is judged from there (a route through one room into another).

The room of the last door walked through is the route's room. Pure geometry on the world's
rooms and doors, read from each chunk's typed phrase (``Home.phrase``); no word lists here.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from services.reasoner.home import Home
from services.reasoner.routes import MOTION_CHUNKS
from shared.geometry import wrap_angle
from shared.schema import Chunk, Phrase
from shared.world import Door

AHEAD_SLACK_M = 0.5  # a door this far behind the robot's shoulder still counts as ahead
SIDE_MIN_M = 0.2  # a door this far to one side is on that side
DOOR_AHEAD_SLACK_M = 0.15  # a walk meeting the wall this near a door's edge goes through it
AHEAD_RAD = math.radians(60)  # "the door ahead": within this bearing
END_GAP_M = 0.6  # "turn around" after walking along: this far before the far wall
LONG_ASPECT = 1.5  # a room this many times longer than wide is walked along ("down the hall")
ALONG_AHEAD_M = 1.0  # ... toward the end it faces if that is this far ahead, else the
ALONG_FACING_RAD = math.radians(45)  # farther end; it faces an end within this bearing
WALK_SLACK = 0.3  # a door this share of a measured walk behind its end was still reached


@dataclass
class _State:
    x: float
    y: float
    yaw: float
    room: str
    walked: bool = False  # walked along since the last turn or door
    at_end: bool = False  # walked to the far end of the room since then
    through: str = ""  # the last door walked through
    turned: bool = False  # turned since the start or the last door (faces square to a wall)
    why: str = ""
    slack_m: float = AHEAD_SLACK_M  # how far behind a door may be and still count as ahead


def _square(yaw: float) -> float:
    """A turn ends square to the walls (rooms are axis-aligned): a person told to turn
    left in a hall faces along it, whatever angle they stood at before."""
    return wrap_angle(round(yaw / (math.pi / 2)) * (math.pi / 2))


def _frame(s: _State, door: Door) -> tuple[float, float]:
    """(ahead, to the left) of the robot, metres, of a door's middle."""
    dx, dy = door.center[0] - s.x, door.center[1] - s.y
    c, n = math.cos(s.yaw), math.sin(s.yaw)
    return dx * c + dy * n, -dx * n + dy * c


def _doors(home: Home, s: _State) -> list[Door]:
    world = home.world
    return list(world.doors_of(s.room)) if s.room else list(world.doors)


def pick_door(
    home: Home, s: _State, side: str, ordinal: int, behind: bool
) -> tuple[Door | None, str]:
    """The door a phrase means and how it was counted ("door 2 on the left"); ``ordinal``
    counts from the nearest (0 = the first), -1 is the farthest ahead ("the last door")."""
    doors = [d for d in _doors(home, s) if d.id != s.through]
    framed = [(d, *_frame(s, d)) for d in doors]
    if side:
        sign = 1.0 if side == "left" else -1.0
        on = [(a, d) for d, a, lat in framed if sign * lat > SIDE_MIN_M and a > -s.slack_m]
        on.sort(key=lambda t: t[0])  # (ahead, door): doors compare only on a tie
        if not on:
            return None, ""
        if ordinal < 0:
            return on[-1][1], f"the last door on the {side}"
        if ordinal < len(on):
            return on[ordinal][1], f"door {ordinal + 1} on the {side}"
        return on[0][1], f"no door {ordinal + 1} on the {side}, so the first"
    if ordinal != 0:  # "the second door", "the last door": along the way, on either side
        on = sorted((a, d) for d, a, _ in framed if a > -s.slack_m)
        if ordinal < 0 and on:
            return on[-1][1], "the last door along the way"
        if 0 < ordinal < len(on):
            return on[ordinal][1], f"door {ordinal + 1} along the way"
        return (on[0][1], f"no door {ordinal + 1}, so the first") if on else (None, "")
    if behind:
        back = [(math.hypot(a, lat), d) for d, a, lat in framed if a < 0]
        return (min(back, key=lambda t: t[0])[1], "the door behind") if back else (None, "")
    ahead = [(abs(math.atan2(lat, a)), math.hypot(a, lat), d) for d, a, lat in framed]
    ahead = [t for t in ahead if t[0] < AHEAD_RAD]
    return (min(ahead, key=lambda t: (t[1], t[0]))[2], "the door ahead") if ahead else (None, "")


def _door_ahead(home: Home, s: _State, distance_m: float | None) -> Door | None:
    """The door of the robot's room that a walk straight on from where it stands would go
    through (the wall ahead of it has a door in its way, and no distance said stops the walk
    short of it), or None."""
    if not s.room:
        return None
    b = home.world.room(s.room).bounds
    ux, uy = math.cos(s.yaw), math.sin(s.yaw)
    exits = [
        ((hi if u > 0 else lo) - v) / u
        for v, u, lo, hi in ((s.x, ux, b.xmin, b.xmax), (s.y, uy, b.ymin, b.ymax))
        if abs(u) > 0.5
    ]
    if not exits:
        return None
    t_wall = min(exits)  # how far ahead the walk meets the room's wall
    if distance_m is not None and distance_m < t_wall:
        return None
    for door in home.world.doors_of(s.room):
        along_x = door.axis == "x"  # the door is in a north-south wall (x = wall_m)
        u, v, w = (ux, s.x, s.y + t_wall * uy) if along_x else (uy, s.y, s.x + t_wall * ux)
        if abs(u) < 0.5 or abs((door.wall_m - v) / u - t_wall) > DOOR_AHEAD_SLACK_M:
            continue
        lo, hi = door.span_m
        if lo - DOOR_AHEAD_SLACK_M <= w <= hi + DOOR_AHEAD_SLACK_M:
            return door
    return None


def _go_through(home: Home, s: _State, door: Door, why: str) -> None:
    other = door.between[1] if door.between[0] == s.room else door.between[0]
    if s.room and s.room not in door.between:
        other = door.between[0]
    entry = home.world.entry_pose(other, door.id)
    s.x, s.y, s.yaw, s.room = entry.x_m, entry.y_m, entry.yaw_rad, other
    s.walked, s.at_end, s.through, s.why, s.turned = False, False, door.id, why, False
    s.slack_m = AHEAD_SLACK_M


def _wall_ahead_m(home: Home, s: _State) -> float:
    """How far ahead of the robot, along its heading, its room's wall is."""
    b = home.world.room(s.room).bounds
    c, n = math.cos(s.yaw), math.sin(s.yaw)
    reach = [
        ((hi if v > 0 else lo) - q) / v
        for v, lo, hi, q in ((c, b.xmin, b.xmax, s.x), (n, b.ymin, b.ymax, s.y))
        if abs(v) > 1e-6
    ]
    return min(reach, default=0.0)


def _step_ahead(s: _State, t: float) -> None:
    """Move the robot ``t`` metres along its heading."""
    s.x, s.y = s.x + t * math.cos(s.yaw), s.y + t * math.sin(s.yaw)


def _to_far_end(home: Home, s: _State) -> None:
    if not s.room:
        return
    _step_ahead(s, max(0.0, _wall_ahead_m(home, s) - END_GAP_M))


def _advance(home: Home, s: _State, distance_m: float) -> None:
    """Walk ``distance_m`` straight on (short of the wall ahead): a door counted after
    it is counted from there, and one the walk may have just passed (people's metres
    are rough: ``WALK_SLACK`` of the walk) is still reached."""
    if not s.room:
        return
    t = max(0.0, min(distance_m, _wall_ahead_m(home, s) - END_GAP_M))
    _step_ahead(s, t)
    s.walked, s.slack_m = True, max(AHEAD_SLACK_M, WALK_SLACK * t)


def _door_ordinal(place: int | None) -> int:
    """The index ``pick_door`` counts by of a phrase's ordinal place (1 = the first: 0;
    -1, the last, stays -1; none said: 0)."""
    if not place:
        return 0
    return -1 if place < 0 else place - 1


def _pass(home: Home, s: _State, rooms: list[str]) -> bool:
    """Walk on to just beyond the nearest door ahead into one of ``rooms``; False when no
    door of the room the robot is in leads there."""
    ahead = []
    for d in _doors(home, s):
        if d.id != s.through and set(d.between) & set(rooms) and s.room in d.between:
            a = _frame(s, d)[0]
            if a > -AHEAD_SLACK_M:
                ahead.append((a, d))
    if not ahead:
        return False
    a, door = min(ahead, key=lambda t: t[0])
    half_m = (door.span_m[1] - door.span_m[0]) / 2
    step = max(0.0, a + half_m + SIDE_MIN_M)
    s.x, s.y = s.x + step * math.cos(s.yaw), s.y + step * math.sin(s.yaw)
    s.walked = True
    return True


def _along(home: Home, s: _State) -> None:
    """Face along a long room (a hallway) toward the end ahead of the robot: the end it
    faces (within ``ALONG_FACING_RAD``) when that is at least ``ALONG_AHEAD_M`` ahead, else
    the end with more of the room ahead."""
    if not s.room:
        return
    b = home.world.room(s.room).bounds
    w, h = b.xmax - b.xmin, b.ymax - b.ymin
    if max(w, h) < LONG_ASPECT * min(w, h):
        return
    if w > h:
        ends = [(0.0, b.xmax - s.x), (math.pi, s.x - b.xmin)]
    else:
        ends = [(math.pi / 2, b.ymax - s.y), (-math.pi / 2, s.y - b.ymin)]
    faced = [
        e
        for e in ends
        if e[1] >= ALONG_AHEAD_M and abs(wrap_angle(e[0] - s.yaw)) <= ALONG_FACING_RAD
    ]
    s.yaw = (faced or [max(ends, key=lambda e: e[1])])[0][0]


def _walk(home: Home, s: _State, along: bool, to_end: bool) -> None:
    """The walk a phrase says: along a long room ("down the hall"), to its end."""
    if along:
        _along(home, s)
    if to_end:
        s.walked, s.at_end = True, True


def leaves(p: Phrase, room: str) -> bool:
    """The phrase leaves the room ("come out of the bedroom"), not walks along it past
    something ("down the hall, past all the doors")."""
    return bool(room) and room in p.rooms and p.passing and not (p.doors_passed or p.forward)


def walk_route(home: Home, seq: list[Chunk]) -> tuple[str, str]:
    """(room id, why) of the room the route's doors lead into, or ("", "") when the route
    walks through no door."""
    world = home.world
    r = world.robot
    start = world.room_at(r.start_x_m, r.start_y_m)
    s = _State(r.start_x_m, r.start_y_m, r.start_yaw_rad, start.id if start else "")
    ordered = sorted(seq, key=lambda c: c.start)
    for k, c in enumerate(ordered):
        p = home.phrase(c)
        # a move, or a way through ("through the door on your left"); "by the door" is not
        motion = c.type in MOTION_CHUNKS or p.motion
        if not motion and not p.path:
            continue
        if p.turn_around:
            if s.walked:
                _to_far_end(home, s)
            s.yaw, s.walked, s.at_end, s.turned = _square(s.yaw + math.pi), False, False, True
            s.slack_m = AHEAD_SLACK_M
        nxt = ordered[k + 1] if k + 1 < len(ordered) else None
        side = p.side
        if not side and p.door and not p.passing and nxt is not None and home.phrase(nxt).bare_side:
            side = home.phrase(nxt).side  # "the third door, on your left"
        ordinal = _door_ordinal(p.ordinal) if p.counted == "door" else 0
        walking = p.motion or p.forward or p.path
        along = walking and not s.through and (p.to_end or s.room in p.rooms)
        to_end = walking and p.to_end
        turn_first = bool(side) and not p.door and p.motion  # "go left along the hall"
        if not turn_first:
            _walk(home, s, along, to_end)
        doors_out = list(world.doors_of(s.room)) if s.room else []
        if leaves(p, s.room) and not p.door and len(doors_out) == 1:
            # "come out of the bedroom": through the one door it has
            _go_through(home, s, doors_out[0], f"the one door out of the {s.room}: '{c.text}'")
            continue
        passed = [rm for rm in p.rooms if rm != s.room]
        if p.passing and not p.through and passed and _pass(home, s, passed):
            continue
        if ordinal == 0 and s.at_end:
            ordinal = -1  # "all the way down, the door on the right": the farthest
        # a door the route takes: with a verb, a way through, a side or a count ("the
        # door in it" only describes a wall)
        taken = p.motion or p.path
        if (
            (p.door or p.counts_one)
            and not p.doors_passed  # "past all the doors": none of them is taken
            and (taken or side or ordinal != 0 or p.behind)
        ):
            door, how = pick_door(home, s, side, ordinal, p.behind)
            if door is not None:
                _go_through(home, s, door, f"{how} ({door.id}): '{c.text}'")
                continue
        going_in = nxt is not None and (nxt.type == "ORMTP" or home.phrase(nxt).entering)
        # a turn ("take a right", "on your left, go in"); a bare "on your right" is a place.
        # Before any door, a turn after walking along is the turn in at the next door on
        # that side; inside a room, only a turn right before going in is.
        if side and (p.motion or going_in):
            # "you'll pass four doors on your right": the side of doors passed, no turn in
            turn_in = not p.doors_passed and (going_in or (s.walked and not s.through))
            door, how = pick_door(home, s, side, ordinal, False) if turn_in else (None, "")
            if door is not None:
                _go_through(home, s, door, f"the turn in at {how} ({door.id}): '{c.text}'")
                continue
            s.yaw = _square(s.yaw + (math.pi / 2 if side == "left" else -math.pi / 2))
            s.walked, s.at_end, s.turned, s.slack_m = False, False, True, AHEAD_SLACK_M
            if turn_first:
                _walk(home, s, along, to_end)
            continue
        if p.forward and not s.through:
            door = _door_ahead(home, s, p.distance_m) if s.turned else None
            if door is not None:  # "turn to your right, keep walking forward": through it
                _go_through(home, s, door, f"the door straight ahead ({door.id}): '{c.text}'")
                continue
            s.walked = True
        if (p.forward or p.motion) and p.distance_m is not None and not s.through:
            _advance(home, s, p.distance_m)  # "go up the hall two, three metres"
    return (s.room, s.why) if s.through else ("", "")
