"""The furniture kinds data file: every kind the contract names, each complete."""

from __future__ import annotations

from pathlib import Path

import pytest

from shared.errors import WorldFileError
from shared.furniture_kinds import KINDS_FILE, read_kinds
from shared.world import load_world

NAMED = (
    "table", "coffee table", "counter", "island", "sideboard", "ottoman", "bed", "nightstand",
    "dresser", "couch", "armchair", "chair", "tv stand", "bookshelf", "desk", "fridge", "stove",
    "sink", "dining table", "console table", "cabinet",
)  # fmt: skip


def test_every_named_kind_is_there_and_complete():
    kinds = read_kinds()
    assert set(NAMED) <= set(kinds)
    for k in kinds.values():
        assert k.height_m > 0 and k.size_m is not None and min(k.size_m) > 0, k.name
        assert k.front, k.name


def test_what_holds_an_object():
    kinds = read_kinds()
    assert not kinds["fridge"].has_top and kinds["fridge"].height_m >= 1.5
    assert not any(kinds[k].has_top for k in ("couch", "armchair", "chair"))
    assert all(kinds[k].has_top for k in ("table", "counter", "island", "ottoman", "bed"))
    assert all(k.has_top for k in kinds.values() if k.table_like)


def test_the_paper_home_takes_has_top_from_its_kinds():
    world = load_world()
    no_top = {f.id for f in world.furniture if not f.has_top}
    assert no_top == {"couch", "armchair", "desk_chair"}


def test_a_beds_sides_are_called_as_seen_facing_it_and_a_couchs_as_its_own():
    kinds = read_kinds()
    assert kinds["bed"].sides == "facing"
    assert kinds["couch"].sides == kinds["table"].sides == "own"


def test_a_kinds_side_convention_must_be_own_or_facing(tmp_path: Path):
    path = tmp_path / "kinds.yaml"
    path.write_text(
        "format: fetch-furniture-kinds/1\nkinds:\n  table: {has_top: true, table_like: true,"
        " height_m: 0.7, size_m: [1, 1], front: x, against_wall: false, sides: mirrored}\n"
    )
    with pytest.raises(WorldFileError) as err:
        read_kinds(path)
    assert (err.value.entry, err.value.field) == ("kinds.table", "sides")
    assert "own, facing" in str(err.value)


@pytest.mark.parametrize(
    "text,entry,field",
    [
        ("format: other/1\nkinds: {}\n", "(top)", "format"),
        ("format: fetch-furniture-kinds/1\nkinds: []\n", "(top)", "kinds"),
        (
            "format: fetch-furniture-kinds/1\nkinds:\n  table: {has_top: true, table_like: true}\n",
            "kinds.table",
            "height_m",
        ),
        (
            "format: fetch-furniture-kinds/1\nkinds:\n  table: {has_top: true, table_like: true,"
            " height_m: 0.7, size_m: [1, 0], front: x, against_wall: false}\n",
            "kinds.table",
            "size_m",
        ),
    ],
)
def test_a_broken_kinds_file_names_its_field(tmp_path: Path, text: str, entry: str, field: str):
    path = tmp_path / "kinds.yaml"
    path.write_text(text)
    with pytest.raises(WorldFileError) as err:
        read_kinds(path)
    assert (err.value.entry, err.value.field) == (entry, field)


def test_the_kinds_file_is_commented():
    text = KINDS_FILE.read_text()
    assert text.startswith("#") and "has_top" in text.split("format:")[0]
