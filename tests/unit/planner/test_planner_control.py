"""control.py: turn_to converges and saturates, track follows a path, the path helpers."""

import math

import pytest

from services.planner.control import (
    ARC_MPS,
    K_HEADING,
    SPIN_ABOVE_RAD,
    carrot,
    project,
    remaining_length,
    track,
    turn_to,
)
from shared.geometry import wrap_angle

DT_S = 0.1


def test_turn_to_converges_on_the_goal_by_the_shorter_way():
    for start, goal in ((0.0, 2.5), (3.0, -3.0), (-1.0, -2.9), (0.2, 0.1)):
        yaw, w_max, first = start, 1.2, None
        for _ in range(200):
            w, done = turn_to(yaw, goal, w_max)
            if done:
                break
            first = w if first is None else first
            yaw = wrap_angle(yaw + w * DT_S)
        assert done and abs(wrap_angle(goal - yaw)) < 0.04
        assert first is not None and math.copysign(1, first) == math.copysign(
            1, wrap_angle(goal - start)
        )


def test_turn_to_saturates_at_w_max_and_keeps_a_minimum_rate():
    w, done = turn_to(0.0, 3.0, w_max=0.8)
    assert w == pytest.approx(0.8) and not done
    w, _ = turn_to(0.0, -3.0, w_max=0.8)
    assert w == pytest.approx(-0.8)
    w, _ = turn_to(0.0, 0.06, w_max=0.8)  # K * err = 0.13: raised to the minimum
    assert w == pytest.approx(0.25)
    w, _ = turn_to(0.0, 0.3, w_max=2.0)  # proportional in between
    assert w == pytest.approx(K_HEADING * 0.3)
    assert turn_to(1.0, 1.0 + 0.03, w_max=1.0) == (0.0, True)


def test_project_finds_the_nearest_segment_at_or_after_the_one_given():
    path = [(0.0, 0.0), (2.0, 0.0), (2.0, 2.0), (0.0, 2.0)]
    assert project(path, 1.0, 0.3) == (0, pytest.approx(0.5))
    assert project(path, 2.4, 1.5) == (1, pytest.approx(0.75))
    seg, t = project(path, 1.0, 0.3, from_seg=1)  # the first segment is behind
    assert seg == 1 and t == pytest.approx(0.15)


def test_carrot_runs_ahead_along_the_polyline_and_stops_at_its_end():
    path = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0)]
    assert carrot(path, 0, 0.5, 0.3) == pytest.approx((0.8, 0.0))
    assert carrot(path, 0, 0.5, 1.0) == pytest.approx((1.0, 0.5))  # round the corner
    assert carrot(path, 0, 0.5, 5.0) == (1.0, 1.0)
    assert remaining_length(path, 0, 0.5) == pytest.approx(1.5)


def test_track_follows_a_path_to_its_end():
    path = [(0.0, 0.0), (3.0, 0.0), (3.0, 2.0), (1.0, 3.0)]
    x, y, yaw, seg = 0.0, 0.2, 0.3, 0
    worst = 0.0
    for _ in range(600):
        v, w, seg, left = track(path, seg, x, y, yaw, v_max=0.6, w_max=1.5)
        if left < 0.05:
            break
        assert 0.0 <= v <= 0.6 and abs(w) <= 1.5
        yaw = wrap_angle(yaw + w * DT_S)
        x, y = x + v * math.cos(yaw) * DT_S, y + v * math.sin(yaw) * DT_S
        si, t = project(path, x, y)
        (ax, ay), (bx, by) = path[si], path[si + 1]
        worst = max(worst, math.hypot(ax + t * (bx - ax) - x, ay + t * (by - ay) - y))
    assert left < 0.05 and math.hypot(x - 1.0, y - 3.0) < 0.1
    assert worst < 0.35  # it stays near the path round both corners


def test_track_turns_in_place_on_a_large_heading_error_or_when_tight():
    path = [(0.0, 0.0), (0.0, 3.0)]  # the path runs north; the robot faces east
    v, w, _, _ = track(path, 0, 0.0, 0.0, 0.0, v_max=0.6, w_max=1.0)
    assert v == 0.0 and w == pytest.approx(1.0)
    v, w, _, _ = track(path, 0, 0.0, 0.0, 0.0, v_max=0.6, w_max=1.0, open_space=True)
    assert v == ARC_MPS and w > 0  # a walking-pace arc in open space
    yaw = math.pi / 2 - (SPIN_ABOVE_RAD - 0.2)  # moderate error: drives and turns at once
    v, w, _, _ = track(path, 0, 0.0, 0.0, yaw, v_max=0.6, w_max=1.0)
    assert v > 0 and w > 0
    v, _, _, _ = track(path, 0, 0.0, 0.0, yaw, v_max=0.6, w_max=1.0, tight=True)
    assert v == 0.0  # near obstacles: on the spot first


def test_track_slows_down_approaching_the_end_and_stops_there():
    path = [(0.0, 0.0), (2.0, 0.0)]
    v, w, _, left = track(path, 0, 2.0 - 1e-7, 0.0, 0.0, 0.6, 1.0)
    assert (v, w) == (0.0, 0.0) and left == pytest.approx(0.0, abs=1e-6)
    far = track(path, 0, 0.0, 0.0, 0.0, 0.6, 1.0)[0]
    near = track(path, 0, 1.85, 0.0, 0.0, 0.6, 1.0)[0]
    assert far == pytest.approx(0.6) and near == pytest.approx(0.25 + 0.9 * 0.15)  # 0.15 m left


def test_track_exactly_at_the_end_of_the_path_stands_still():
    assert track([(0.0, 0.0), (2.0, 0.0)], 0, 2.0, 0.0, 0.0, 0.6, 1.0)[:2] == (0.0, 0.0)
