"""The hand-written homes of scenarios/homes/: they load, every object in them can be seen
from a place the robot can reach, and the picture command draws them."""

from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import cv2
import pytest

from shared.world import load_world
from tests.home_checks import poorly_seen

ROOT = Path(__file__).resolve().parents[3]
FLAT = ROOT / "scenarios" / "homes" / "flat_hallway.yaml"
HOMES = sorted((ROOT / "scenarios" / "homes").glob("*.yaml"))
SHAPES = {
    "flat_hallway": {"hallway", "kitchen", "dining_room", "study", "living_room"},
    "bungalow": {"living_room", "kitchen", "bedroom", "guest_room"},
    "l_shaped_flat": {"great_room", "bedroom", "bathroom"},
}


def test_the_homes_are_there():
    assert {h.stem for h in HOMES} == set(SHAPES)


@pytest.mark.parametrize("path", HOMES, ids=lambda p: p.stem)
def test_home_loads_with_its_rooms_furniture_and_scenarios(path: Path):
    world = load_world(path)
    assert path.read_text().startswith("# ")  # a comment describing the home
    assert {r.id for r in world.rooms} == SHAPES[path.stem]
    assert 4 <= len(world.scenarios) <= 8 and world.distractors
    assert world.walls  # derived: no home file lists its walls
    assert "walls:" not in path.read_text()
    for room in world.rooms:
        b = room.bounds
        short, long = sorted((b.xmax - b.xmin, b.ymax - b.ymin))
        # rooms of a home's size; a hallway is narrow and long
        assert (
            (short >= 1.2 and long <= 10.0)
            if "hallway" in room.names
            else (short >= 2.5 and long <= 8.0)
        ), room.id
        assert any(f.room == room.id for f in world.furniture), room.id
    for d in world.doors:
        assert 0.8 <= d.width_m <= 1.5, d.id  # an opening is a wide door
    for p in [s.target for s in world.scenarios] + list(world.distractors):
        f = world.furniture_by_id(p.on)
        assert f.has_top and f.height_m <= 1.2, (p.object, f.id)


def test_homes_have_doors_in_both_wall_orientations_and_rooms_with_several_doors():
    worlds = [load_world(h) for h in HOMES]
    assert {d.axis for w in worlds for d in w.doors} == {"x", "y"}
    bungalow = load_world(ROOT / "scenarios" / "homes" / "bungalow.yaml")
    assert all(len(bungalow.doors_of(r.id)) == 2 for r in bungalow.rooms)
    lflat = load_world(ROOT / "scenarios" / "homes" / "l_shaped_flat.yaml")
    assert lflat.start_room().id == "bedroom"
    assert math.isclose(lflat.robot.start_yaw_rad, -math.pi / 2, abs_tol=1e-6)
    assert len(lflat.room("great_room").polygon_m) == 6  # L-shaped


@pytest.mark.parametrize("path", HOMES, ids=lambda p: p.stem)
def test_every_object_is_seen_from_places_the_robot_reaches(path: Path):
    assert poorly_seen(load_world(path)) == []


def run_picture(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "scenarios.homes.picture", *args],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=60,
    )


def test_picture_draws_a_home(tmp_path: Path):
    out = tmp_path / "home.png"
    done = run_picture(str(FLAT), str(out))
    assert done.returncode == 0, done.stderr
    img = cv2.imread(str(out))
    world = load_world(FLAT)
    xs = [p[0] for rm in world.rooms for p in rm.polygon_m]
    assert img is not None and img.shape[1] > (max(xs) - min(xs)) * 80
    assert (img == 255).all(axis=2).mean() < 0.5  # rooms are drawn, not a blank page


def test_picture_refuses_a_broken_world_with_exit_2(tmp_path: Path):
    broken = tmp_path / "broken.yaml"
    text = FLAT.read_text().replace(
        "wall_y_m: 3.5, x_from_m: 1.5", "wall_y_m: 2.0, x_from_m: 1.5", 1
    )
    assert text != FLAT.read_text()
    broken.write_text(text)
    out = tmp_path / "never.png"
    done = run_picture(str(broken), str(out))
    assert done.returncode == 2
    assert "Traceback" not in done.stderr
    assert str(broken) in done.stderr and "doors[0]" in done.stderr and "wall_y_m" in done.stderr
    assert not out.exists()
    missing = run_picture(str(tmp_path / "nowhere.yaml"), str(out))
    assert missing.returncode == 2 and "cannot read" in missing.stderr
    assert "Traceback" not in missing.stderr


def test_picture_says_why_it_cannot_write(tmp_path: Path):
    done = run_picture(str(FLAT), str(tmp_path / "no_such_folder" / "home.png"))
    assert done.returncode == 2 and "cannot write" in done.stderr
    assert "Traceback" not in done.stderr
