"""The paper's template corpus (sections II.A and IV): ``python -m scenarios.corpus.generate``.

One description per scenario x instruction (how/where) x landmark (none/goal/path) x age
(older/younger) x addressee (robot/human), plus a few second path descriptions (``-alt``),
assembled from the phrasings in ``templates.yaml``; identical texts are kept once (as the
paper did: "some repetition across categories"), the dropped ids listed in ``duplicates``.

The gold is written from the parts assembled, never by running the chunker. It follows the
chunker's conventions (``services/parser/chunker.py``): a copula and the preposition right
after it belong to the object phrase ("the fork is in"); a motion clause's verb, direction
and path words form one chunk ("take a right through the door"), a room it names stays a
chunk of its own ("take a right" + "into the living room"); moves up to the turn into the
room are ORMRP, later ones IRMRP; a direction right after the room is ORMRP under the
ORMTP; static IRMRP and FURRP nest under the FURTP; motion chunks are top level.
A verb without a direction joins the phrase it governs ("you'll find the fork", "go into the
living room", "look on the little table"). Connectives ("and", "then"), perspective clauses
("When you walk in") and punctuation are outside chunks.

Every description is checked true in the world before it is written (``truth.py``):
relations in the frame the speaker meant, room regions, and the walk of every how route.
``frame_ambiguous`` is computed: a projective furniture relation that holds in the meant
frame and not in the other. ``frame`` is the meant frame of the record's projective
relation, and "intrinsic" (the model's default) when it states none. ``referents`` lists
every item the whole description fits (``truth.referents``), and for a frame-ambiguous
record ``other_frame_referents`` those it fits read in the other frame.
"""

from __future__ import annotations

import argparse
import fnmatch
import hashlib
import math
import re
import sys
from collections import Counter
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from scenarios.corpus import truth as T
from scenarios.corpus.records import CORPUS, PAPER, chunk, write_jsonl
from shared.world import Furniture, World, load_world

TEMPLATES = Path(__file__).resolve().parent / "templates.yaml"
INSTRUCTIONS = ("how", "where")
LANDMARKS = ("none", "goal", "path")
AGES = ("older", "younger")
ADDRESSEES = ("robot", "human")
OUTSIDE_MOVES = ("hall", "turn_enter", "turn_hall", "turn_into")
INSIDE_MOVES = ("forward", "halfway", "few_steps", "turn")
# a single-word preposition after the copula joins the object phrase ("the fork is in")
ABSORBED_PREPOSITIONS = {"in", "on", "at", "to", "by", "against", "along"}
OBJ = "{obj}"
TARGET = "the target"


class TemplateError(ValueError):
    pass


# --- assembling parts into text and gold --------------------------------------------------


@dataclass
class Part:
    """A piece of a description: a chunk (``type`` set) or connective text."""

    text: str
    type: str = ""
    key: str = ""
    parent: str = ""
    meaning: dict[str, Any] | None = None


def _phrase(s: str) -> tuple[str, str]:
    """'on your right[ as you walk in]' -> ('on your right', ' as you walk in')."""
    m = re.fullmatch(r"(.*?)(?:\[(.*)\])?", s)
    assert m is not None
    return m.group(1), m.group(2) or ""


_SENTENCE = re.compile(r"(^|[.!?]\s+)([a-z])")


def assemble(
    parts: list[Part], obj: str, sentence_case: bool = True
) -> tuple[str, list[dict[str, Any]], list[dict[str, Any]], tuple[int, int]]:
    """Text, chunk tree, meanings (pre-order) and the object phrase's span."""
    pieces: list[str] = []
    spans: list[tuple[int, int]] = []
    pos = 0
    obj_span = (-1, -1)
    for p in parts:
        text = p.text
        if OBJ in text:
            k = text.index(OBJ)
            text = text.replace(OBJ, obj)
            obj_span = (pos + k, pos + k + len(obj))
        pieces.append(text)
        spans.append((pos, pos + len(text)))
        pos += len(text)
    full = "".join(pieces)
    if sentence_case:
        full = _SENTENCE.sub(lambda m: m.group(1) + m.group(2).upper(), full)
    nodes: dict[str, dict[str, Any]] = {}
    top: list[dict[str, Any]] = []
    order: list[tuple[dict[str, Any], Part]] = []
    for p, (s, e) in zip(parts, spans, strict=True):
        if not p.type:
            continue
        c = chunk(p.type, full[s:e], s, e)
        if p.key:
            nodes[p.key] = c
        (nodes[p.parent]["children"] if p.parent else top).append(c)
        order.append((c, p))
    # meanings in the pre-order of the tree
    meanings = []
    by_id = {id(c): p for c, p in order}

    def walk(cs: list[dict[str, Any]]) -> None:
        for c in cs:
            p = by_id[id(c)]
            meanings.append({"type": c["type"], "phrase": c["text"], **(p.meaning or {})})
            walk(c["children"])

    walk(top)
    return full, top, meanings, obj_span


