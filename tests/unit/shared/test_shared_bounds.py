"""Bounds on meaning (shared/bounds.py, used by the codec) and the one-trial-per-robot guard
(shared/trial_guard.py)."""

from __future__ import annotations

import msgpack
import pytest

from shared import bounds
from shared.codec import decode, encode, to_dict
from shared.errors import DecodeError, OutOfBounds
from shared.schema import GroundingQuery, Odometry, Pose, Status, TrialEnd, TrialRecord
from shared.trial_guard import TrialGuard
from shared.world import load_world
from tests.factories import grounding_query, odometry

KEY = "fetch/r1/odom"


def with_field(msg, **fields) -> bytes:
    data = to_dict(msg)
    data.update(fields)
    return msgpack.packb(data, use_bin_type=True)


@pytest.mark.parametrize(
    ("field", "value"),
    [("x_m", 1e308), ("x_m", -1e6), ("v_mps", 1e3), ("tick", -1), ("contacts", -3),
     ("stamp_s", -0.5), ("yaw_rad", 1e9)],
)  # fmt: skip
def test_a_number_out_of_its_fields_bound_is_refused_by_the_codec(field, value):
    with pytest.raises(DecodeError) as exc:
        decode(with_field(odometry(tick=3), **{field: value}), Odometry, KEY)
    assert exc.value.field == field and "outside" in exc.value.reason


def test_honest_numbers_pass_and_nested_fields_are_named():
    assert decode(encode(odometry(tick=3, x_m=12.5)), Odometry, KEY).x_m == 12.5
    q = grounding_query(
        robot="r1", trial="t", world="w", room="r", entry=Pose(x_m=1.0, y_m=2.0, yaw_rad=0.0),
        probe_x_m=[1.0, 5e3], probe_y_m=[1.0, 1.0],
    )  # fmt: skip
    with pytest.raises(DecodeError, match=r"probe_x_m\[1\]"):
        decode(encode(q), GroundingQuery, "fetch/r1/ground")


def test_a_trial_status_must_be_one_of_the_enumeration():
    end = TrialEnd(robot="r1", trial="t", status="i win", message="")
    with pytest.raises(DecodeError, match="not a trial status"):
        decode(encode(end), TrialEnd, "fetch/r1/trial/end")
    ok = TrialEnd(robot="r1", trial="t", status=Status.ABORTED, message="")
    assert decode(encode(ok), TrialEnd, "k").status == Status.ABORTED


def test_a_record_is_bounded_like_any_message():
    fields = {f: 0.0 for f in ("path_length_m", "spin_pct", "stop_pct", "sim_duration_s")}
    rec = TrialRecord(
        robot="r1", trial="t", id="a", world="w", scenario="s", text="x", mode="paper",
        status=Status.SUCCEEDED, message="", success=True, wall_duration_s=1.0,
        final_pose=Pose(x_m=0.0, y_m=0.0, yaw_rad=0.0), target_room="", target_furniture="",
        objects_in_view=[], contacts=0, **fields,
    )  # fmt: skip
    with pytest.raises(DecodeError, match="path_length_m"):
        decode(with_field(rec, path_length_m=2.8e6), TrialRecord, "k")


def test_poses_and_footprints_on_the_homes_map():
    world = load_world()
    box = bounds.world_extent(world)
    bounds.check_pose(world, (box.xmin + box.xmax) / 2, (box.ymin + box.ymax) / 2)
    with pytest.raises(OutOfBounds, match="off the map"):
        bounds.check_pose(world, box.xmax + 5.0, box.ymin)
    with pytest.raises(OutOfBounds, match="larger than the home"):
        bounds.check_footprint(world, 5.0, 3.0, 110.0, 1.0, "furniture[0]")


def test_robot_lists():
    assert bounds.robot_list("3") == {"robot1", "robot2", "robot3"}
    assert bounds.robot_list("robot1, kitchen") == {"robot1", "kitchen"}
    assert bounds.robot_list("") is None and bounds.robot_list(None) is None
    with pytest.raises(ValueError):
        bounds.robot_list("Robot/1")
    with pytest.raises(ValueError):
        bounds.robot_list("0")


def test_one_trial_per_robot_and_no_replayed_start():
    g = TrialGuard()
    assert g.refusal("r1", "a") == ""
    g.start("r1", "a")
    assert "busy" in g.refusal("r1", "b") and "already running" in g.refusal("r1", "a")
    assert g.refusal("r2", "b") == ""  # another robot is free
    assert not g.end("r1", "b") and g.running("r1", "a")  # another trial's end: not ours
    assert g.end("r1", "a") and not g.running("r1", "a")
    assert g.refusal("r1", "b") == "" and "already run" in g.refusal("r1", "a")
    assert not g.end("r1", "c")  # an end of a trial not started bars nothing
    assert g.refusal("r1", "c") == ""
    assert g.refusal("r2", "a") == ""  # trial ids are per robot


def test_a_histogram_raster_is_bounded():
    from services.reasoner.force_histogram import MAX_RASTER_PX, footprint_raster

    footprint_raster([(0, 0, 1, 1)], (0, 0), (100, 100), 0.05)
    with pytest.raises(OutOfBounds, match="exceeds"):
        footprint_raster([(0, 0, 1, 1)], (0, 0), (MAX_RASTER_PX // 100 + 1, 100), 0.05)
