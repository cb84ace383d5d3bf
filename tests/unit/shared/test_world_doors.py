"""Doors in any wall: both forms of a door, the World's door lookups, walls derived from
rooms and doors (the planner goes through doors, never through walls), entry poses."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from shared.errors import UnknownDoor, UnknownKind, UnknownRoom
from shared.geometry import segments_intersect
from shared.occupancy import world_grid
from shared.schema import Pose
from shared.world import DEFAULT_WORLD, ENTRY_DEPTH_M, derive_walls, load_world
from tests.unit.shared.world_samples import sample, write

ROOT = Path(__file__).resolve().parents[3]
HOMES = sorted((ROOT / "scenarios" / "homes").glob("*.yaml"))


@pytest.fixture()
def world(tmp_path: Path):
    return load_world(write(tmp_path, sample()))


def test_legacy_and_new_door_forms(world):
    ns, ew = world.door("d_east"), world.door("d_north")
    assert (ns.axis, ns.wall_m, ns.span_m) == ("x", 4.0, (1.5, 2.5))
    assert (ns.a, ns.b, ns.center, ns.width_m) == ((4.0, 1.5), (4.0, 2.5), (4.0, 2.0), 1.0)
    assert (ns.wall_x_m, ns.y_from_m, ns.y_to_m) == (4.0, 1.5, 2.5)  # the legacy fields
    assert (ew.axis, ew.wall_m, ew.span_m) == ("y", 4.0, (2.0, 3.0))
    assert (ew.a, ew.b, ew.center, ew.width_m) == ((2.0, 4.0), (3.0, 4.0), (2.5, 4.0), 1.0)
    with pytest.raises(AttributeError, match="east-west wall"):
        _ = ew.wall_x_m
    assert ns.other("west") == "east" and ns.other("east") == "west"
    with pytest.raises(UnknownRoom):
        ns.other("north")


def test_the_paper_home_keeps_its_doors_and_walls():
    world = load_world(DEFAULT_WORLD)
    assert [(d.axis, d.wall_m, d.span_m) for d in world.doors] == [
        ("x", 5.0, (5.5, 6.5)),
        ("x", 7.0, (4.0, 5.0)),
    ]
    # the file lists its walls; deriving them from rooms and doors gives the same ones
    assert sorted(derive_walls(world.rooms, world.doors)) == sorted(world.walls)


def test_door_lookups(world):
    assert [d.id for d in world.doors_of("west")] == ["d_east", "d_north"]
    assert world.door_of("west").id == "d_east" and world.door_of("north").id == "d_north"
    assert world.door_between("north", "west").id == "d_north"
    assert world.door_between("north", "east") is None
    assert world.start_room().id == "west"
    with pytest.raises(UnknownDoor):
        world.door("front_door")
    with pytest.raises(UnknownRoom):
        world.doors_of("attic")
    with pytest.raises(UnknownDoor):
        world.entry_pose("east", "d_north")  # not a door of the east room
    assert world.kind("fridge").has_top is False
    with pytest.raises(UnknownKind):
        world.kind("harpsichord")


@pytest.mark.parametrize(
    "room,door,pose",
    [
        ("east", "d_east", (4.0 + ENTRY_DEPTH_M, 2.0, 0.0)),  # faces east
        ("west", "d_east", (4.0 - ENTRY_DEPTH_M, 2.0, math.pi)),  # faces west
        ("north", "d_north", (2.5, 4.0 + ENTRY_DEPTH_M, math.pi / 2)),  # faces north
        ("west", "d_north", (2.5, 4.0 - ENTRY_DEPTH_M, -math.pi / 2)),  # faces south
    ],
)
def test_entry_pose_faces_into_the_room_through_each_wall_orientation(world, room, door, pose):
    p = world.entry_pose(room, door)
    assert (p.x_m, p.y_m, p.yaw_rad) == pytest.approx(pose)
    assert math.isclose(world.inward_yaw(world.door(door), room), pose[2])
    assert world.room_at(p.x_m, p.y_m).id == room


def test_entry_pose_defaults_to_the_first_door(world):
    assert world.entry_pose("west") == world.entry_pose("west", "d_east")


def test_a_rooms_regions_are_said_from_its_door(world):
    """A robot that walked in keeps its pose; one that started inside, anywhere and facing
    anywhere, takes the entry pose of the room's door nearest to it."""
    walked_in = Pose(x_m=4.0 - ENTRY_DEPTH_M + 0.2, y_m=2.1, yaw_rad=math.pi - 0.1)
    assert world.doorway_view("west", walked_in) == walked_in
    by_north_door = Pose(x_m=1.0, y_m=3.0, yaw_rad=0.3)  # in the west room, off any entry
    assert world.doorway_view("west", by_north_door) == world.entry_pose("west", "d_north")
    by_east_door = Pose(x_m=3.5, y_m=1.0, yaw_rad=-2.0)
    assert world.doorway_view("west", by_east_door) == world.entry_pose("west", "d_east")