# --- the generator --------------------------------------------------------------------------


def _compass(yaw: float) -> str:
    names = {0: "east", 1: "north", 2: "west", -2: "west", -1: "south"}
    return names[round(yaw / (math.pi / 2))]


class Generator:
    def __init__(self, world: World, templates: dict[str, Any]) -> None:
        self.w = world
        self.t = templates
        self.seed = str(templates["seed"])
        self.grid = T.world_grid(world)
        self.pins = list(templates.get("pinned_first_choice", []))
        self.fig1 = templates.get("figure_1", {})

    # deterministic choice: a hash of the slot key (and never of unrelated conditions)
    def pick(self, pool: list[Any], *key: str, rid: str = "") -> Any:
        if not pool:
            raise TemplateError(f"empty pool for {key}")
        if any(fnmatch.fnmatchcase(rid, pat) for pat in self.pins) or rid == self.fig1.get("id"):
            return pool[0]
        h = hashlib.sha256("|".join((self.seed, *key)).encode()).digest()
        return pool[int.from_bytes(h[:8], "big") % len(pool)]

    # --- scenario facts -------------------------------------------------------------------
    def facts(self, sid: str) -> tuple[dict[str, Any], Furniture, str]:
        sc = self.t["scenarios"][sid]
        furn = self.w.furniture_by_id(self.w.scenario(sid).target.on)
        return sc, furn, furn.room

    def room_name(self, room_id: str) -> str:
        return self.w.room(room_id).names[0]

    # --- records ---------------------------------------------------------------------------
    def records(self) -> list[dict[str, Any]]:
        out: list[dict[str, Any]] = []
        for s in self.w.scenarios:
            sc = self.t["scenarios"][s.id]
            for ins in INSTRUCTIONS:
                for lm in LANDMARKS:
                    for age in AGES:
                        for ad in ADDRESSEES:
                            out.append(self.record(s.id, ins, lm, age, ad))
            for alt in sc.get("alt", []):
                out.append(
                    self.record(
                        s.id,
                        alt["instruction"],
                        "path",
                        alt["age"],
                        alt["addressee"],
                        path_override=alt["path"],
                    )
                )
        return out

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
        sc, furn, room = self.facts(sid)
        if lm == "path":
            spec = path_override or sc["path"][ins][AGES.index(age) * 2 + ADDRESSEES.index(ad)]
        else:
            spec = None
        route_end: T.Pose | None = None
        if ins == "how":
            parts, route_end = self.how(rid, sid, lm, age, ad, spec)
        else:
            parts = self.where(rid, sid, lm, age, ad, spec)
        obj_phrase = self.pick(sc["object"][ad], sid, "object", ad, rid=rid)
        return self.make_record(
            rid,
            sid,
            ins,
            lm,
            age,
            ad,
            parts,
            obj_phrase,
            route_end,
            sentence_case=rid != self.fig1.get("id"),
        )

    def make_record(
        self,
        rid: str,
        sid: str | None,
        ins: str,
        lm: str,
        age: str | None,
        ad: str | None,
        parts: list[Part],
        obj_phrase: str,
        route_end: T.Pose | None,
        sentence_case: bool = True,
    ) -> dict[str, Any]:
        """Assemble the text twice (object named, object withheld) and write the gold."""
        text, chunks, meanings, span = assemble(parts, obj_phrase, sentence_case)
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
                gold["route_end"] = route_end.as_list()
            return {
                "id": rid,
                "scenario": None,
                "text": text,
                "withheld": text,
                "instruction": ins,
                "landmark": lm,
                "age": age,
                "addressee": ad,
                "gold": gold,
            }
        _, furn, room = self.facts(sid)
        wtext, wchunks, _, _ = assemble(parts, TARGET, sentence_case)
        ambiguous, frame, notes = self.frames(meanings, furn)
        fits = T.referents(meanings, self.w, room)
        if furn.id not in fits:
            raise TemplateError(f"{rid}: the description does not fit its own {furn.id}")
        gold = {
            "chunks": chunks,
            "withheld_chunks": wchunks,
            "room": room,
            "furniture": furn.id,
            "object": self.w.scenario(sid).target.object,
            "frame_ambiguous": ambiguous,
            "frame": frame,
            "referents": fits,
            "object_span": list(span),
            "meaning": meanings,
        }
        if ambiguous:
            other = "relative" if frame == "intrinsic" else "intrinsic"
            gold["other_frame_referents"] = T.referents(meanings, self.w, room, other)
        if route_end is not None:
            gold["route_end"] = route_end.as_list()
        if notes:
            gold["note"] = " ".join(notes)
        return {
            "id": rid,
            "scenario": sid,
            "text": text,
            "withheld": wtext,
            "instruction": ins,
            "landmark": lm,
            "age": age,
            "addressee": ad,
            "gold": gold,
        }

    # --- how: [Move] + [Direction] + [Move] + [Direction] + [Goal] ----------------------------
    def route(self, rid: str, sid: str, age: str, ad: str) -> list[tuple[str, str, int]]:
        sc, _, room = self.facts(sid)
        side = T.room_side(self.w, room)
        inside = self.pick(sc["inside"], sid, "inside", ad, rid=rid)
        moves: list[tuple[str, str, int]] = []
        if age == "older":
            moves = (
                [("turn_enter", side, 0)]
                if ad == "robot"
                else [("hall", "", 0), ("turn_enter", side, 0)]
            )
        else:
            walks_in = inside[0] == "forward"  # "take a right. Go forward" walks through
            moves = [("hall", "", 0), ("turn_hall" if walks_in else "turn_into", side, 0)]
        for j, item in enumerate(inside):
            kind, _, turn_side = item.partition(" ")
            if kind not in INSIDE_MOVES:
                raise TemplateError(f"{sid}: unknown inside move {item!r}")
            moves.append((kind, turn_side, j + 1))
        return moves

    def move_phrase(self, rid: str, sid: str, kind: str, age: str, ad: str, index: int) -> str:
        pool = self.t["moves"][kind]
        if kind in OUTSIDE_MOVES:
            return self.pick(pool[age][ad], sid, "move", kind, age, ad, rid=rid)
        return self.pick(pool[ad], sid, "move", kind, str(index), ad, rid=rid)

    def how(
        self, rid: str, sid: str, lm: str, age: str, ad: str, spec: dict[str, Any] | None
    ) -> tuple[list[Part], T.Pose]:
        """The parts of a how description and the pose its route ends at."""
        sc, furn, room = self.facts(sid)
        moves = self.route(rid, sid, age, ad)
        move_parts: list[list[Part]] = []
        texts: list[str] = []
        for kind, side, index in moves:
            phrase = self.move_phrase(rid, sid, kind, age, ad, index)
            phrase = phrase.format(side=side, room=self.room_name(room))
            ctype = "ORMRP" if kind in OUTSIDE_MOVES else "IRMRP"
            segs = phrase.split("|")
            ps = [Part(segs[0], ctype, meaning={"kind": "move"})]
            texts.append(segs[0])
            if len(segs) == 2:  # "take a right|into the living room": the room stays apart
                ps += [Part(" "), Part(segs[1], "ORMTP", meaning={"kind": "move", "room": room})]
                texts.append(segs[1])
            move_parts.append(ps)
        end = self.walk_moves(rid, texts)
        if self.w.room_at(end.x, end.y).id != room or not T.goal_in_view(end, furn):
            raise TemplateError(f"{rid}: the route ends at {end} without the {furn.id} ahead")
        goal = self.goal_parts(rid, sid, lm, ad, spec, end)
        pattern = self.pick(
            self.t["how_patterns"][len(moves)], sid, "how_pattern", ad, str(len(moves)), rid=rid
        )
        parts: list[Part] = []
        for lit, name in _split_pattern(pattern):
            if lit:
                parts.append(Part(lit))
            if name == "goal":
                parts.extend(goal)
            elif name:
                parts.extend(move_parts[int(name)])
        return parts, end

    def goal_parts(
        self, rid: str, sid: str, lm: str, ad: str, spec: dict[str, Any] | None, end: T.Pose
    ) -> list[Part]:
        sc, furn, room = self.facts(sid)
        base = self.pick(self.t["how_goal"][ad], sid, "how_goal", ad, rid=rid)
        parts = [Part(base.replace("{obj}", OBJ), "OBTP", key="obtp", meaning={"kind": "object"})]
        view = None
        if ad == "human":
            options = [
                v
                for v in sc["how_view"]
                if T.viewer_holds(self.t["regions"][_viewer_region(v)]["relation"], furn, end)
            ]
            if not options:
                raise TemplateError(f"{rid}: no viewer phrase of {sc['how_view']} is true")
            v = self.pick(options, sid, "how_view", ad, rid=rid)
            view = self.region_part(rid, sid, _viewer_region(v), ad, furn, room, end, "how")
        if lm == "none":
            if view:
                parts += [Part(" "), *view]
            return parts
        parts += [Part(" "), self.furtp(rid, sid, "how", ad, "on the ")]
        if lm == "path":
            parts += [Part(" "), self.furrp(rid, sid, "how", ad, spec, end)]
        if view:
            for p in view:
                if p.type:
                    p.parent = "furtp"
            parts += [Part(", " if lm == "path" else " "), *view]
        return parts

    # --- where: [Target] + [In] + [Room] + [Room Reference] ----------------------------------
    def where(
        self, rid: str, sid: str, lm: str, age: str, ad: str, spec: dict[str, Any] | None
    ) -> list[Part]:
        """The parts of a where description, judged from the room's entry pose."""
        sc, furn, room = self.facts(sid)
        view = T.entry_pose(self.w, room)
        side = T.room_side(self.w, room)
        rname = self.room_name(room)
        pattern = self.pick(
            self.t["where_patterns"][age][ad], sid, "where_pattern", age, ad, rid=rid
        )
        if rid == self.fig1.get("id"):
            pattern = "figure1"
        side_text = self.pick(
            self.t["room_side"][age][ad], sid, "room_side", age, ad, rid=rid
        ).format(side=side)
        side_part = Part(
            side_text,
            "ORMRP",
            parent="ormtp",
            meaning={"kind": "room_side", "room": room, "side": side},
        )
        regions = self.pick(sc["where_regions"][ad], sid, "where_regions", ad, rid=rid)
        if pattern == "figure1":
            regions = [self.fig1["region"]]
        rest = self.where_rest(rid, sid, lm, ad, spec, regions, view, pattern == "figure1")
        obj = {"kind": "object"}
        room_m = {"kind": "room", "room": room}
        if pattern in ("obtp_first", "look", "figure1"):
            parts = [
                Part(f"{OBJ} is in", "OBTP", key="obtp", meaning=obj),
                Part(" "),
                Part(f"the {rname}", "ORMTP", key="ormtp", meaning=room_m),
                Part(" "),
                side_part,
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
            obtp = f"{OBJ} is"
            if word in ABSORBED_PREPOSITIONS and after:
                obtp, first.text = f"{OBJ} is {word}", after
            parts = [
                Part(f"in the {rname}", "ORMTP", key="ormtp", meaning=room_m),
                Part(" "),
                side_part,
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
                side_part,
                Part(", "),
                *rest,
                Part("."),
            ]
        elif pattern == "if_go":
            parts = [
                Part("if you "),
                Part(f"go into the {rname}", "ORMTP", key="ormtp", meaning=room_m),
                Part(" "),
                side_part,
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
        self,
        rid: str,
        sid: str,
        lm: str,
        ad: str,
        spec: dict[str, Any] | None,
        regions: list[str],
        view: T.Pose,
        figure1: bool,
    ) -> list[Part]:
        sc, furn, room = self.facts(sid)
        regs = [self.region_part(rid, sid, r, ad, furn, room, view, "where") for r in regions]
        parts: list[Part] = []
        if lm == "none":
            for k, rp in enumerate(regs):
                parts += ([Part(", ")] if k else []) + rp
            return parts
        parts.append(self.furtp(rid, sid, "where", ad, "on the "))
        if lm == "goal":
            for k, rp in enumerate(regs):
                parts += [Part(", " if k else " ")] + _under_furtp(rp)
            return parts
        relation = self.furrp(rid, sid, "where", ad, spec, view)
        if figure1:  # "on the table to the right side behind the couch"
            return parts + [Part(" "), *_under_furtp(regs[0]), Part(" "), relation]
        parts += [Part(" "), relation]
        if ad == "human":
            parts += [Part(", "), *_under_furtp(regs[-1])]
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
        self, rid: str, sid: str, ins: str, ad: str, spec: dict[str, Any] | None, view: T.Pose
    ) -> Part:
        sc, furn, _ = self.facts(sid)
        assert spec is not None
        rel, gid = spec["relation"], spec["ground"]
        ground = self.w.furniture_by_id(gid)
        gname = self.pick(sc["grounds"][gid], sid, "ground", gid, ins, ad, rid=rid)
        if gname not in (*ground.names, ground.category):
            raise TemplateError(f"{sid}: {gname!r} is not a name of the {gid}")
        wording = self.pick(self.t["relations"][rel], sid, "relation", rel, ins, ad, rid=rid)
        meaning = self.furniture_meaning(
            rid, furn, rel, ground, gname, spec.get("frame", "intrinsic"), view
        )
        return Part(wording.format(g=gname), "FURRP", parent="furtp", meaning=meaning)

    def furniture_meaning(
        self,
        rid: str,
        furn: Furniture,
        rel: str,
        ground: Furniture,
        gname: str,
        frame: str,
        view: T.Pose,
    ) -> dict[str, Any]:
        """The truth of "<furn> <rel> the <ground>" in both frames; it must hold in ``frame``."""
        if rel == "foot_of":  # a named intrinsic part: the same in every frame
            v = T.intrinsic_holds("front", furn, ground)
            readings = {"intrinsic": v, "relative": v}
        else:
            readings = T.furniture_readings(rel, furn, ground, view)
        if not readings[frame]:
            raise TemplateError(
                f"{rid}: '{rel} the {ground.id}' is false in the {frame} frame seen from {view}"
            )
        return {
            "kind": "furniture",
            "figure": furn.id,
            "relation": rel,
            "ground": ground.id,
            "ground_name": gname,
            "frame": frame if rel in T.PROJECTIVE else "any",
            "viewpoint": view.as_list(),
            "readings": readings,
        }

    def viewer_meaning(self, rid: str, furn: Furniture, rel: str, view: T.Pose) -> dict[str, Any]:
        if not T.viewer_holds(rel, furn, view):
            raise TemplateError(f"{rid}: the {furn.id} is not {rel} of the viewer at {view}")
        return {"kind": "viewer", "figure": furn.id, "relation": rel, "viewpoint": view.as_list()}

    def walk_moves(self, rid: str, texts: list[str]) -> T.Pose:
        """Walk the moves of a how description; the final pose (raises if not passable)."""
        steps = [s for t in texts for s in T.steps_of(t)]
        walk = T.walk(steps, self.w, self.grid)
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
        view: T.Pose,
        ins: str,
    ) -> list[Part]:
        spec = self.t["regions"][region]
        pool = spec[ad] if spec["kind"] == "viewer" else spec["phrases"]
        text, trailing = _phrase(self.pick(pool, sid, "region", region, ins, ad, rid=rid))
        if spec["kind"] == "viewer":
            meaning = self.viewer_meaning(rid, furn, spec["relation"], view)
        else:
            if not T.region_holds(spec["region"], furn, self.w.room(room), view):
                raise TemplateError(
                    f"{rid}: {text!r} ({region}) is false for the {furn.id} seen from {view}"
                )
            meaning = {
                "kind": "region",
                "figure": furn.id,
                "region": spec["region"],
                "room": room,
                "viewpoint": view.as_list(),
            }
        parts = [Part(text, "IRMRP", meaning=meaning)]
        if trailing:
            parts.append(Part(trailing))
        return parts

    # --- frames ----------------------------------------------------------------------------------
    def frames(
        self, meanings: list[dict[str, Any]], furn: Furniture
    ) -> tuple[bool, str, list[str]]:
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
            ground = self.w.furniture_by_id(m["ground"])
            v = T.Pose.of(m["viewpoint"])
            elsewhere = [
                f.id
                for f in self.w.furniture
                if f.room == furn.room
                and f.table_like
                and f.id not in (furn.id, ground.id)
                and T.furniture_readings(m["relation"], f, ground, v)[other]
            ]
            notes.append(
                f"'{m['phrase']}' is meant in the {frame} frame (viewer at ({v.x:.2f}, "
                f"{v.y:.2f}) facing {_compass(v.yaw)}); in the {other} frame it is false for "
                f"the {furn.id} and points to "
                f"{', '.join('the ' + e for e in elsewhere) if elsewhere else 'no table'}."
            )
        return ambiguous, frame, notes


