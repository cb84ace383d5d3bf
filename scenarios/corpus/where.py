"""Where descriptions: [Target] + [In] + [Room] + [Room Reference], for any home.

Judged from the entry pose of the room through the door of the shortest way there (the
view on walking in), or from the start pose when the robot starts in the room; then the
room reference is "where you are" and no pattern says "when you walk in" or "if you go
into". The room's side is that of the first door of the way there, seen from the start.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from scenarios.corpus import truth as T
from scenarios.corpus.assembly import (
    ABSORBED_PREPOSITIONS,
    IS,
    OBJ,
    Part,
    TemplateError,
    under_furtp,
)
from shared.schema import Pose

if TYPE_CHECKING:
    from scenarios.corpus.generator import Generator

# patterns that assume the robot walks in, and what a robot already in the room hears
_HERE_PATTERN = {"look": "obtp_first", "if_go": "find"}


def view_of(g: Generator, room: str, goal: tuple[float, float]) -> Pose:
    """The pose a static description is judged from."""
    path = T.door_path(g.w, room, goal)
    if path is None:
        raise TemplateError(f"the {room} cannot be reached from the start")
    if not path.doors:
        return T.start_pose(g.w)
    return T.entry_pose(g.w, room, path.doors[-1])


def side_part(g: Generator, rid: str, sid: str, age: str, ad: str, room: str, side: str) -> Part:
    if side in ("left", "right"):
        pool = g.t["room_side"][age][ad]
    else:
        pool = g.t["room_side_other"][side][ad]
    text = g.pick(pool, sid, "room_side", age, ad, rid=rid).format(side=side)
    return Part(
        text, "ORMRP", parent="ormtp", meaning={"kind": "room_side", "room": room, "side": side}
    )


def where_parts(
    g: Generator, rid: str, sid: str, lm: str, age: str, ad: str, spec: dict[str, Any] | None
) -> list[Part]:
    """The parts of a where description."""
    _, furn, room = g.facts(sid)
    view = view_of(g, room, furn.center_m)
    side = T.room_side(g.w, room, furn.center_m)
    rname = g.room_name(room)
    pattern = g.pick(g.t["where_patterns"][age][ad], sid, "where_pattern", age, ad, rid=rid)
    if rid == g.fig1.get("id"):
        pattern = "figure1"
    if side == "here":
        pattern = _HERE_PATTERN.get(pattern, pattern)
    sp = side_part(g, rid, sid, age, ad, room, side)
    regions = g.regions_for(rid, sid, ad, view)
    if pattern == "figure1":
        regions = [g.fig1["region"]]
    rest = where_rest(g, rid, sid, lm, ad, spec, regions, view, pattern == "figure1")
    obj = {"kind": "object"}
    room_m = {"kind": "room", "room": room}
    if pattern in ("obtp_first", "look", "figure1"):
        parts = [
            Part(f"{OBJ} {IS} in", "OBTP", key="obtp", meaning=obj),
            Part(" "),
            Part(f"the {rname}", "ORMTP", key="ormtp", meaning=room_m),
            Part(" "),
            sp,
        ]
        if pattern == "obtp_first":
            parts += [Part(", "), *rest, Part(".")]
        elif pattern == "look":
            # the verb joins the phrase it governs, as in "go into the bedroom"; the
            # perspective clause "when you walk in" is no chunk (it states no place,
            # and a motion chunk would make the static description a dynamic one)
            rest[0].text = "look " + rest[0].text
            parts += [Part(". When you walk in, "), *rest, Part(".")]
        else:
            parts += [Part(" "), *rest]
    elif pattern == "room_first":
        first = rest[0]
        word, _, after = first.text.partition(" ")
        obtp = f"{OBJ} {IS}"
        if word in ABSORBED_PREPOSITIONS and after:
            obtp, first.text = f"{OBJ} {IS} {word}", after
        parts = [
            Part(f"in the {rname}", "ORMTP", key="ormtp", meaning=room_m),
            Part(" "),
            sp,
            Part(", "),
            Part(obtp, "OBTP", key="obtp", meaning=obj),
            Part(" "),
            *rest,
            Part("."),
        ]
    elif pattern == "find":
        parts = [
            Part(f"you will find {OBJ}", "OBTP", key="obtp", meaning=obj),
            Part(" "),
            Part(f"in the {rname}", "ORMTP", key="ormtp", meaning=room_m),
            Part(" "),
            sp,
            Part(", "),
            *rest,
            Part("."),
        ]
    elif pattern == "if_go":
        parts = [
            Part("if you "),
            Part(f"go into the {rname}", "ORMTP", key="ormtp", meaning=room_m),
            Part(" "),
            sp,
            Part(", "),
            Part(f"you will find {OBJ}", "OBTP", key="obtp", meaning=obj),
            Part(" "),
            *rest,
            Part("."),
        ]
    else:
        raise TemplateError(f"unknown where pattern {pattern!r}")
    return parts


def where_rest(
    g: Generator,
    rid: str,
    sid: str,
    lm: str,
    ad: str,
    spec: dict[str, Any] | None,
    regions: list[str],
    view: Pose,
    figure1: bool,
) -> list[Part]:
    _, furn, room = g.facts(sid)
    regs = [g.region_part(rid, sid, r, ad, furn, room, view, "where") for r in regions]
    parts: list[Part] = []
    if lm == "none":
        for k, rp in enumerate(regs):
            parts += ([Part(", ")] if k else []) + rp
        return parts
    parts.append(g.furtp(rid, sid, "where", ad, "on the "))
    if lm == "goal":
        for k, rp in enumerate(regs):
            parts += [Part(", " if k else " ")] + under_furtp(rp)
        return parts
    relation = g.furrp(rid, sid, "where", ad, spec, view)
    if figure1:  # "on the table to the right side behind the couch"
        return parts + [Part(" "), *under_furtp(regs[0]), Part(" "), relation]
    parts += [Part(" "), relation]
    if ad == "human":
        parts += [Part(", "), *under_furtp(regs[-1])]
    return parts
