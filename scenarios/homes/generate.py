"""Seeded procedural homes in the ``fetch-world/1`` format.

    python -m scenarios.homes.generate --seed 1 --count 20 --out scenarios/homes/generated

writes ``home_<seed>_<k>.yaml`` for k = 0 .. count-1. Home k of a seed is drawn from the
sub-seeds ``"<seed>:<k>:<attempt>"`` (attempt 0, 1, ...): each draw is written, loaded with
``shared.world.load_world`` and checked (:mod:`scenarios.homes.sanity`); a draw that fails
to load or to pass is dropped and the next attempt drawn. The same seed gives byte-identical
files. The files leave ``walls`` out (the loader derives them from the rooms and doors) and
give each piece of furniture its kind's height and top from the kinds file.
"""

from __future__ import annotations

import argparse
import logging
import random
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

import yaml

from scenarios.homes.furnish import Furnisher
from scenarios.homes.parts import Parts, load_parts
from scenarios.homes.placing import RoomFloor, door_corridor
from scenarios.homes.plan import LAYOUTS, FloorPlan, draw_plan
from scenarios.homes.sanity import INFLATION_MARGIN_M, problems
from scenarios.homes.scenes import Placed, objects, start_pose
from shared.errors import FetchError, HomeGenerationError, WorldFileError
from shared.world import ENTRY_DEPTH_M, FORMAT, World, load_world

log = logging.getLogger(__name__)
MAX_ATTEMPTS = 200
HALLWAY_P = 0.6
"""Share of homes laid out around a hallway, half east-west, half north-south (the rest
open room into room)."""


@dataclass(frozen=True, kw_only=True)
class Home:
    name: str
    text: str
    world: World
    layout: str
    attempts: int


def corridor_depth_m(parts: Parts) -> float:
    """How far into a room a door's corridor reaches: to where a robot stands after walking
    through the door (``ENTRY_DEPTH_M``), plus its radius, the planner's margin and a cell."""
    return ENTRY_DEPTH_M + float(parts.robot["radius_m"]) + INFLATION_MARGIN_M + 0.15


def _furnish(rng: random.Random, parts: Parts, plan: FloorPlan) -> list[Placed] | None:
    furnisher = Furnisher(parts, rng)
    placed: list[Placed] = []
    # every door's middle, not only the room's own: a door near a corner is near a third room
    doors = [d.center for d in plan.doors]
    depth = corridor_depth_m(parts)
    corridors = [door_corridor(d.axis, d.wall_m, d.lo_m, d.hi_m, depth) for d in plan.doors]
    for room in plan.rooms:
        floor = RoomFloor(room.box, doors, corridors, rng)
        if not furnisher.furnish(room.kind, floor):
            b = room.box
            log.debug("no place for the %s's furniture (%.2f x %.2f m)", room.kind,
                      b.xmax - b.xmin, b.ymax - b.ymin)  # fmt: skip
            return None
        counts: dict[str, int] = {}
        for p in floor.pieces:
            counts[p.kind] = counts.get(p.kind, 0) + 1
        seen: dict[str, int] = {}
        for p in floor.pieces:
            base = f"{room.id}_{p.kind.replace(' ', '_')}"
            seen[p.kind] = seen.get(p.kind, 0) + 1
            ident = base if counts[p.kind] == 1 else f"{base}_{seen[p.kind]}"
            placed.append(
                Placed(
                    id=ident, room=room.id, kind=p.kind, box=p.box, front_yaw_rad=p.front_yaw_rad
                )
            )
    return placed


def _door_entry(d) -> dict:
    if d.axis == "x":
        return {"id": d.id, "between": list(d.between), "wall_x_m": d.wall_m,
                "y_from_m": d.lo_m, "y_to_m": d.hi_m}  # fmt: skip
    return {"id": d.id, "between": list(d.between), "wall_y_m": d.wall_m,
            "x_from_m": d.lo_m, "x_to_m": d.hi_m}  # fmt: skip


def home_shape(seed: int, index: int) -> tuple[int, str]:
    """(number of rooms, layout) of home ``index`` of ``seed``: drawn once per home, so
    redrawing a failed home does not favour the shapes that fail less."""
    rng = random.Random(f"{seed}:{index}")
    n_rooms = rng.randint(2, 6)
    if rng.random() >= HALLWAY_P:
        return n_rooms, "open"
    return n_rooms, rng.choice(LAYOUTS[:2])


