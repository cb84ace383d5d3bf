"""The oracle's visibility rule on the two-room home and on small hand-built worlds."""

from __future__ import annotations

import dataclasses
import math
import random

import numpy as np
import pytest

from services.perception import visibility as vis
from services.perception.visibility import (
    FURNITURE_VISIBLE_FRACTION,
    Scene,
    perceive,
    scene_for,
    top_samples,
)
from shared.geometry import Box, segments_intersect, wrap_angle
from shared.world import (
    Furniture,
    Placement,
    RobotSpec,
    Room,
    Scenario,
    SensorSpec,
    World,
    load_world,
)

EAST, NORTH, WEST, SOUTH = 0.0, math.pi / 2, math.pi, -math.pi / 2


@pytest.fixture(scope="module")
def world() -> World:
    return load_world()


def furniture_ids(world: World, scenario: str, x: float, y: float, yaw: float) -> list[str]:
    return [f.id for f in perceive(world, scenario, x, y, yaw)[0]]


def object_names(world: World, scenario: str, x: float, y: float, yaw: float) -> list[str]:
    return [o.name for o in perceive(world, scenario, x, y, yaw)[1]]


# --- small worlds: the robot at the origin facing east ------------------------------------


def box(fid: str, x0: float, x1: float, y0: float, y1: float, height: float) -> Furniture:
    return Furniture(
        id=fid,
        room="room",
        category=fid,
        names=(fid,),
        center_m=((x0 + x1) / 2, (y0 + y1) / 2),
        size_m=(x1 - x0, y1 - y0),
        front_yaw_rad=0.0,
        height_m=height,
        table_like=True,
    )


def tiny_world(
    furniture: list[Furniture],
    target: Placement,
    distractors: tuple[Placement, ...] = (),
    walls: tuple = (),
) -> World:
    sensor = SensorSpec(
        model="Kinect",
        height_m=1.0,
        horizontal_fov_deg=57.0,
        vertical_fov_deg=43.0,
        min_range_m=0.8,
        max_range_m=4.0,
        furniture_recognition_range_m=4.0,
        small_object_recognition_range_m=2.5,
    )
    robot = RobotSpec(
        model="p3dx",
        radius_m=0.25,
        start_x_m=0.0,
        start_y_m=0.0,
        start_yaw_rad=0.0,
        max_linear_speed_mps=0.5,
        max_angular_speed_radps=1.0,
        sensor=sensor,
    )
    room = Room(
        id="room", names=("room",), polygon_m=((-1.0, -4.0), (6.0, -4.0), (6.0, 4.0), (-1.0, 4.0))
    )
    return World(
        name="tiny",
        robot=robot,
        rooms=(room,),
        doors=(),
        walls=walls,
        furniture=tuple(furniture),
        scenarios=(Scenario(id="s", target=target),),
        distractors=distractors,
    )


def on(
    obj: str, furniture: str, height: float, offset: tuple[float, float] = (0.0, 0.0)
) -> Placement:
    return Placement(
        object=obj, on=furniture, offset_m=offset, object_height_m=height, names=(obj,)
    )


def stand_at(x: float, y: float, height: float) -> Furniture:
    """A 0.3 m square stand centred on (x, y)."""
    return box("stand", x - 0.15, x + 0.15, y - 0.15, y + 0.15, height)


# --- the two-room home ---------------------------------------------------------------------


def test_start_pose_sees_nothing_through_walls(world: World) -> None:
    for yaw in (EAST, NORTH, WEST, SOUTH):
        assert perceive(world, "fork", 6.0, 0.6, yaw) == ([], []), yaw
    # the same sight lines without walls do reach furniture: the walls are what hide it
    open_plan = dataclasses.replace(world, walls=())
    assert "coffee_table" in furniture_ids(open_plan, "fork", 6.0, 0.6, EAST)
    assert "dresser" in furniture_ids(open_plan, "fork", 6.0, 0.6, WEST)


def test_living_room_doorway_facing_east_sees_the_couch_back(world: World) -> None:
    furniture, _ = perceive(world, "fork", 7.0, 4.5, EAST)
    couch = next(f for f in furniture if f.id == "couch")
    assert couch.bearing_rad == pytest.approx(math.atan2(2.9 - 4.5, 9.8 - 7.0))  # right: < 0
    assert couch.range_m == pytest.approx(math.hypot(2.8, 1.6))
    assert couch.names == ["couch", "sofa"] and not couch.table_like
    # a top that holds objects comes from the furniture's kind: a couch has none, a table has
    assert not couch.has_top
    tables = [f for f in furniture if f.table_like]
    assert tables and all(f.has_top for f in tables)
    # the couch back faces the doorway (its seating side faces south)
    assert couch.front_yaw_rad == pytest.approx(SOUTH)