def _viewer_region(v: str) -> str:
    return {"front": "ahead", "left": "left_side", "right": "right_side"}[v]


def _under_furtp(parts: list[Part]) -> list[Part]:
    for p in parts:
        if p.type:
            p.parent = "furtp"
    return parts


def _split_pattern(pattern: str) -> list[tuple[str, str]]:
    """'{0} and {1}. {goal}.' -> [('', '0'), (' and ', '1'), ('. ', 'goal'), ('.', '')]."""
    out, pos = [], 0
    for m in re.finditer(r"\{(\w+)\}", pattern):
        out.append((pattern[pos : m.start()], m.group(1)))
        pos = m.end()
    out.append((pattern[pos:], ""))
    return out


def load_templates(path: str | Path = TEMPLATES) -> dict[str, Any]:
    with open(path, encoding="utf-8") as f:
        data = yaml.safe_load(f)
    if not isinstance(data, dict) or data.get("format") != "fetch-corpus-templates/1":
        raise TemplateError(f"{path}: not a fetch-corpus-templates/1 file")
    return data


def generate(
    world: World | None = None, templates: dict[str, Any] | None = None
) -> list[dict[str, Any]]:
    """All records, identical texts kept once (the first; the others in ``duplicates``)."""
    g = Generator(world or load_world(), templates or load_templates())
    kept: dict[str, dict[str, Any]] = {}
    for r in g.records():
        if r["text"] in kept:
            kept[r["text"]].setdefault("duplicates", []).append(r["id"])
        else:
            kept[r["text"]] = r
    ids = Counter(r["id"] for r in kept.values())
    if max(ids.values()) > 1:
        raise TemplateError(f"duplicate ids: {[i for i, n in ids.items() if n > 1]}")
    return list(kept.values())


