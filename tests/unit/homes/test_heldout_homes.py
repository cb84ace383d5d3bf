"""The held-out homes of scenarios/homes/heldout/: each loads, is physically sane (every room
reachable, doors wide and clear, no furniture overlapping, every target seen from a reachable
pose), and every object in it is seen from several places the robot reaches, not one."""

from __future__ import annotations

from pathlib import Path

import pytest

from scenarios.homes.sanity import problems
from shared.world import load_world
from tests.home_checks import poorly_seen

ROOT = Path(__file__).resolve().parents[3]
HELDOUT = ROOT / "scenarios" / "homes" / "heldout"
HOMES = sorted(HELDOUT.glob("*.yaml"))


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


@pytest.mark.parametrize("path", HOMES, ids=lambda p: p.stem)
def test_every_object_is_seen_from_several_reachable_places(path: Path):
    assert poorly_seen(load_world(path)) == []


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


GENERATED3 = sorted((HELDOUT / "generated3").glob("*.yaml"))


def test_the_second_heldout_generated_set_is_the_generators_seed_3(tmp_path):
    """A second set kept apart, drawn with a seed no other set uses, and drawn again the same."""
    from scenarios.homes.generate import main

    assert len(GENERATED3) == 4
    assert main(["--seed", "3", "--count", "4", "--out", str(tmp_path)]) == 0
    for p in GENERATED3:
        assert (tmp_path / p.name).read_text() == p.read_text(), p.name
        assert p.with_suffix(".png").is_file(), f"{p.name} has no picture"
    others = {
        p.stem for p in (*GENERATED, *(ROOT / "scenarios" / "homes" / "generated").glob("*.yaml"))
    }
    assert not others & {p.stem for p in GENERATED3}


@pytest.mark.parametrize("path", GENERATED3, ids=lambda p: p.stem)
def test_second_heldout_generated_home_is_sane(path: Path):
    # as drawn: the generator's own checks (an object may be seen from only a few places)
    assert problems(load_world(path)) == []


GENERATED4 = sorted((HELDOUT / "generated4").glob("*.yaml"))


def test_the_third_heldout_generated_set_is_the_generators_seed_4(tmp_path):
    """A third set kept apart, drawn with seed 4, which no other set uses, and drawn again the
    same."""
    from scenarios.homes.generate import main

    assert len(GENERATED4) == 4
    assert main(["--seed", "4", "--count", "4", "--out", str(tmp_path)]) == 0
    for p in GENERATED4:
        assert (tmp_path / p.name).read_text() == p.read_text(), p.name
        assert p.with_suffix(".png").is_file(), f"{p.name} has no picture"
    others = {
        p.stem
        for p in (
            *GENERATED,
            *GENERATED3,
            *(ROOT / "scenarios" / "homes" / "generated").glob("*.yaml"),
        )
    }
    assert not others & {p.stem for p in GENERATED4}


@pytest.mark.parametrize("path", GENERATED4, ids=lambda p: p.stem)
def test_third_heldout_generated_home_is_sane(path: Path):
    assert problems(load_world(path)) == []