def test_furniture_needs_the_fraction_of_its_samples_in_view(world: World) -> None:
    view = scene_for(world, "fork").view(7.0, 4.5, EAST)
    armchair = [f.id for f in world.furniture].index("armchair")
    assert 0.0 < view.furniture_fraction[armchair] < FURNITURE_VISIBLE_FRACTION
    assert "armchair" not in furniture_ids(world, "fork", 7.0, 4.5, EAST)


def test_fork_in_view_north_of_the_sofa_table_facing_south(world: World) -> None:
    x, y = 10.1, 3.65 + 1.3
    _, objects = perceive(world, "fork", x, y, SOUTH)
    fork = next(o for o in objects if o.name == "fork")
    assert (fork.x_m, fork.y_m, fork.z_m) == pytest.approx((10.1, 3.65, 0.78))
    assert fork.range_m == pytest.approx(1.3)
    assert fork.bearing_rad == pytest.approx(0.0, abs=1e-9)
    assert "sofa_table" in furniture_ids(world, "fork", x, y, SOUTH)
    assert "fork" not in object_names(world, "fork", x, y, NORTH)  # behind the robot
    # the couch back hides the remote control on the low coffee table beyond it
    assert "remote control" not in object_names(world, "fork", x, y, SOUTH)


def test_tall_bookshelf_is_perceived_from_below_its_top(world: World) -> None:
    assert "bookshelf" in furniture_ids(world, "fork", 9.5, 5.0, NORTH)


def test_target_object_follows_the_scenario(world: World) -> None:
    pose = (10.1, 4.95, SOUTH)
    assert "fork" in object_names(world, "fork", *pose)
    assert "fork" not in object_names(world, "mug", *pose)
    with pytest.raises(KeyError):
        perceive(world, "no_such_scenario", *pose)


# --- 2.5-D occlusion -------------------------------------------------------------------------


def test_couch_back_hides_a_mug_but_an_empty_room_does_not() -> None:
    mug = on("mug", "table", 0.1)
    couch = box("couch", 1.2, 1.8, -0.5, 0.5, 0.85)
    table = box("table", 1.9, 2.3, -0.2, 0.2, 0.5)
    assert object_names(tiny_world([couch, table], mug), "s", 0.0, 0.0, EAST) == []
    assert object_names(tiny_world([table], mug), "s", 0.0, 0.0, EAST) == ["mug"]


def test_low_coffee_table_does_not_hide_a_lamp_behind_it() -> None:
    lamp = on("lamp", "nightstand", 0.45)
    coffee = box("coffee_table", 1.0, 2.0, -0.3, 0.3, 0.45)
    night = box("nightstand", 2.2, 2.6, -0.2, 0.2, 0.6)
    assert object_names(tiny_world([coffee, night], lamp), "s", 0.0, 0.0, EAST) == ["lamp"]
    # a tall cabinet in the same place hides it
    cabinet = dataclasses.replace(coffee, id="cabinet", height_m=1.5)
    assert object_names(tiny_world([cabinet, night], lamp), "s", 0.0, 0.0, EAST) == []


def test_top_point_alone_makes_an_object_perceived() -> None:
    # the mid-height point of a tall statue is under the sight line of a screen, its top is not
    statue = on("statue", "table", 0.5)
    screen = box("screen", 1.4, 1.5, -0.5, 0.5, 0.95)
    table = box("table", 1.9, 2.3, -0.2, 0.2, 0.5)
    assert object_names(tiny_world([screen, table], statue), "s", 0.0, 0.0, EAST) == ["statue"]
    short = on("statue", "table", 0.2)
    assert object_names(tiny_world([screen, table], short), "s", 0.0, 0.0, EAST) == []


def test_wall_hides_and_door_gap_lets_through() -> None:
    mug = on("mug", "stand", 0.1)
    stand = stand_at(2.0, 0.0, 0.9)
    wall = (((1.0, -2.0), (1.0, 2.0)),)
    door = (((1.0, -2.0), (1.0, -0.5)), ((1.0, 0.5), (1.0, 2.0)))
    assert object_names(tiny_world([stand], mug, walls=wall), "s", 0.0, 0.0, EAST) == []
    assert furniture_ids(tiny_world([stand], mug, walls=wall), "s", 0.0, 0.0, EAST) == []
    assert object_names(tiny_world([stand], mug, walls=door), "s", 0.0, 0.0, EAST) == ["mug"]
    assert furniture_ids(tiny_world([stand], mug, walls=door), "s", 0.0, 0.0, EAST) == ["stand"]


# --- cone and ranges ----------------------------------------------------------------------------


def test_min_range_object_half_a_metre_away_is_not_perceived() -> None:
    mug = on("mug", "stand", 0.1)
    assert object_names(tiny_world([stand_at(0.5, 0.0, 0.9)], mug), "s", 0, 0, EAST) == []
    assert object_names(tiny_world([stand_at(1.5, 0.0, 0.9)], mug), "s", 0, 0, EAST) == ["mug"]


