"""The gold of a record: chunk trees, meanings checked true, frames and referents.

Every statement is checked in the world before it is written (``truth``): relations in the
frame the speaker meant, viewer relations and room regions from the pose the description
takes. ``frame_ambiguous`` is computed: a projective furniture relation that holds in the
meant frame and not in the other. ``frame`` is the meant frame of the record's projective
relation, and "intrinsic" (the model's default) when it states none. ``referents`` lists
every item the whole description fits (``truth.referents``), and for a frame-ambiguous
record ``other_frame_referents`` those it fits read in the other frame.
"""

from __future__ import annotations

import math
from typing import Any

from scenarios.corpus import truth as T
from scenarios.corpus.assembly import TARGET, Part, TemplateError, assemble
from shared.schema import Pose
from shared.world import Furniture, World


def compass(yaw: float) -> str:
    names = {0: "east", 1: "north", 2: "west", -2: "west", -1: "south"}
    return names[round(yaw / (math.pi / 2))]


def furniture_meaning(
    rid: str, furn: Furniture, rel: str, ground: Furniture, gname: str, frame: str, view: Pose
) -> dict[str, Any]:
    """The truth of "<furn> <rel> the <ground>" in both frames; it must hold in ``frame``."""
    readings = T.furniture_readings(rel, furn, ground, view)
    if not readings[frame]:
        raise TemplateError(
            f"{rid}: '{rel} the {ground.id}' is false in the {frame} frame seen from "
            f"{T.pose_list(view)}"
        )
    return {
        "kind": "furniture",
        "figure": furn.id,
        "relation": rel,
        "ground": ground.id,
        "ground_name": gname,
        "frame": frame if rel in T.PROJECTIVE else "any",
        "viewpoint": T.pose_list(view),
        "readings": readings,
    }


def viewer_meaning(rid: str, furn: Furniture, rel: str, view: Pose) -> dict[str, Any]:
    if not T.viewer_holds(rel, furn, view):
        raise TemplateError(
            f"{rid}: the {furn.id} is not {rel} of the viewer at {T.pose_list(view)}"
        )
    return {"kind": "viewer", "figure": furn.id, "relation": rel, "viewpoint": T.pose_list(view)}


def region_meaning(
    rid: str, world: World, furn: Furniture, region: str, room: str, view: Pose, text: str
) -> dict[str, Any]:
    if not T.region_holds(region, furn, world.room(room), view):
        raise TemplateError(
            f"{rid}: {text!r} ({region}) is false for the {furn.id} seen from {T.pose_list(view)}"
        )
    return {
        "kind": "region",
        "figure": furn.id,
        "region": region,
        "room": room,
        "viewpoint": T.pose_list(view),
    }


def frames(
    world: World, meanings: list[dict[str, Any]], furn: Furniture
) -> tuple[bool, str, list[str]]:
    """(frame-ambiguous, the frame meant, notes of where the other reading points)."""
    ambiguous, frame, notes = False, "intrinsic", []
    for m in meanings:
        if m.get("kind") != "furniture" or m["relation"] not in T.PROJECTIVE:
            continue
        frame = m["frame"]
        r = m["readings"]
        if r["intrinsic"] == r["relative"]:
            continue
        ambiguous = True
        other = "relative" if frame == "intrinsic" else "intrinsic"
        ground = world.furniture_by_id(m["ground"])
        v = T.pose_from(m["viewpoint"])
        elsewhere = [
            f.id
            for f in world.furniture
            if f.room == furn.room
            and f.table_like
            and f.id not in (furn.id, ground.id)
            and T.furniture_readings(m["relation"], f, ground, v)[other]
        ]
        notes.append(
            f"'{m['phrase']}' is meant in the {frame} frame (viewer at ({v.x_m:.2f}, "
            f"{v.y_m:.2f}) facing {compass(v.yaw_rad)}); in the {other} frame it is false for "
            f"the {furn.id} and points to "
            f"{', '.join('the ' + e for e in elsewhere) if elsewhere else 'no table'}."
        )
    return ambiguous, frame, notes


def make_record(
    world: World,
    conditions: dict[str, Any],
    parts: list[Part],
    obj_phrase: str,
    route_end: Pose | None,
    sentence_case: bool = True,
) -> dict[str, Any]:
    """Assemble the text twice (object named, object withheld) and write the gold.

    ``conditions``: ``id``, ``scenario`` (None: a description already withheld),
    ``instruction``, ``landmark``, ``age``, ``addressee``.
    """
    c = conditions
    rid, sid = c["id"], c["scenario"]
    text, chunks, meanings, span = assemble(parts, obj_phrase, sentence_case)
    head = {"id": rid, "scenario": sid}
    tail = {k: c[k] for k in ("instruction", "landmark", "age", "addressee")}
    if sid is None:  # already withheld: no object, room or furniture to know
        gold: dict[str, Any] = {
            "chunks": chunks,
            "withheld_chunks": chunks,
            "room": None,
            "furniture": None,
            "object": None,
            "frame_ambiguous": False,
            "frame": "intrinsic",
            "meaning": meanings,
        }
        if route_end is not None:
            gold["route_end"] = T.pose_list(route_end)
        return {**head, "text": text, "withheld": text, **tail, "gold": gold}
    target = world.scenario(sid).target
    furn = world.furniture_by_id(target.on)
    room = furn.room
    wtext, wchunks, _, _ = assemble(parts, TARGET, sentence_case)
    ambiguous, frame, notes = frames(world, meanings, furn)
    fits = T.referents(meanings, world, room)
    if furn.id not in fits:
        named = any(m.get("kind") == "support" for m in meanings)
        why = (
            ""
            if named or furn.table_like
            else f" (no support named, and the {furn.category} is no table)"
        )
        raise TemplateError(f"{rid}: the description does not fit its own {furn.id}{why}")
    gold = {
        "chunks": chunks,
        "withheld_chunks": wchunks,
        "room": room,
        "furniture": furn.id,
        "object": target.object,
        "frame_ambiguous": ambiguous,
        "frame": frame,
        "referents": fits,
        "object_span": list(span),
        "meaning": meanings,
    }
    if ambiguous:
        other = "relative" if frame == "intrinsic" else "intrinsic"
        gold["other_frame_referents"] = T.referents(meanings, world, room, other)
    if route_end is not None:
        gold["route_end"] = T.pose_list(route_end)
    if notes:
        gold["note"] = " ".join(notes)
    return {**head, "text": text, "withheld": wtext, **tail, "gold": gold}


def conditions(
    rid: str, sid: str | None, ins: str, lm: str, age: str | None = None, ad: str | None = None
) -> dict[str, Any]:
    """The conditions a record was assembled under (its id and the paper's factors)."""
    return {
        "id": rid,
        "scenario": sid,
        "instruction": ins,
        "landmark": lm,
        "age": age,
        "addressee": ad,
    }
