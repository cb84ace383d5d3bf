"""The procedural home generator: determinism, the committed evaluation set, and the way
furniture is placed (beds and couches against walls, nightstands by beds, coffee tables in
front of couches, fronts into the room, doors kept clear)."""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import pytest

from scenarios.homes.generate import generate_home, main
from scenarios.homes.parts import PARTS_FILE, load_parts
from scenarios.homes.placing import DOOR_CLEAR_M, gap
from scenarios.homes.sanity import problems
from shared.errors import WorldFileError
from shared.furniture_kinds import read_kinds
from shared.geometry import wrap_angle
from shared.world import World, load_world

ROOT = Path(__file__).resolve().parents[3]
GENERATED = ROOT / "scenarios" / "homes" / "generated"
SET_SEED, SET_COUNT = 1, 20
TOUCH_M = 0.05


def _set_files() -> list[Path]:
    return [GENERATED / f"home_{SET_SEED}_{k}.yaml" for k in range(SET_COUNT)]


@pytest.fixture(scope="module")
def homes() -> list[World]:
    return [load_world(p) for p in _set_files()]


def _touching(world: World, f) -> list[float]:
    """Inward yaws of the walls of its room a piece stands against (within TOUCH_M)."""
    rb, b = world.room(f.room).bounds, f.box
    out = []
    for dist, yaw in (
        (b.ymin - rb.ymin, math.pi / 2),
        (rb.ymax - b.ymax, -math.pi / 2),
        (b.xmin - rb.xmin, 0.0),
        (rb.xmax - b.xmax, math.pi),
    ):
        if dist <= TOUCH_M:
            out.append(yaw)
    return out


def _same_yaw(a: float, b: float) -> bool:
    return abs(wrap_angle(a - b)) < 1e-3


def test_same_seed_same_files_and_the_committed_set_regenerates(tmp_path):
    assert main(["--seed", str(SET_SEED), "--count", "2", "--out", str(tmp_path)]) == 0
    for k in range(2):
        name = f"home_{SET_SEED}_{k}.yaml"
        assert (tmp_path / name).read_bytes() == (GENERATED / name).read_bytes()
    again = generate_home(7, 0)
    assert generate_home(7, 0).text == again.text
    assert generate_home(7, 1).text != again.text


@pytest.mark.parametrize("k", range(SET_COUNT))
def test_each_committed_home_loads_and_is_sane(homes, k):
    world = homes[k]
    assert 2 <= len(world.rooms) <= 6
    assert 3 <= len(world.scenarios) <= 6
    assert problems(world) == [], world.name


def test_the_set_has_both_layouts_and_every_room_count(homes):
    assert sorted(p.name for p in GENERATED.glob("*.yaml")) == sorted(p.name for p in _set_files())
    heads = [p.read_text(encoding="utf-8").splitlines()[1] for p in _set_files()]
    assert any("hallway east-west" in h for h in heads)
    assert any("hallway north-south" in h for h in heads)
    assert any("layout: open" in h for h in heads)
    assert {len(w.rooms) for w in homes} == {2, 3, 4, 5, 6}


def test_categories_are_kinds_and_doors_any_wall_some_rooms_two_doors(homes):
    kinds = read_kinds()
    axes, two_doors = set(), 0
    for world in homes:
        assert all(f.category in kinds for f in world.furniture)
        for d in world.doors:
            axes.add(d.axis)
            assert 0.8 - 1e-9 <= d.width_m <= 1.0 + 1e-9
        two_doors += sum(len(world.doors_of(r.id)) >= 2 for r in world.rooms if r.id != "hallway")
    assert axes == {"x", "y"}
    assert two_doors > 0


def test_beds_and_couches_stand_against_a_wall_facing_into_the_room(homes):
    kinds = read_kinds()
    n = 0
    for world in homes:
        for f in world.furniture:
            if not kinds[f.category].against_wall:
                continue
            walls = _touching(world, f)
            assert walls, f"{world.name}: {f.id} touches no wall"
            assert any(_same_yaw(f.front_yaw_rad, y) for y in walls), f"{world.name}: {f.id}"
            n += f.category in ("bed", "couch")
    assert n >= 10


