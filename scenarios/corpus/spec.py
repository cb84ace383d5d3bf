"""What is said about each scenario: written by hand for the templates' home, else derived.

``templates.yaml`` holds hand-written phrasing for the scenarios of one home (``home``):
object phrases, names of the target furniture, the in-room moves, the room references and
the path relations, chosen by a person and checked true. For any other home the same slots
are filled from the world file: the object's names, the furniture's names (the generic
support word is the item's own kind, "counter" or "nightstand", when it is one of its
names), every other item of the room as a ground, and the room references, relations and
in-room moves the truth conditions make true from the pose the description takes.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from scenarios.corpus import truth as T
from scenarios.corpus.assembly import TemplateError
from shared.schema import Pose
from shared.world import Furniture, World


@dataclass(frozen=True, kw_only=True)
class ScenarioSpec:
    """The slots of one scenario (``data``, the templates' schema) and whether a person
    wrote them (then each must be true as written: nothing falls back)."""

    data: dict[str, Any]
    hand: bool


def generic_name(furn: Furniture) -> str:
    """The word for the item without its particulars: its kind when that is one of its
    names ("table", "counter"), else its first name."""
    return furn.category if furn.category in furn.names else furn.names[0]


def scenario_spec(
    world: World, templates: dict[str, Any], sid: str, own_home: bool
) -> ScenarioSpec:
    hand = templates.get("scenarios", {}) if own_home else {}
    if sid in hand:
        return ScenarioSpec(data=hand[sid], hand=True)
    target = world.scenario(sid).target
    furn = world.furniture_by_id(target.on)
    if not furn.names:
        raise TemplateError(f"{sid}: the {furn.id} has no name")
    obj = target.object
    data = {
        "object": {"robot": [f"the {obj}"], "human": [f"the {obj}", f"my {obj}"]},
        "furniture": {"robot": [generic_name(furn)], "human": list(furn.names)},
        "inside": None,
        "how_view": ["front", "left", "right"],
        "where_regions": None,
        "grounds": {
            g.id: list(g.names)
            for g in world.furniture
            if g.room == furn.room and g.id != furn.id and g.names
        },
        "path": None,
        "alt": [],
    }
    return ScenarioSpec(data=data, hand=False)


def true_regions(world: World, templates: dict[str, Any], furn: Furniture, view: Pose) -> list[str]:
    """The room references of the templates (in their order) true for ``furn`` from ``view``."""
    room = world.room(furn.room)
    out = []
    for key, r in templates["regions"].items():
        if r["kind"] == "viewer":
            ok = T.viewer_holds(r["relation"], furn, view)
        else:
            ok = T.region_holds(r["region"], furn, room, view)
        if ok:
            out.append(key)
    return out


def region_options(
    world: World, templates: dict[str, Any], furn: Furniture, view: Pose, ad: str
) -> list[list[str]]:
    """Room-reference lists to choose from: one reference for the robot; for a person a
    region and a viewer relation when both kinds hold, else one reference."""
    keys = true_regions(world, templates, furn, view)
    if ad == "robot":
        return [[k] for k in keys]
    kinds = templates["regions"]
    places = [k for k in keys if kinds[k]["kind"] == "region"]
    viewers = [k for k in keys if kinds[k]["kind"] == "viewer"]
    pairs = [[p, v] for p in places for v in viewers]
    return pairs or [[k] for k in keys]


def path_options(
    world: World, templates: dict[str, Any], furn: Furniture, view: Pose
) -> list[dict[str, Any]]:
    """Relations of ``furn`` to another item of its room that hold from ``view``: a
    projective one in its intrinsic frame when that holds, else in the relative frame."""
    foot_kinds = set(templates.get("foot_of_kinds", []))
    out: list[dict[str, Any]] = []
    for ground in world.furniture:
        if ground.room != furn.room or ground.id == furn.id or not ground.names:
            continue
        for rel in templates["relations"]:
            if rel == "foot_of" and ground.category not in foot_kinds:
                continue
            readings = T.furniture_readings(rel, furn, ground, view)
            if rel in T.PROJECTIVE:
                frame = next((f for f in T.FRAMES if readings[f]), None)
                if frame:
                    out.append({"relation": rel, "ground": ground.id, "frame": frame})
            elif readings["intrinsic"]:
                out.append({"relation": rel, "ground": ground.id})
    return out
