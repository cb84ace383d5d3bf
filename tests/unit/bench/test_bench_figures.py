"""make bench's corpus figures from raw runs: ratios per trial, the recorder's steadiness,
and the mesh's speed targets."""

from __future__ import annotations

from bench.figures import Run, bars, recorder_figures, run_figures
from bench.process_cpu import Status


def rec(i: int, **extra) -> dict:
    base = {"id": f"t{i}", "success": True, "path_length_m": 1.0 + i, "wall_duration_s": 9.0}
    return {**base, "recording": f"r{i}.rrd", "robot": "robot1", **extra}


def test_ratios_are_per_trial_so_a_subset_compares_with_the_whole_run():
    local = Run(
        label="in-process",
        robots=1,
        records=[rec(i) for i in range(4)],
        wall_s=4.0,
        cpu_s={"runner": 4.0},
    )
    mesh = Run(
        label="mesh",
        robots=2,
        records=[rec(0), rec(1)],
        wall_s=3.0,
        cpu_s={"router": 1.0, "planner": 2.0, "recorder": None, "runner": 1.0},
    )
    f = run_figures(mesh, local)
    assert f["wall_ratio"] == 1.5 and f["cpu_ratio"] == 2.0
    assert f["total_cpu_s_per_trial"] == 2.0 and f["cpu_s_per_trial"]["recorder"] is None
    assert f["identical"] == 2 and f["trials_per_s"] == 2 / 3


def run_with_recorder(rss: float, threads: int) -> Run:
    return Run(
        label="x",
        robots=1,
        records=[rec(0)],
        wall_s=1.0,
        cpu_s={},
        recorder=Status(rss_mb=rss, threads=threads),
    )


def test_recorder_after_last_over_after_first_and_threads_constant():
    r = recorder_figures(
        [run_with_recorder(100, 11), run_with_recorder(130, 11), run_with_recorder(105, 11)]
    )
    assert r["rss_ratio"] == 1.05 and r["threads_constant"]
    r = recorder_figures([run_with_recorder(100, 11), run_with_recorder(100, 12)])
    assert not r["threads_constant"]


def test_bars_pass_and_fail_on_their_limits():
    one = {"wall_ratio": 2.1, "robots": 1}
    default = {"wall_ratio": 1.5, "cpu_ratio": 2.4, "robots": 4}
    recorder = {
        "rss_ratio": 1.12,
        "threads_constant": True,
        "after": [{"rss_mb": 1, "threads": 11}] * 3,
    }
    runs = [{"identical": 10, "trials": 10}, {"identical": 9, "trials": 10}]
    got = bars(one, default, recorder, runs)
    assert [b["pass"] for b in got] == [True, True, False, False, True, False]
    assert got[-1]["shown"] == "19/20 over 2 mesh runs"
