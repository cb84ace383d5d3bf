"""The sight rule for many poses at once is the rule for each pose alone."""

from __future__ import annotations

import random

import numpy as np

from services.perception.visibility import Scene
from shared.world import load_world


def test_many_poses_at_once_see_what_each_pose_sees():
    world = load_world()
    scene = Scene(world, world.scenarios[0].id)
    rng = random.Random(3)
    poses = np.array(
        [[rng.uniform(0.2, 12.0), rng.uniform(0.2, 9.0), rng.uniform(-3.1, 3.1)] for _ in range(40)]
    )
    many = scene.sight.in_view_from(scene.points, scene.reach, poses, scene.owner)
    for row, (x, y, yaw) in zip(many, poses, strict=True):
        assert (row == scene.sight.in_view(scene.points, scene.reach, x, y, yaw, scene.owner)).all()
    assert many.any() and not many.all()  # some of the home is seen, not all of it
