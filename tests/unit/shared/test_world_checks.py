"""The loader's sanity checks: each insane world is refused naming the entry and field."""

from __future__ import annotations

from pathlib import Path

import pytest

from shared.errors import WorldFileError
from shared.world import load_world
from tests.unit.shared.world_samples import sample, write


def refused(tmp_path: Path, data: dict) -> WorldFileError:
    path = write(tmp_path, data)
    with pytest.raises(WorldFileError) as err:
        load_world(path)
    assert err.value.file == str(path) and str(path) in str(err.value)
    return err.value


def test_the_sample_is_sane(tmp_path: Path):
    world = load_world(write(tmp_path, sample()))
    assert [r.id for r in world.rooms] == ["west", "east", "north"]


def test_door_not_on_the_shared_boundary(tmp_path: Path):
    data = sample()
    data["doors"][0]["wall_x_m"] = 3.0  # inside the west room
    err = refused(tmp_path, data)
    assert (err.entry, err.field) == ("doors[0]", "wall_x_m")
    assert "not on a wall of room 'west'" in err.reason


def test_door_on_a_wall_its_rooms_do_not_share(tmp_path: Path):
    data = sample()
    data["doors"][1]["between"] = ["east", "north"]  # y = 4 at x 2..3 is west's wall, not east's
    err = refused(tmp_path, data)
    assert (err.entry, err.field) == ("doors[1]", "wall_y_m")
    assert "'east'" in err.reason


def test_door_narrower_than_the_robot_needs(tmp_path: Path):
    data = sample()
    data["doors"][1]["x_to_m"] = 2.6  # 0.6 m < 0.5 m diameter + 0.2 m
    err = refused(tmp_path, data)
    assert (err.entry, err.field) == ("doors[1]", "x_to_m")
    assert "0.60 m wide" in err.reason and "0.70 m" in err.reason


def test_overlapping_rooms(tmp_path: Path):
    data = sample()
    data["rooms"][1]["polygon_m"] = [[3, 0], [8, 0], [8, 4], [3, 4]]
    err = refused(tmp_path, data)
    assert (err.entry, err.field) == ("rooms[1]", "polygon_m")
    assert "overlaps room 'west'" in err.reason


def test_rooms_side_by_side_in_a_t_do_not_overlap_but_a_t_inside_does(tmp_path: Path):
    data = sample()
    # east is narrower than the wall it shares: still sane (no interior in common)
    data["rooms"][1]["polygon_m"] = [[4, 1], [8, 1], [8, 3], [4, 3]]
    data["furniture"][1]["center_m"] = [6.0, 2.5]
    data["furniture"][1]["size_m"] = [1.0, 0.4]
    data["furniture"][0]["center_m"] = [6.0, 1.5]
    data["furniture"][0]["size_m"] = [1.0, 0.5]
    load_world(write(tmp_path, data))
    # a room whose edges lie on another's edges yet sits inside it
    data = sample()
    data["rooms"].append(
        {"id": "nook", "names": ["nook"], "polygon_m": [[4, 0], [5, 0], [5, 4], [4, 4]]}
    )
    err = refused(tmp_path, data)
    assert (err.entry, err.field) == ("rooms[3]", "polygon_m") and "'east'" in err.reason


def test_furniture_outside_its_room(tmp_path: Path):
    data = sample()
    data["furniture"][0]["center_m"] = [3.8, 2.0]  # straddles the west/east wall
    err = refused(tmp_path, data)
    assert (err.entry, err.field) == ("furniture[0]", "center_m")
    assert "not inside its room 'east'" in err.reason


def test_furniture_inside_an_l_shaped_room_notch_is_outside(tmp_path: Path):
    data = sample()
    # an L-shaped east room: the notch [6,8]x[2,4] is not in it
    data["rooms"][1]["polygon_m"] = [[4, 0], [8, 0], [8, 2], [6, 2], [6, 4], [4, 4]]
    data["furniture"][1]["center_m"] = [5.0, 3.5]
    data["furniture"][1]["size_m"] = [1.0, 0.9]
    data["furniture"][0]["center_m"] = [6.0, 2.0]  # its box pokes into the notch's corner
    err = refused(tmp_path, data)
    assert (err.entry, err.field) == ("furniture[0]", "center_m")


def test_furniture_overlapping_furniture(tmp_path: Path):
    data = sample()
    data["furniture"][1]["center_m"] = [6.0, 2.5]  # onto the table
    err = refused(tmp_path, data)
    assert (err.entry, err.field) == ("furniture[1]", "center_m")
    assert "overlaps furniture 'table'" in err.reason


def test_start_outside_every_room(tmp_path: Path):
    data = sample()
    data["robot"]["start"]["x_m"] = 9.5
    err = refused(tmp_path, data)
    assert (err.entry, err.field) == ("(top).robot", "start")
    assert "outside every room" in err.reason


