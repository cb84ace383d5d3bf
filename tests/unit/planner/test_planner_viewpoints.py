"""Where the robot can stand to see a furniture top, and stepping back to see one."""

import math

import pytest

from services.experiment.inprocess import run_local
from services.planner.viewpoints import sees_top, viewpoints
from shared.geometry import Box
from shared.world import load_world

WORLD = load_world()
SENSOR = WORLD.robot.sensor
NIGHTSTAND = WORLD.furniture_by_id("nightstand_north")
TOP = NIGHTSTAND.box  # 0.45 m square, 0.6 m high, at (0.3, 5.15) by the west wall
WALLS = list(WORLD.walls)


def test_a_top_is_seen_from_a_good_distance_not_from_too_close_or_too_far():
    h = NIGHTSTAND.height_m
    # 1 m from the sensor, a 0.6 m top is below the vertical field of view
    assert not sees_top((1.2, 5.15), TOP, h, SENSOR, WALLS, [])
    assert sees_top((1.8, 5.15), TOP, h, SENSOR, WALLS, [])
    # beyond small-object recognition range (2.5 m) for the top's far corner
    assert not sees_top((2.9, 5.15), TOP, h, SENSOR, WALLS, [])
    # a taller item in between hides it
    cabinet = (Box(1.0, 4.9, 1.3, 5.4), 1.5)
    assert not sees_top((1.8, 5.15), TOP, h, SENSOR, WALLS, [cabinet])


def test_every_offered_viewpoint_is_in_range_and_clear():
    spots = viewpoints(TOP, NIGHTSTAND.height_m, SENSOR, WALLS, [])
    assert spots
    for (x, y), r in spots:
        assert math.hypot(x - 0.3, y - 5.15) == pytest.approx(r)
        assert r <= SENSOR.small_object_recognition_range_m


def test_the_robot_steps_back_rather_than_turning_around():
    # the route ends close to the mug's nightstand, facing it: one step back shows its top
    text = "Take the door on the left. Go straight, then take a left and you'll find the mug"
    text += " on the table next to the bed."
    trial = run_local(WORLD, "mug", text, "verified")
    assert trial.success and trial.target_furniture == "nightstand_north"
    backwards = [o for o in trial.odometry if o.v_mps < -0.1]
    assert backwards, "no step back"
    turned = sum(
        abs(b.yaw_rad - a.yaw_rad) > 0.05
        for a, b in zip(trial.odometry, trial.odometry[1:], strict=False)
    )
    assert turned < 0.15 * len(trial.odometry)