@pytest.mark.parametrize("path", HOMES, ids=lambda p: p.stem)
def test_every_entry_pose_of_a_home_is_in_its_room_facing_in_and_clear(path: Path):
    world = load_world(path)
    for room in world.rooms:
        for door in world.doors_of(room.id):
            p = world.entry_pose(room.id, door.id)
            assert room.contains(p.x_m, p.y_m), (room.id, door.id)
            # a step ahead stays in the room; a step back past the door is in the other room
            ahead = (p.x_m + 0.3 * math.cos(p.yaw_rad), p.y_m + 0.3 * math.sin(p.yaw_rad))
            back = ENTRY_DEPTH_M + 0.2
            behind = (p.x_m - back * math.cos(p.yaw_rad), p.y_m - back * math.sin(p.yaw_rad))
            assert room.contains(*ahead)
            assert world.room_at(*behind).id == door.other(room.id), (room.id, door.id)
            for f in world.furniture:
                assert f.box.distance(p.x_m, p.y_m) >= world.robot.radius_m, (door.id, f.id)


def _crossings(path, axis: str, at: float) -> list[float]:
    """Where a polyline crosses the line x = at (axis "x") or y = at (axis "y")."""
    i, j = (0, 1) if axis == "x" else (1, 0)
    out = []
    for p, q in zip(path, path[1:], strict=False):
        if (p[i] - at) * (q[i] - at) < 0:
            t = (at - p[i]) / (q[i] - p[i])
            out.append(p[j] + t * (q[j] - p[j]))
    return out


@pytest.mark.parametrize(
    "goal,door",
    [((6.5, 0.8), "d_east"), ((1.0, 6.0), "d_north")],
)
def test_derived_walls_block_the_planner_except_at_doors(world, goal, door):
    assert world.walls  # the sample file gives none: these are derived
    grid = world_grid(world, inflation_m=0.35)
    d = world.door(door)
    assert grid.free(*d.center)
    assert not grid.free(*((d.wall_m, 0.5) if d.axis == "x" else (0.5, d.wall_m)))
    start = (world.robot.start_x_m, world.robot.start_y_m)
    path = grid.plan(start, goal)
    assert path is not None
    cross = _crossings(path, d.axis, d.wall_m)
    assert cross and all(d.span_m[0] < c < d.span_m[1] for c in cross), cross
    for p, q in zip(path, path[1:], strict=False):
        assert not any(segments_intersect(p, q, a, b) for a, b in world.walls)


@pytest.mark.parametrize("path", HOMES, ids=lambda p: p.stem)
def test_the_planner_reaches_every_room_of_a_home_through_its_doors(path: Path):
    world = load_world(path)
    grid = world_grid(world, inflation_m=0.35)
    start = (world.robot.start_x_m, world.robot.start_y_m)
    for room in world.rooms:
        for door in world.doors_of(room.id):
            goal = world.entry_pose(room.id, door.id)
            route = grid.plan(start, (goal.x_m, goal.y_m))
            assert route is not None, (room.id, door.id)
            for p, q in zip(route, route[1:], strict=False):
                assert not any(segments_intersect(p, q, a, b) for a, b in world.walls)
