"""Records compared across buses and runs: minus the wall time, the recording and the robot."""

from __future__ import annotations

from services.experiment.parity import comparable, identical


def rec(i: int, **extra) -> dict:
    base = {"id": f"t{i}", "success": True, "path_length_m": 1.0 + i, "wall_duration_s": 9.0}
    return {**base, "recording": f"r{i}.rrd", "robot": "robot1", **extra}


def test_records_compare_without_wall_time_recording_and_robot():
    ref = [rec(0), rec(1), rec(2)]
    mesh = [
        rec(0, wall_duration_s=1.0, robot="robot3", recording="x.rrd"),
        rec(1, path_length_m=5.0),  # a real difference
        rec(2),
    ]
    assert identical(mesh, ref) == 2
    assert identical([rec(9)], ref) == 0  # no reference record: not identical
    assert comparable(rec(0)) == {"id": "t0", "success": True, "path_length_m": 1.0}
