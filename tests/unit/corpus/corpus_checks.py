"""Checks every corpus record must pass: spans, nesting, withholding, and truth in the world.

Each check returns a list of problems (empty when the record is right), so a test can
report every broken record at once.
"""

from __future__ import annotations

import math
import re
from typing import Any

from scenarios.corpus import truth as T
from scenarios.corpus.records import CHUNK_TYPES, PARENT_OF, preorder, with_parents
from shared.world import World

RELATION_WORDS = {
    "behind": ("behind", "back"),
    "front": ("front",),
    "left": ("left",),
    "right": ("right",),
    "next_to": ("next", "beside", "by"),
    "near": ("near",),
    "foot_of": ("foot",),
}
SIDE_WORDS = {
    "left": ("left",),
    "right": ("right",),
    "ahead": ("ahead", "front"),
    "behind": ("behind", "back"),
    "here": ("where", "here"),
}
VIEWER_WORDS = {"front": ("front", "ahead"), "left": ("left",), "right": ("right",)}


def words(text: str) -> list[str]:
    return re.findall(r"[a-z]+", text.lower())


def contains_name(text: str, name: str) -> bool:
    return re.search(r"\b" + re.escape(name.lower()) + r"\b", text.lower()) is not None


def span_problems(text: str, chunks: list[dict[str, Any]], where: str) -> list[str]:
    """Spans cut the text exactly, are trimmed, disjoint, and nest as the chunker nests."""
    out = []
    spans = []
    for c, parent in with_parents(chunks):
        s, e = c["start"], c["end"]
        if c["type"] not in CHUNK_TYPES:
            out.append(f"{where}: unknown chunk type {c['type']!r}")
        if not (0 <= s < e <= len(text)) or text[s:e] != c["text"]:
            out.append(f"{where}: span {s}:{e} does not cut {c['text']!r}")
            continue
        if (
            c["text"] != c["text"].strip()
            or not c["text"][0].isalnum()
            or not (c["text"][-1].isalnum() or c["text"][-1] == "'")
        ):
            out.append(f"{where}: {c['text']!r} is not trimmed to words")
        if parent is not None:
            if PARENT_OF.get(c["type"]) != parent["type"]:
                out.append(f"{where}: {c['type']} under {parent['type']}")
            if parent.get("children") and c.get("children"):
                out.append(f"{where}: nesting deeper than two levels at {c['text']!r}")
        spans.append((s, e, c["text"]))
    spans.sort()
    for (_, e0, t0), (s1, _, t1) in zip(spans, spans[1:], strict=False):
        if s1 < e0:
            out.append(f"{where}: {t0!r} and {t1!r} overlap")
    for siblings in [chunks] + [c["children"] for c in preorder(chunks)]:
        starts = [c["start"] for c in siblings]
        if starts != sorted(starts):
            out.append(f"{where}: siblings out of text order")
    return out


def withheld_problems(record: dict[str, Any], world: World) -> list[str]:
    """The withheld text names no object of the scenario and says 'the target' instead."""
    wt = record["withheld"]
    if "target" not in wt.lower():
        return [f"withheld text has no 'target': {wt!r}"]
    if record["scenario"] is None:
        return []
    masked = wt.lower()
    for name in sorted(
        {n.lower() for f in world.furniture for n in (*f.names, f.category)}, key=len, reverse=True
    ):  # "computer desk" is furniture, not the laptop
        masked = re.sub(r"\b" + re.escape(name) + r"\b", " ", masked)
    target = world.scenario(record["scenario"]).target
    return [
        f"withheld text still names the object ({name!r}): {wt!r}"
        for name in (target.object, *target.names)
        if contains_name(masked, name)
    ]


