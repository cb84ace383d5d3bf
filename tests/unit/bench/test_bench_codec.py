"""The codec benchmark measures the messages of a real trial (figures, not asserted times)."""

from __future__ import annotations

from bench import bench_codec


def test_every_per_tick_stream_of_a_trial_is_measured():
    figures = bench_codec.main(["--repeat", "5"])
    for stream in ("odom", "percepts", "cmd_vel", "chunks", "rdt"):
        row = figures[stream]
        assert row["bytes"] > 0
        assert row["decode_us"] > 0 and row["encode_us"] > 0 and row["plain_msgpack_us"] > 0
