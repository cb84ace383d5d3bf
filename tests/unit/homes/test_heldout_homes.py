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


# each held-out set of generated homes: its folder, the seed it was drawn with, how many
SEEDED = {
    "generated": (2, 6),
    "generated3": (3, 4),
    "generated4": (4, 4),
    "generated5": (5, 4),
    "generated6": (6, 4),
    "generated7": (7, 6),
    "generated8": (8, 4),
    "generated9": (9, 4),
    "generated10": (10, 4),
    "generated11": (11, 4),
    "generated12": (12, 4),
    "generated13": (13, 4),
    "generated14": (14, 4),
    "generated15": (15, 4),
    "generated16": (16, 4),
    "generated17": (17, 4),
    "generated18": (18, 4),
    "generated19": (19, 4),
    "generated20": (20, 4),
    "generated21": (21, 4),
}
GENERATED = {d: sorted((HELDOUT / d).glob("*.yaml")) for d in SEEDED}


@pytest.mark.parametrize("folder", SEEDED)
def test_each_heldout_generated_set_is_its_own_seed_drawn_again_the_same(folder, tmp_path):
    """Drawn with a seed no other set uses (the development homes use 1), drawn again the
    same, and sharing no home with the development homes or another held-out set."""
    from scenarios.homes.generate import main

    seed, count = SEEDED[folder]
    homes = GENERATED[folder]
    assert len(homes) == count
    assert main(["--seed", str(seed), "--count", str(count), "--out", str(tmp_path)]) == 0
    for p in homes:
        assert (tmp_path / p.name).read_text() == p.read_text(), p.name
        assert p.with_suffix(".png").is_file(), f"{p.name} has no picture"
    others = {p.stem for d, paths in GENERATED.items() if d != folder for p in paths}
    others |= {p.stem for p in (ROOT / "scenarios" / "homes" / "generated").glob("*.yaml")}
    assert not others & {p.stem for p in homes}


@pytest.mark.parametrize(
    "path", [p for paths in GENERATED.values() for p in paths], ids=lambda p: p.stem
)
def test_heldout_generated_home_is_sane(path: Path):
    # as drawn: the generator's own checks (an object may be seen from only a few places)
    assert problems(load_world(path)) == []