def test_small_object_range_is_shorter_than_furniture_range() -> None:
    mug = on("mug", "stand", 0.1)
    w = tiny_world([stand_at(3.0, 0.0, 0.9)], mug)
    assert furniture_ids(w, "s", 0.0, 0.0, EAST) == ["stand"]
    assert object_names(w, "s", 0.0, 0.0, EAST) == []
    w = tiny_world([stand_at(4.3, 0.0, 0.9)], mug)
    assert furniture_ids(w, "s", 0.0, 0.0, EAST) == []


@pytest.mark.parametrize(
    ("bearing_deg", "seen"), [(40.0, False), (-40.0, False), (20.0, True), (-20.0, True)]
)
def test_horizontal_fov(bearing_deg: float, seen: bool) -> None:
    a = math.radians(bearing_deg)
    mug = on("mug", "stand", 0.1)
    w = tiny_world([stand_at(2.0 * math.cos(a), 2.0 * math.sin(a), 0.9)], mug)
    _, objects = perceive(w, "s", 0.0, 0.0, EAST)
    assert [o.name for o in objects] == (["mug"] if seen else [])
    if seen:  # bearings are relative to the heading, + to the left
        assert objects[0].bearing_rad == pytest.approx(a)
        assert objects[0].range_m == pytest.approx(2.0)


def test_vertical_fov() -> None:
    cup = on("cup", "stand", 0.05)
    # on a 30 cm stand 1.0 m away the cup is ~34 deg below the axis (> 21.5); 2.0 m away ~19
    assert object_names(tiny_world([stand_at(1.0, 0.0, 0.3)], cup), "s", 0, 0, EAST) == []
    assert object_names(tiny_world([stand_at(2.0, 0.0, 0.3)], cup), "s", 0, 0, EAST) == ["cup"]


# --- samples, caching, and the vectorised rule against a scalar reference ------------------------


def test_top_samples_grid() -> None:
    pts = top_samples(9.8, 3.65, 1.4, 0.4, 0.75)
    xs, ys = np.unique(pts[:, 0]), np.unique(pts[:, 1])
    assert np.allclose(pts[:, 2], 0.75)
    assert xs.min() == pytest.approx(9.8 - 0.7 + vis.SAMPLE_INSET_M)
    assert ys.max() == pytest.approx(3.65 + 0.2 - vis.SAMPLE_INSET_M)
    assert np.all(np.abs(np.diff(xs) - vis.SAMPLE_SPACING_M) < 0.01)
    assert len(pts) == len(xs) * len(ys)


def test_scene_is_built_once_per_world_and_scenario(world: World) -> None:
    assert scene_for(world, "fork") is scene_for(world, "fork")
    assert scene_for(world, "mug") is not scene_for(world, "fork")
    other = load_world()
    assert scene_for(other, "fork") is not scene_for(world, "fork")


def reference_in_view(scene: Scene, x: float, y: float, yaw: float) -> np.ndarray:
    """The rule point by point with shared.geometry: slow and obviously right."""
    w, s = scene.world, scene.world.robot.sensor
    h = s.height_m
    out = []
    for (px, py, pz), reach, owner in zip(scene.points, scene.reach, scene.owner, strict=True):
        horiz, dz = math.hypot(px - x, py - y), pz - h
        ok = (
            abs(wrap_angle(math.atan2(py - y, px - x) - yaw))
            <= math.radians(s.horizontal_fov_deg) / 2 + 1e-9
            and abs(math.atan2(dz, horiz)) <= math.radians(s.vertical_fov_deg) / 2 + 1e-9
            and s.min_range_m <= math.hypot(horiz, dz) <= reach
        )
        if ok and any(segments_intersect((x, y), (px, py), a, b) for a, b in w.walls):
            ok = False
        for i, f in enumerate(w.furniture):
            if not ok or i == owner:
                continue
            hit = Box.from_center(*f.center_m, *f.size_m).segment_interval((x, y), (px, py))
            if hit is not None:
                z0, z1 = (h + t * dz for t in hit)
                ok = min(z0, z1) >= f.height_m - 1e-6
        out.append(ok)
    return np.array(out)


def test_vectorised_rule_matches_the_scalar_reference(world: World) -> None:
    rng = random.Random(7)
    scene = scene_for(world, "fork")
    poses = [(7.0, 4.5, EAST), (10.1, 4.95, SOUTH), (6.0, 0.6, EAST), (4.6, 6.0, WEST)]
    poses += [
        (rng.uniform(0.3, 11.7), rng.uniform(0.3, 7.7), rng.uniform(-math.pi, math.pi))
        for _ in range(25)
    ]
    seen_any = 0
    for pose in poses:
        fast = scene.in_view(*pose)
        assert np.array_equal(fast, reference_in_view(scene, *pose)), pose
        seen_any += int(fast.any())
    assert seen_any >= 10  # the comparison covered poses that see something
