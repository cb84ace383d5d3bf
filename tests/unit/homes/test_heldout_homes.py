"""The held-out homes of scenarios/homes/heldout/: each loads, is physically sane (every room
reachable, doors wide and clear, no furniture overlapping, every target seen from a reachable
pose), and every object in it is seen from several places the robot reaches, not one."""

from __future__ import annotations

import math
from pathlib import Path

import cv2
import numpy as np
import pytest

from scenarios.homes.sanity import problems
from services.perception.visibility import Scene
from shared.occupancy import world_grid
from shared.world import load_world

ROOT = Path(__file__).resolve().parents[3]
HELDOUT = ROOT / "scenarios" / "homes" / "heldout"
HOMES = sorted(HELDOUT.glob("*.yaml"))

# an object must be seen from at least this many places of a 0.2 m grid, at 0.8 to 2.4 m
MIN_VIEWING_PLACES = 5


def test_the_heldout_homes_are_there_and_kept_apart_from_the_development_ones():
    assert {p.stem for p in HOMES} == {"terrace_house", "garden_flat"}
    development = {p.stem for p in (ROOT / "scenarios" / "homes").glob("*.yaml")}
    assert not development & {p.stem for p in HOMES}
    for p in HOMES:
        assert p.with_suffix(".png").is_file(), f"{p.name} has no picture"


@pytest.mark.parametrize("path", HOMES, ids=lambda p: p.stem)
def test_heldout_home_loads_and_is_sane(path: Path):
    world = load_world(path)
    assert world.name == path.stem
    assert problems(world) == []
    assert 5 <= len(world.scenarios) <= 6 and 2 <= len(world.distractors) <= 4
    supports = [world.furniture_by_id(s.target.on).category for s in world.scenarios]
    assert len(set(supports)) == len(supports), "two targets on furniture of one kind"


def _reachable(grid, start) -> np.ndarray:
    free = (~grid.blocked).astype(np.uint8)
    mask = np.zeros((grid.h + 2, grid.w + 2), np.uint8)
    r, c = grid.cell(*start)
    assert free[r, c], "the start is blocked"
    cv2.floodFill(free, mask, (c, r), 2)
    return free == 2


@pytest.mark.parametrize("path", HOMES, ids=lambda p: p.stem)
def test_every_object_is_seen_from_several_reachable_places(path: Path):
    world = load_world(path)
    r = world.robot
    grid = world_grid(world, inflation_m=0.35, furniture=True)  # as the planner keeps
    reach = _reachable(grid, (r.start_x_m, r.start_y_m))
    scenes = {s.id: Scene(world, s.id) for s in world.scenarios}
    placed = [(s.id, s.target) for s in world.scenarios]
    placed += [(world.scenarios[0].id, p) for p in world.distractors]
    for sid, p in placed:
        ox, oy, _ = world.object_position(p)
        room = world.room(world.furniture_by_id(p.on).room)
        b = room.bounds
        places = 0
        for x in np.arange(b.xmin + 0.15, b.xmax, 0.2):
            for y in np.arange(b.ymin + 0.15, b.ymax, 0.2):
                if not (room.contains(x, y) and reach[grid.cell(x, y)]):
                    continue
                if not 0.8 <= math.hypot(ox - x, oy - y) <= 2.4:
                    continue
                _, objects = scenes[sid].perceive(x, y, math.atan2(oy - y, ox - x))
                places += any(o.name == p.object for o in objects)
            if places >= MIN_VIEWING_PLACES:
                break
        assert places >= MIN_VIEWING_PLACES, (
            f"{path.stem}: the {p.object} on {p.on} is seen from {places} reachable places"
        )


GENERATED = sorted((HELDOUT / "generated").glob("*.yaml"))


def test_the_heldout_generated_homes_are_the_generators_seed_2(tmp_path):
    """Drawn with a seed the development homes do not use, and drawn again the same."""
    from scenarios.homes.generate import main

    assert len(GENERATED) == 6
    assert main(["--seed", "2", "--count", "6", "--out", str(tmp_path)]) == 0
    for p in GENERATED:
        assert (tmp_path / p.name).read_text() == p.read_text(), p.name
        assert p.with_suffix(".png").is_file(), f"{p.name} has no picture"
    development = {p.stem for p in (ROOT / "scenarios" / "homes" / "generated").glob("*.yaml")}
    assert not development & {p.stem for p in GENERATED}


@pytest.mark.parametrize("path", GENERATED, ids=lambda p: p.stem)
def test_heldout_generated_home_is_sane(path: Path):
    assert problems(load_world(path)) == []