def test_nightstands_by_beds_coffee_tables_in_front_of_couches(homes):
    for world in homes:
        beds = [f for f in world.furniture if f.category == "bed"]
        couches = [f for f in world.furniture if f.category == "couch"]
        for f in world.furniture:
            if f.category == "nightstand":
                assert any(b.room == f.room and gap(b.box, f.box) <= 0.1 for b in beds), f.id
            if f.category == "coffee table":
                ahead = [
                    c
                    for c in couches
                    if c.room == f.room
                    and gap(c.box, f.box) <= 0.6
                    and math.cos(
                        math.atan2(f.center_m[1] - c.center_m[1], f.center_m[0] - c.center_m[0])
                        - c.front_yaw_rad
                    )
                    > 0.99
                ]
                assert ahead, f"{world.name}: {f.id} is in front of no couch"


# pieces that stand closer than the 0.6 m pass-through gap only as one group
_GROUPED = {
    frozenset(p)
    for p in (
        ("bed", "nightstand"),
        ("couch", "coffee table"),
        ("couch", "end table"),
        ("coffee table", "end table"),
        ("armchair", "side table"),
        ("desk", "chair"),
        ("dining table", "chair"),
        ("table", "chair"),
        ("chair",),
        *(
            (a, b)
            for a in ("counter", "stove", "sink", "fridge")
            for b in ("counter", "stove", "sink", "fridge")
        ),
    )
}


def test_furniture_leaves_room_to_pass_except_within_a_group(homes):
    for world in homes:
        items = list(world.furniture)
        for i, f in enumerate(items):
            for g in items[i + 1 :]:
                if f.room == g.room and gap(f.box, g.box) < 0.6 - 1e-9:
                    pair = frozenset((f.category, g.category))
                    assert pair in _GROUPED, f"{world.name}: {f.id} and {g.id} leave no way through"


def test_no_furniture_near_a_door_and_targets_on_low_tops(homes):
    for world in homes:
        for d in world.doors:
            for f in world.furniture:
                assert f.box.distance(*d.center) >= DOOR_CLEAR_M - 1e-9, (world.name, f.id, d.id)
        for s in world.scenarios:
            top = world.furniture_by_id(s.target.on)
            assert top.has_top and top.height_m <= 1.1


def test_the_checks_catch_a_blocked_door_and_a_walled_in_start(homes):
    world = next(w for w in homes if len(w.rooms) >= 3)
    door = world.doors[0]
    piece = world.furniture[0]
    moved = replace(piece, center_m=door.center)
    bad = replace(world, furniture=(moved, *world.furniture[1:]))
    assert any(f"door {door.id}" in p for p in problems(bad))
    # a start in a room whose doors are all shut by walls across them
    shut = replace(world, walls=(*world.walls, *((d.a, d.b) for d in world.doors)))
    assert any("cannot be reached" in p for p in problems(shut))


def test_a_parts_file_naming_an_unknown_kind_is_refused(tmp_path):
    text = PARTS_FILE.read_text(encoding="utf-8")
    broken = tmp_path / "parts.yaml"
    broken.write_text(text.replace("  sideboard: {", "  credenza thing: {"), encoding="utf-8")
    with pytest.raises(WorldFileError, match="credenza thing") as exc:
        load_parts(broken)
    assert exc.value.file == str(broken) and exc.value.entry == "furniture.credenza thing"
    broken.write_text(text.replace("  radius_m: 0.25", "  radius_m: -1"), encoding="utf-8")
    with pytest.raises(WorldFileError, match="radius_m"):
        load_parts(broken)


def test_bad_arguments_are_a_usage_error(tmp_path, capsys):
    with pytest.raises(SystemExit) as exc:
        main(["--seed", "1", "--count", "0", "--out", str(tmp_path)])
    assert exc.value.code == 2
    assert "--count" in capsys.readouterr().err
