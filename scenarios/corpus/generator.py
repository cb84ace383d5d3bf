"""Building one description: how (a route) and where (static), from the templates.

A how description is [Move] + [Direction] + [Move] + [Direction] + [Goal] (``routes``); a
where description is [Target] + [In] + [Room] + [Room Reference], judged from the entry
pose of the room (through the door of the shortest way there), or from the start pose when
the robot starts in the room ("the mug is in the kitchen where you are"). Each scenario's
phrasing comes from ``spec.scenario_spec``: written by hand for the templates' home, derived
from the world file for any other. Every choice among phrasings is a deterministic hash of
the slot and the conditions it depends on.
"""

from __future__ import annotations

import fnmatch
import hashlib
from typing import Any

from scenarios.corpus import gold as G
from scenarios.corpus import truth as T
from scenarios.corpus.assembly import (
    OBJ,
    Part,
    TemplateError,
    phrase_and_tail,
    split_pattern,
    under_furtp,
)
from scenarios.corpus.routes import OUTSIDE_MOVES, RouteMaker, inside_options
from scenarios.corpus.spec import ScenarioSpec, path_options, region_options, scenario_spec
from scenarios.corpus.where import where_parts
from shared.schema import Pose
from shared.world import Furniture, World

AGES = ("older", "younger")
ADDRESSEES = ("robot", "human")
VIEWER_REGION = {"front": "ahead", "left": "left_side", "right": "right_side"}