def meaning_problems(record: dict[str, Any], world: World) -> list[str]:
    """Every chunk's meaning holds in the world, as stated, in the stated frame."""
    g = record["gold"]
    out = []
    flat = list(preorder(g["chunks"]))
    meanings = g["meaning"]
    if [(m["type"], m["phrase"]) for m in meanings] != [(c["type"], c["text"]) for c in flat]:
        return ["meanings do not follow the chunks in pre-order"]
    room = g["room"]
    furn = world.furniture_by_id(g["furniture"]) if g["furniture"] else None
    ambiguous, frame = False, "intrinsic"
    for m in meanings:
        kind, phrase = m.get("kind"), m["phrase"]
        ws = words(phrase)
        if kind in ("viewer", "region", "support", "furniture") and (
            furn is None or m["figure"] != furn.id
        ):
            out.append(f"{phrase!r}: figure is not the gold furniture")
            continue
        if kind == "room" or (kind == "move" and "room" in m):
            r = world.room(m["room"])
            if m["room"] != room or not any(contains_name(phrase, n) for n in r.names):
                out.append(f"{phrase!r} does not name the gold room {room}")
        elif kind == "room_side":
            side = T.room_side(world, room, furn.center_m) if furn else None
            if m["room"] != room or m["side"] != side or not set(SIDE_WORDS[m["side"]]) & set(ws):
                out.append(f"{phrase!r}: the {room} is not on the {m['side']}")
        elif kind == "support":
            if m["name"] not in furn.names or not contains_name(phrase, m["name"]):
                out.append(f"{phrase!r}: {m['name']!r} is not a name of the {furn.id}")
        elif kind == "furniture":
            ground = world.furniture_by_id(m["ground"])
            if ground.room != furn.room or ground.id == furn.id:
                out.append(f"{phrase!r}: the {ground.id} is not another item of the room")
            if m["ground_name"] not in (*ground.names, ground.category) or not contains_name(
                phrase, m["ground_name"]
            ):
                out.append(f"{phrase!r}: does not name the {ground.id}")
            if not any(w in ws for w in RELATION_WORDS[m["relation"]]):
                out.append(f"{phrase!r} does not say {m['relation']}")
            view = T.pose_from(m["viewpoint"])
            readings = T.furniture_readings(m["relation"], furn, ground, view)
            if readings != m["readings"]:
                out.append(f"{phrase!r}: stored readings {m['readings']} != {readings}")
            meant = m["frame"] if m["relation"] in T.PROJECTIVE else "intrinsic"
            if not readings[meant]:
                out.append(f"{phrase!r} is false in the {meant} frame from {view}")
            if m["relation"] in T.PROJECTIVE:
                frame = m["frame"]
                ambiguous = ambiguous or readings["intrinsic"] != readings["relative"]
        elif kind == "viewer":
            if not T.viewer_holds(m["relation"], furn, T.pose_from(m["viewpoint"])):
                out.append(f"{phrase!r}: the {furn.id} is not {m['relation']} of the viewer")
            if not any(w in ws for w in VIEWER_WORDS[m["relation"]]):
                out.append(f"{phrase!r} does not say {m['relation']}")
        elif kind == "region":
            if not T.region_holds(m["region"], furn, world.room(room), T.pose_from(m["viewpoint"])):
                out.append(f"{phrase!r}: the {furn.id} is not in the {m['region']} region")
        elif kind == "object":
            s, e = g.get("object_span", (-1, -1))
            c = next(c for c in flat if c["type"] == "OBTP")
            if record["scenario"] is not None and not (c["start"] <= s < e <= c["end"]):
                out.append("the object phrase is not inside the OBTP")
        elif kind != "move":
            out.append(f"{phrase!r}: unknown meaning {kind!r}")
    if g["frame_ambiguous"] != ambiguous:
        out.append(f"frame_ambiguous is {g['frame_ambiguous']}, the geometry says {ambiguous}")
    if g["frame"] != frame:
        out.append(f"frame is {g['frame']!r}, the stated relation is meant {frame!r}")
    if ambiguous and not g.get("note"):
        out.append("a frame-ambiguous record needs a note of the frame meant")
    if furn is not None:
        fits = T.referents(meanings, world, room)
        if g.get("referents") != fits:
            out.append(f"referents are {g.get('referents')}, the truth conditions fit {fits}")
        if furn.id not in fits:
            out.append(f"the description does not fit its own {furn.id}")
        other = "relative" if frame == "intrinsic" else "intrinsic"
        want = T.referents(meanings, world, room, other) if ambiguous else None
        if g.get("other_frame_referents") != want:
            out.append(f"other_frame_referents are {g.get('other_frame_referents')}, not {want}")
    return out


def move_chunks(record: dict[str, Any]) -> list[dict[str, Any]]:
    """The motion chunks of a how description: top level, before the object phrase."""
    out = []
    for c in record["gold"]["chunks"]:
        if c["type"] == "OBTP":
            break
        out.append(c)
    return out