def draw_home(parts: Parts, name: str, sub_seed: str, n_rooms: int, layout: str) -> dict | None:
    """One home of ``n_rooms`` in ``layout`` drawn from ``sub_seed``: its world-file document, or
    None when a room could not be furnished or the home has no top for an object."""
    rng = random.Random(sub_seed)
    plan = draw_plan(rng, parts, n_rooms, layout)
    placed = _furnish(rng, parts, plan)
    if placed is None:
        return None
    found = objects(rng, parts, placed, rng.randint(3, 6))
    start = start_pose(rng, plan, placed)
    if found is None or start is None:
        log.debug("no top for an object" if found is None else "no free spot for the start")
        return None
    scenarios, distractors = found
    robot = {k: v for k, v in parts.robot.items() if k != "sensor"}
    robot["start"] = start
    robot["sensor"] = parts.robot["sensor"]
    furniture = []
    for f in placed:
        spec = parts.item(f.kind)
        furniture.append(
            {
                "id": f.id,
                "room": f.room,
                "category": f.kind,
                "names": list(spec.names),
                "center_m": list(f.center),
                "size_m": list(f.size),
                "front_yaw_rad": f.front_yaw_rad,
            }
        )
    doc = {
        "format": FORMAT,
        "name": name,
        "robot": robot,
        "rooms": [
            {"id": r.id, "names": list(r.names), "polygon_m": [list(p) for p in r.box.corners()]}
            for r in plan.rooms
        ],
        "doors": [_door_entry(d) for d in plan.doors],
        "furniture": furniture,
        "scenarios": scenarios,
        "distractors": distractors,
    }
    return doc


def _flow(value) -> str:
    text = yaml.safe_dump(value, default_flow_style=True, width=10**6, sort_keys=False)
    return text.removesuffix("\n...\n").strip()


def _block(mapping: dict, indent: str) -> list[str]:
    lines = []
    for key, value in mapping.items():
        if isinstance(value, dict) and key != "start":
            lines.append(f"{indent}{_flow(key)}:")
            lines += _block(value, indent + "  ")
        else:
            lines.append(f"{indent}{_flow(key)}: {_flow(value)}")
    return lines


def render(doc: dict, header: str) -> str:
    """The document as YAML: a block per entry, its values in flow style, one per line."""
    lines = header.splitlines()
    for key, value in doc.items():
        if isinstance(value, dict):
            lines.append(f"{key}:")
            lines += _block(value, "  ")
        elif isinstance(value, list):
            lines.append(f"{key}:" if value else f"{key}: []")
            for item in value:
                if isinstance(item, dict):
                    first, *rest = _block(item, "    ")
                    lines += ["  - " + first.lstrip(), *rest]
                else:
                    lines.append(f"  - {_flow(item)}")
        else:
            lines.append(f"{key}: {_flow(value)}")
    return "\n".join(lines) + "\n"


def generate_home(
    seed: int, index: int, parts: Parts | None = None, resolution_m: float = 0.1
) -> Home:
    """Home ``index`` of ``seed``: the first sub-seed whose draw loads and passes the checks."""
    parts = parts or load_parts()
    name = f"home_{seed}_{index}"
    n_rooms, layout = home_shape(seed, index)
    last = "every draw left a room unfurnished"
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / f"{name}.yaml"
        for attempt in range(MAX_ATTEMPTS):
            sub_seed = f"{seed}:{index}:{attempt}"
            doc = draw_home(parts, name, sub_seed, n_rooms, layout)
            if doc is None:
                continue
            header = (
                f"# A generated home: python -m scenarios.homes.generate --seed {seed}\n"
                f"# home {index}, sub-seed {sub_seed!r}; layout: {layout}.\n"
                "# Frame: x east, y north, metres and radians; see scenarios/two_room_home.yaml.\n"
            )
            text = render(doc, header)
            path.write_text(text, encoding="utf-8")
            try:
                world = load_world(path)
            except WorldFileError as exc:
                last = f"the loader refused it: {exc}"
                log.debug("%s: %s", sub_seed, last)
                continue
            found = problems(world, resolution_m)
            if found:
                last = "; ".join(found)
                log.debug("%s: %s", sub_seed, last)
                continue
            return Home(name=name, text=text, world=world, layout=layout, attempts=attempt + 1)
    raise HomeGenerationError(
        f"no sane home for seed {seed}, home {index} in {MAX_ATTEMPTS} draws (the last: {last})"
    )


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m scenarios.homes.generate", description=__doc__)
    ap.add_argument("--seed", type=int, required=True, help="the seed of the set")
    ap.add_argument("--count", type=int, required=True, help="how many homes")
    ap.add_argument("--out", type=Path, required=True, help="folder for home_<seed>_<k>.yaml")
    ap.add_argument(
        "--resolution-m",
        type=float,
        default=0.1,
        help="cell size of the reachability grid of the checks (default 0.1)",
    )
    args = ap.parse_args(argv)
    if args.count < 1:
        ap.error("--count must be at least 1")
    if args.resolution_m <= 0:
        ap.error("--resolution-m must be positive")
    try:
        parts = load_parts()
        args.out.mkdir(parents=True, exist_ok=True)
        t0 = time.perf_counter()
        for k in range(args.count):
            home = generate_home(args.seed, k, parts, args.resolution_m)
            path = args.out / f"{home.name}.yaml"
            path.write_text(home.text, encoding="utf-8")
            w = home.world
            print(
                f"{path}: {len(w.rooms)} rooms ({home.layout}), {len(w.doors)} doors,"
                f" {len(w.furniture)} pieces, {len(w.scenarios)} scenarios,"
                f" draw {home.attempts}"
            )
        print(f"{args.count} homes in {time.perf_counter() - t0:.1f} s", file=sys.stderr)
    except (FetchError, OSError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