def generate_paper_examples(
    world: World | None = None, templates: dict[str, Any] | None = None
) -> list[dict[str, Any]]:
    """The paper's own examples (``paper.py``) with their gold."""
    from scenarios.corpus.paper import paper_examples  # paper.py builds on this module

    return paper_examples(Generator(world or load_world(), templates or load_templates()))


def summary(records: list[dict[str, Any]]) -> str:
    lines = [f"{len(records)} unique descriptions"]
    by = Counter((r["instruction"], r["landmark"]) for r in records)
    lines.append("  " + ", ".join(f"{i}/{lm}: {n}" for (i, lm), n in sorted(by.items())))
    words = {
        ad: [len(r["text"].split()) for r in records if r["addressee"] == ad] for ad in ADDRESSEES
    }
    lines.append(
        "  mean words: " + ", ".join(f"{ad} {sum(w) / len(w):.1f}" for ad, w in words.items())
    )
    amb = [r["id"] for r in records if r["gold"]["frame_ambiguous"]]
    lines.append(f"  frame-ambiguous: {len(amb)}: {', '.join(amb)}")
    dups = [(r["id"], r["duplicates"]) for r in records if "duplicates" in r]
    lines.append(
        f"  identical texts dropped: {sum(len(d) for _, d in dups)}: "
        + "; ".join(f"{d} = {k}" for k, ds in dups for d in ds)
    )
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(
        prog="python -m scenarios.corpus.generate", description=__doc__.splitlines()[0]
    )
    ap.add_argument("--out", type=Path, default=CORPUS, help="corpus JSONL file to write")
    ap.add_argument(
        "--paper-out", type=Path, default=PAPER, help="JSONL file for the paper's own examples"
    )
    ap.add_argument("--quiet", action="store_true", help="no summary on stderr")
    args = ap.parse_args(argv)
    try:
        records = generate()
        paper = generate_paper_examples()
    except TemplateError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 1
    write_jsonl(args.out, records)
    write_jsonl(args.paper_out, paper)
    if not args.quiet:
        print(
            f"wrote {args.out} and {args.paper_out} ({len(paper)} paper examples)\n"
            f"{summary(records)}",
            file=sys.stderr,
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