class Generator:
    def __init__(self, world: World, templates: dict[str, Any]) -> None:
        self.w = world
        self.t = templates
        self.seed = str(templates["seed"])
        self.grid = T.corpus_grid(world)
        self.own_home = world.name == templates.get("home")
        self.pins = list(templates.get("pinned_first_choice", [])) if self.own_home else []
        self.fig1 = templates.get("figure_1", {}) if self.own_home else {}
        self.specs: dict[str, ScenarioSpec] = {}

    # deterministic choice: a hash of the slot key (and never of unrelated conditions)
    def _index(self, pool: list[Any], key: tuple[str, ...], rid: str) -> int:
        if not pool:
            raise TemplateError(f"empty pool for {key}")
        if any(fnmatch.fnmatchcase(rid, pat) for pat in self.pins) or rid == self.fig1.get("id"):
            return 0
        h = hashlib.sha256("|".join((self.seed, *key)).encode()).digest()
        return int.from_bytes(h[:8], "big") % len(pool)

    def pick(self, pool: list[Any], *key: str, rid: str = "") -> Any:
        return pool[self._index(pool, key, rid)]

    def choices(self, pool: list[Any], sid: str, *key: str, rid: str = "") -> list[Any]:
        """The slot's choice first, then the rest of the pool in order (only the choice for
        a scenario written by hand: its templates must be true as written)."""
        i = self._index(pool, (sid, *key), rid)
        if self.spec(sid).hand:
            return [pool[i]]
        return pool[i:] + pool[:i]

    # --- scenario facts -------------------------------------------------------------------
    def spec(self, sid: str) -> ScenarioSpec:
        if sid not in self.specs:
            self.specs[sid] = scenario_spec(self.w, self.t, sid, self.own_home)
        return self.specs[sid]

    def facts(self, sid: str) -> tuple[dict[str, Any], Furniture, str]:
        furn = self.w.furniture_by_id(self.w.scenario(sid).target.on)
        return self.spec(sid).data, furn, furn.room

    def room_name(self, room_id: str) -> str:
        return self.w.room(room_id).names[0]

    # --- records ---------------------------------------------------------------------------
    def record(
        self,
        sid: str,
        ins: str,
        lm: str,
        age: str,
        ad: str,
        path_override: dict[str, Any] | None = None,
    ) -> dict[str, Any]:
        rid = f"{sid}-{ins}-{lm}-{age}-{ad}" + ("-alt" if path_override else "")
        sc, _, _ = self.facts(sid)
        spec = None
        if lm == "path" and (path_override or sc.get("path")):
            spec = path_override or sc["path"][ins][AGES.index(age) * 2 + ADDRESSEES.index(ad)]
        route_end: Pose | None = None
        if ins == "how":
            parts, route_end = self.how(rid, sid, lm, age, ad, spec)
        else:
            parts = where_parts(self, rid, sid, lm, age, ad, spec)
        obj_phrase = self.pick(sc["object"][ad], sid, "object", ad, rid=rid)
        conditions = G.conditions(rid, sid, ins, lm, age, ad)
        return G.make_record(
            self.w, conditions, parts, obj_phrase, route_end, rid != self.fig1.get("id")
        )

    # --- how: [Move] + [Direction] + [Move] + [Direction] + [Goal] ----------------------------
    def how(
        self, rid: str, sid: str, lm: str, age: str, ad: str, spec: dict[str, Any] | None
    ) -> tuple[list[Part], Pose]:
        """The parts of a how description and the pose its route ends at."""
        sc, furn, room = self.facts(sid)
        maker = RouteMaker(self, rid, sid, age, ad)
        problem = TemplateError(f"{rid}: no route")
        for inside in inside_options(self, sc, rid, sid, ad):
            try:
                moves, phrases = maker.build(inside)
                end = self.walk_moves(rid, [s for p in phrases for s in p.split("|")], room)
                if self.w.room_at(end.x_m, end.y_m).id != room or not T.goal_in_view(end, furn):
                    raise TemplateError(
                        f"{rid}: the route ends at {T.pose_list(end)} without the {furn.id} ahead"
                    )
                goal = self.goal_parts(rid, sid, lm, ad, spec, end)
                break
            except TemplateError as exc:
                problem = exc
                if self.spec(sid).hand:
                    raise
        else:
            raise problem
        move_parts: list[list[Part]] = []
        for (kind, _, _), phrase in zip(moves, phrases, strict=True):
            ctype = "ORMRP" if kind in OUTSIDE_MOVES else "IRMRP"
            segs = phrase.split("|")
            ps = [Part(segs[0], ctype, meaning={"kind": "move"})]
            if len(segs) == 2:  # "take a right|into the living room": the room stays apart
                ps += [Part(" "), Part(segs[1], "ORMTP", meaning={"kind": "move", "room": room})]
            move_parts.append(ps)
        n = len(moves)
        pool = self.t["how_patterns"].get(n) or self.t["how_patterns"]["any"]
        pattern = self.pick(pool, sid, "how_pattern", ad, str(n), rid=rid)
        parts: list[Part] = []
        for lit, name in split_pattern(self._expand(pattern, n)):
            if lit:
                parts.append(Part(lit))
            if name == "goal":
                parts.extend(goal)
            elif name:
                parts.extend(move_parts[int(name)])
        return parts, end

    @staticmethod
    def _expand(pattern: str, n: int) -> str:
        """A pattern for any number of moves: '{moves}' becomes '{0}, {1}, ... then {n-1}'."""
        if "{moves}" not in pattern:
            return pattern
        if n == 1:
            return pattern.replace("{moves}", "{0}")
        body = ", ".join(f"{{{i}}}" for i in range(n - 1)) + f", then {{{n - 1}}}"
        return pattern.replace("{moves}", body)

    def goal_parts(
        self, rid: str, sid: str, lm: str, ad: str, spec: dict[str, Any] | None, end: Pose
    ) -> list[Part]:
        sc, furn, room = self.facts(sid)
        base = self.pick(self.t["how_goal"][ad], sid, "how_goal", ad, rid=rid)
        parts = [Part(base.replace("{obj}", OBJ), "OBTP", key="obtp", meaning={"kind": "object"})]
        view = None
        if ad == "human":
            options = [
                v
                for v in sc["how_view"]
                if T.viewer_holds(self.t["regions"][VIEWER_REGION[v]]["relation"], furn, end)
            ]
            if not options:
                raise TemplateError(f"{rid}: no viewer phrase of {sc['how_view']} is true")
            v = self.pick(options, sid, "how_view", ad, rid=rid)
            view = self.region_part(rid, sid, VIEWER_REGION[v], ad, furn, room, end, "how")
        if lm == "none":
            if view:
                parts += [Part(" "), *view]
            return parts
        parts += [Part(" "), self.furtp(rid, sid, "how", ad, "on the ")]
        if lm == "path":
            parts += [Part(" "), self.furrp(rid, sid, "how", ad, spec, end)]
        if view:
            parts += [Part(", " if lm == "path" else " "), *under_furtp(view)]
        return parts

    # --- chunks with meanings ------------------------------------------------------------------
    def furtp(self, rid: str, sid: str, ins: str, ad: str, prefix: str) -> Part:
        sc, furn, _ = self.facts(sid)
        name = self.pick(sc["furniture"][ad], sid, "furniture", ins, ad, rid=rid)
        if name not in furn.names:
            raise TemplateError(f"{sid}: {name!r} is not a name of the {furn.id}")
        return Part(
            prefix + name,
            "FURTP",
            key="furtp",
            meaning={"kind": "support", "figure": furn.id, "name": name},
        )

    def furrp(
        self, rid: str, sid: str, ins: str, ad: str, spec: dict[str, Any] | None, view: Pose
    ) -> Part:
        sc, furn, _ = self.facts(sid)
        if spec is None:  # derived: a relation to another item that holds from this view
            options = path_options(self.w, self.t, furn, view)
            if not options:
                raise TemplateError(f"{rid}: no relation to another item is true here")
            spec = self.pick(options, sid, "path", ins, ad, rid=rid)
        rel, gid = spec["relation"], spec["ground"]
        ground = self.w.furniture_by_id(gid)
        gname = self.pick(sc["grounds"][gid], sid, "ground", gid, ins, ad, rid=rid)
        if gname not in (*ground.names, ground.category):
            raise TemplateError(f"{sid}: {gname!r} is not a name of the {gid}")
        wording = self.pick(self.t["relations"][rel], sid, "relation", rel, ins, ad, rid=rid)
        meaning = G.furniture_meaning(
            rid, furn, rel, ground, gname, spec.get("frame", "intrinsic"), view
        )
        return Part(wording.format(g=gname), "FURRP", parent="furtp", meaning=meaning)

    def regions_for(self, rid: str, sid: str, ad: str, view: Pose) -> list[str]:
        sc, furn, room = self.facts(sid)
        if sc.get("where_regions") is not None:
            return self.pick(sc["where_regions"][ad], sid, "where_regions", ad, rid=rid)
        options = region_options(self.w, self.t, furn, view, ad)
        if not options:
            raise TemplateError(f"{rid}: no room reference is true for the {furn.id}")
        return self.pick(options, sid, "where_regions", ad, rid=rid)

    def walk_moves(self, rid: str, texts: list[str], room: str | None = None) -> Pose:
        """Walk the moves of a how description; the final pose (raises if not passable)."""
        steps = [s for t in texts for s in T.steps_of(t)]
        walk = T.walk(steps, self.w, self.grid, goal_room=room)
        if not walk.ok:
            raise TemplateError(f"{rid}: the route is not passable: {walk.reason}")
        return walk.final

    def region_part(
        self,
        rid: str,
        sid: str,
        region: str,
        ad: str,
        furn: Furniture,
        room: str,
        view: Pose,
        ins: str,
    ) -> list[Part]:
        spec = self.t["regions"][region]
        pool = spec[ad] if spec["kind"] == "viewer" else spec["phrases"]
        text, trailing = phrase_and_tail(self.pick(pool, sid, "region", region, ins, ad, rid=rid))
        if spec["kind"] == "viewer":
            meaning = G.viewer_meaning(rid, furn, spec["relation"], view)
        else:
            meaning = G.region_meaning(rid, self.w, furn, spec["region"], room, view, text)
        parts = [Part(text, "IRMRP", meaning=meaning)]
        if trailing:
            parts.append(Part(trailing))
        return parts
