"""Replay's pure parts: stream selection, pacing, its recorder (no bus, no wall clock)."""

from __future__ import annotations

import argparse
from pathlib import Path

import pytest

from services.recorder.raw_samples import RawSample
from services.recorder.replay import recorder_command, replay, select_streams, trial_records
from shared import keys

ODOM = keys.key("r1", keys.ODOM)
BAD_KEY = "fetch/bad"  # not fetch/<robot>/<stream>: cannot be built with shared.keys


def sample(
    seq: int, wall_s: float, key: str = ODOM, payload: bytes = b"p", size: int = -1
) -> RawSample:
    return RawSample(seq=seq, wall_s=wall_s, key=key, payload=payload, size_bytes=size)


class FakeTime:
    """A clock that only moves when ``wait`` is called."""

    def __init__(self) -> None:
        self.now = 50.0
        self.waits: list[float] = []

    def clock(self) -> float:
        return self.now

    def wait(self, seconds: float) -> bool:
        self.waits.append(seconds)
        self.now += seconds
        return False


def run(samples, speed):
    t, sent = FakeTime(), []
    n = replay(samples, lambda k, p: sent.append((k, p, t.now)), speed, t.wait, t.clock)
    return n, sent, t


def test_pacing_follows_arrival_gaps_divided_by_speed():
    samples = [sample(0, 100.0), sample(1, 100.5), sample(2, 100.5), sample(3, 102.0)]
    n, sent, t = run(samples, speed=2.0)
    assert n == 4
    assert [at - 50.0 for _, _, at in sent] == pytest.approx([0.0, 0.25, 0.25, 1.0])
    assert t.waits == pytest.approx([0.25, 0.75])


def test_speed_zero_never_waits_and_keeps_order():
    samples = [sample(i, 100.0 + i, payload=bytes([i])) for i in range(5)]
    n, sent, t = run(samples, speed=0)
    assert n == 5 and t.waits == []
    assert [p for _, p, _ in sent] == [bytes([i]) for i in range(5)]


def test_backwards_wall_clock_gives_no_wait():
    n, sent, t = run([sample(0, 100.0), sample(1, 99.0), sample(2, 100.1)], speed=1.0)
    assert n == 3 and t.waits == pytest.approx([0.1])


def test_cut_payloads_are_skipped():
    n, sent, _ = run([sample(0, 1.0, size=10), sample(1, 1.0)], speed=0)
    assert n == 1 and sent[0][1] == b"p"


def test_stop_request_ends_replay():
    t = FakeTime()
    sent = []
    n = replay(
        [sample(0, 0.0), sample(1, 5.0), sample(2, 6.0)],
        lambda k, p: sent.append(k),
        1.0,
        lambda s: True,
        t.clock,
    )
    assert n == 1 and len(sent) == 1


def test_select_streams():
    samples = [
        sample(0, 0, ODOM),
        sample(1, 0, keys.error_key("r1", "planner")),
        sample(2, 0, keys.key("r1", keys.TRIAL_START)),
        sample(3, 0, keys.key("r1", "odometer")),
        sample(4, 0, BAD_KEY),
    ]
    assert select_streams(samples, None) == samples
    assert [s.seq for s in select_streams(samples, ["odom"])] == [0]
    assert [s.seq for s in select_streams(samples, ["error", "trial"])] == [1, 2]
    assert [s.seq for s in select_streams(samples, ["trial/start"])] == [2]


def test_trial_records_counts_the_files_a_recorder_closes():
    record = keys.key("r1", keys.TRIAL_RECORD)
    samples = [sample(0, 0, ODOM), sample(1, 0, record), sample(2, 0, record, size=99)]
    assert trial_records(samples) == 1  # a cut record is not replayed


def test_the_replays_recorder_hears_the_namespace_on_the_same_bus(tmp_path):
    args = argparse.Namespace(
        record=tmp_path,
        world="w.yaml",
        homes="h",
        router="tcp/127.0.0.1:17690",
        zenoh_config=None,
        log_level="INFO",
    )
    command = recorder_command(args, "replay")
    assert command[1:3] == ["-m", "services.recorder"]
    pairs = dict(zip(command[3::2], command[4::2], strict=True))
    assert pairs == {
        "--namespace": "replay",
        "--out-dir": str(tmp_path),
        "--world": str(Path("w.yaml").resolve()),  # the recorder runs from the project's folder
        "--homes": str(Path("h").resolve()),
        "--router": "tcp/127.0.0.1:17690",
        "--log-level": "INFO",
    }
