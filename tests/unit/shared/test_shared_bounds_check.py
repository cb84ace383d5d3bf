"""The generated bounds checks: every number of a message, nested and in lists, by field."""

from __future__ import annotations

import dataclasses
import math

import pytest

from shared.bounds import MAX_COORD_M, MAX_SPEED_MPS
from shared.bounds_check import checker
from shared.schema import GroundingQuery, Odometry, Pose
from tests.factories import furniture, grounding_query, odometry, rdt_node


def test_an_honest_message_passes():
    assert checker(Odometry)(odometry()) is None


@pytest.mark.parametrize("value", [math.nan, math.inf, -math.inf, MAX_SPEED_MPS * 2])
def test_a_number_out_of_its_bound_is_named(value):
    path, why = checker(Odometry)(dataclasses.replace(odometry(), v_mps=value))
    assert path == "v_mps" and why


def test_nested_lists_and_optionals_give_the_full_path():
    good = furniture()
    bad = dataclasses.replace(good, center_y_m=MAX_COORD_M + 1)
    query = grounding_query(
        [rdt_node()],
        furniture=[good, bad],
        current=None,
        probe_x_m=[0.0, math.nan],
        probe_y_m=[0.0, 0.0],
    )
    path, why = checker(GroundingQuery)(query)
    assert path == "furniture[1].center_y_m" and "outside" in why
    fixed = dataclasses.replace(query, furniture=[good])
    assert checker(GroundingQuery)(fixed)[0] == "probe_x_m[1]"
    moved = dataclasses.replace(
        fixed, probe_x_m=[0.0, 0.0], current=Pose(x_m=math.inf, y_m=0.0, yaw_rad=0.0)
    )
    assert checker(GroundingQuery)(moved) == ("current.x_m", "number is not finite")
    assert checker(GroundingQuery)(dataclasses.replace(moved, current=None)) is None