def route_problems(record: dict[str, Any], world: World, grid) -> list[str]:
    """Walk the moves the words say; it must stay clear and end facing the gold furniture."""
    g = record["gold"]
    meanings = {(m["type"], m["phrase"]): m for m in g["meaning"]}
    moves = move_chunks(record)
    flagged = [m for m in g["meaning"] if m.get("kind") == "move"]
    if record["instruction"] == "where":
        return ["a where description with moves"] if flagged else []
    if len(moves) != len(flagged) or any(
        meanings[(c["type"], c["text"])].get("kind") != "move" for c in moves
    ):
        return ["the move chunks are not the top-level chunks before the object phrase"]
    start_room = T.start_room(world)
    try:
        per_move = [T.steps_of(c["text"]) for c in moves]
    except ValueError as exc:
        return [str(exc)]
    steps = [s for ss in per_move for s in ss]
    walk = T.walk(steps, world, grid, goal_room=g["room"])
    if not walk.ok:
        return [f"route not passable: {walk.reason}"]
    goal_room = g["room"] or walk.rooms[-1]  # a withheld description: where it leads
    crosses = goal_room != start_room
    if len(moves) < (2 if crosses else 1):
        return [f"only {len(moves)} moves for a route from the {start_room}"]
    out = []
    end = walk.final
    # moves up to the one entering the room (or turning toward the door it then walks
    # through) are ORMRP, later ones IRMRP; all are IRMRP when the robot starts inside
    last_out = -1
    if crosses:
        k, n = 0, 0
        for i, ss in enumerate(per_move):
            n += len(ss)
            if _in_room(world, walk.poses[n - 1], goal_room):
                k = i
                break
        last_out = k if any(s.kind == "enter" for s in per_move[k]) else k - 1
    for i, c in enumerate(moves):
        expect = "ORMTP" if c["type"] == "ORMTP" else "ORMRP" if i <= last_out else "IRMRP"
        if c["type"] != expect:
            out.append(f"move {c['text']!r} is {c['type']}, expected {expect}")
    if walk.rooms[0] != start_room or (g["room"] and walk.rooms[-1] != g["room"]):
        out.append(f"the walk passes {walk.rooms}, not into the {g['room']}")
    if (
        g.get("route_end") is None
        or math.dist((end.x_m, end.y_m), g["route_end"][:2]) > 0.05
        or abs(T.wrap_angle(end.yaw_rad - g["route_end"][2])) > 1e-3
    ):
        out.append(f"route_end {g.get('route_end')} but the walk ends at {T.pose_list(end)}")
    for m in g["meaning"]:
        if "viewpoint" in m and math.dist(m["viewpoint"][:2], (end.x_m, end.y_m)) > 0.05:
            out.append(f"{m['phrase']!r} is judged from {m['viewpoint']}, not the route's end")
    if g["furniture"]:
        furn = world.furniture_by_id(g["furniture"])
        if not T.goal_in_view(end, furn):
            out.append(
                f"the walk ends at {T.pose_list(end)} without the {furn.id} "
                f"within {T.GOAL_RANGE_M} m and {T.GOAL_CONE_DEG} deg"
            )
    return out


def _in_room(world: World, pose, room: str) -> bool:
    r = world.room_at(pose.x_m, pose.y_m)
    return r is not None and r.id == room


def structure_problems(record: dict[str, Any], world: World) -> list[str]:
    """The instruction's structure and the landmark condition, read off the gold."""
    g = record["gold"]
    types = [c["type"] for c in preorder(g["chunks"])]
    out = []
    if "OBTP" not in types:
        out.append("no object phrase")
    if record["instruction"] == "where" and not {"ORMTP", "ORMRP"} <= set(types):
        out.append("a where description without [Room] and its reference")
    lm = record["landmark"]
    text = record["text"]
    n_fur = types.count("FURTP")
    if lm == "none":
        named = [
            n for f in world.furniture for n in (*f.names, f.category) if contains_name(text, n)
        ]
        if n_fur or "FURRP" in types or named:
            out.append(f"a no-landmark description names furniture: {named}")
    elif lm == "goal" and (n_fur != 1 or "FURRP" in types):
        out.append("a goal-landmark description names exactly the target's table")
    elif lm == "path" and (n_fur != 1 or "FURRP" not in types):
        out.append("a path-landmark description names the table and another item")
    return out


def record_problems(record: dict[str, Any], world: World, grid) -> list[str]:
    g = record["gold"]
    out = []
    if record["scenario"] is not None:
        s = world.scenario(record["scenario"])
        f = world.furniture_by_id(g["furniture"])
        if (s.target.on, s.target.object, f.room) != (g["furniture"], g["object"], g["room"]):
            out.append(f"gold {g['furniture']}/{g['object']}/{g['room']} is not the scenario's")
        s0, e0 = g["object_span"]
        phrase = record["text"][s0:e0].lower()
        if not any(phrase.endswith(" " + n.lower()) for n in (s.target.object, *s.target.names)):
            out.append(f"object span {phrase!r} is not a phrase naming the object")
    out += span_problems(record["text"], g["chunks"], "text")
    out += span_problems(record["withheld"], g["withheld_chunks"], "withheld")
    same = [(c["type"], len(c["children"])) for c in preorder(g["chunks"])]
    if same != [(c["type"], len(c["children"])) for c in preorder(g["withheld_chunks"])]:
        out.append("the withheld tree differs from the text's tree")
    out += withheld_problems(record, world)
    out += meaning_problems(record, world)
    out += route_problems(record, world, grid)
    out += structure_problems(record, world)
    return out