def test_start_inside_furniture(tmp_path: Path):
    data = sample()
    data["robot"]["start"] = {"x_m": 6.0, "y_m": 1.55, "yaw_rad": 0.0}  # the table's edge
    err = refused(tmp_path, data)
    assert (err.entry, err.field) == ("(top).robot", "start")
    assert "inside furniture 'table'" in err.reason


def test_object_on_furniture_without_a_top(tmp_path: Path):
    data = sample()
    data["scenarios"][0]["on"] = "couch"
    err = refused(tmp_path, data)
    assert (err.entry, err.field) == ("scenarios[0]", "on")
    assert "'couch'" in err.reason and "no top" in err.reason


def test_has_top_given_in_the_file_overrides_the_kind(tmp_path: Path):
    data = sample()
    data["scenarios"][0]["on"] = "couch"
    data["furniture"][1]["has_top"] = True
    world = load_world(write(tmp_path, data))
    assert world.furniture_by_id("couch").has_top
    data["furniture"][0]["has_top"] = False
    data["distractors"][0]["on"] = "table"
    err = refused(tmp_path, data)
    assert (err.entry, err.field) == ("distractors[0]", "on")


def test_object_off_its_furniture_top(tmp_path: Path):
    data = sample()
    data["scenarios"][0]["offset_m"] = [0.6, 0.0]  # the table is 1.0 m wide
    err = refused(tmp_path, data)
    assert (err.entry, err.field) == ("scenarios[0]", "offset_m")
    assert "off the top of 'table'" in err.reason


def test_unknown_kind(tmp_path: Path):
    data = sample()
    data["furniture"][0]["category"] = "harpsichord"
    err = refused(tmp_path, data)
    assert (err.entry, err.field) == ("furniture[0]", "category")
    assert "unknown furniture kind 'harpsichord'" in err.reason


@pytest.mark.parametrize(
    "section,index", [("rooms", 1), ("doors", 1), ("furniture", 1), ("scenarios", 0)]
)
def test_duplicate_ids(tmp_path: Path, section: str, index: int):
    data = sample()
    if section == "scenarios":
        data["scenarios"].append(dict(data["scenarios"][0]))
        index = 1
    else:
        data[section][index]["id"] = data[section][0]["id"]
    err = refused(tmp_path, data)
    assert (err.entry, err.field) == (f"{section}[{index}]", "id")
    assert "duplicate id" in err.reason


def test_room_unreachable_from_the_start(tmp_path: Path):
    data = sample()
    del data["doors"][1]
    err = refused(tmp_path, data)
    assert (err.entry, err.field) == ("rooms[2]", "id")
    assert "'north' cannot be reached" in err.reason and "'west'" in err.reason


@pytest.mark.parametrize(
    "change,field",
    [
        ({"wall_y_m": 4.0}, "wall_x_m"),  # both forms
        ({"x_from_m": 1.0}, "x_from_m"),  # a span field of the other form
        ({"y_to_m": 1.0}, "y_to_m"),  # an empty span
    ],
)
def test_malformed_doors(tmp_path: Path, change: dict, field: str):
    data = sample()
    data["doors"][0].update(change)
    err = refused(tmp_path, data)
    assert (err.entry, err.field) == ("doors[0]", field)


def test_door_without_a_wall(tmp_path: Path):
    data = sample()
    del data["doors"][0]["wall_x_m"]
    err = refused(tmp_path, data)
    assert (err.entry, err.field) == ("doors[0]", "wall_x_m")
    assert "wall_y_m" in err.reason


def test_kinds_section_adds_and_overrides(tmp_path: Path):
    data = sample()
    data["kinds"] = {
        "aquarium": {"has_top": True, "table_like": False, "height_m": 1.0},
        "couch": {"has_top": True},
    }
    data["furniture"][0]["category"] = "aquarium"
    data["scenarios"][0]["on"] = "couch"
    world = load_world(write(tmp_path, data))
    aquarium = world.furniture_by_id("table")
    assert (aquarium.height_m, aquarium.table_like, aquarium.has_top) == (1.0, False, True)
    assert world.kind("couch").has_top and world.kind("couch").height_m == 0.85


@pytest.mark.parametrize(
    "kinds,entry,field",
    [
        ({"aquarium": {"has_top": True, "table_like": False}}, "kinds.aquarium", "height_m"),
        (
            {"aquarium": {"has_top": "yes", "table_like": False, "height_m": 1.0}},
            "kinds.aquarium",
            "has_top",
        ),
        ({"couch": {"colour": "red"}}, "kinds.couch", "colour"),
        (["aquarium"], "(top)", "kinds"),
    ],
)
def test_broken_kinds_section(tmp_path: Path, kinds, entry: str, field: str):
    data = sample()
    data["kinds"] = kinds
    err = refused(tmp_path, data)
    assert (err.entry, err.field) == (entry, field)
