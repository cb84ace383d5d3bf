"""The recorder and replay as real processes over a real router on loopback."""

from __future__ import annotations

import os
import signal
import warnings
from collections.abc import Iterator
from pathlib import Path

import pytest
import zenoh
from conftest import Collector, alive_services, start_process, stop_process, wait_for
from rerun.chunk import RrdReader

from services.recorder.raw_samples import read_raw_samples
from services.recorder.rerun_log import Recorder
from shared import keys
from shared.codec import decode, encode
from shared.schema import ErrorEvent, Odometry, RecordingSaved, TrialStart
from shared.world import load_world
from tests.unit.recorder.recorder_samples import GARBAGE, poses, trial_samples

ROBOT = "rec_it"
BLOCK = zenoh.CongestionControl.BLOCK


def publish(session: zenoh.Session, samples: list[tuple[str, bytes]]) -> None:
    for key_expr, payload in samples:
        session.put(key_expr, payload, congestion_control=BLOCK)


def is_error_key(key_expr: str) -> bool:
    return keys.parse(key_expr)[1].startswith(keys.ERROR + "/")


@pytest.fixture()
def recorder(router: str, client: zenoh.Session, tmp_path: Path) -> Iterator[tuple]:
    out_dir = tmp_path / "recordings"
    log = tmp_path / "recorder.log"
    proc = start_process(
        [
            "-m",
            "services.recorder",
            "--router",
            router,
            "--out-dir",
            str(out_dir),
            "--log-level",
            "DEBUG",
        ],
        log,
    )
    try:
        assert wait_for(lambda: "recorder" in alive_services(client), timeout=20), log.read_text()
        yield proc, out_dir, log
    finally:
        stop_process(proc)


def last_row(path: Path, entity: str, component: str) -> list:
    """The value of ``component`` on ``entity`` at the highest ``seq``."""
    best: tuple[int, list] | None = None
    for chunk in RrdReader(path).stream().filter(content=entity):
        batch = chunk.to_record_batch()
        for seq, value in zip(
            batch.column("seq").to_pylist(), batch.column(component).to_pylist(), strict=True
        ):
            if best is None or seq > best[0]:
                best = (seq, value)
    assert best is not None, f"no {component} on {entity}"
    return best[1]


def saved_messages(collector: Collector) -> list[RecordingSaved]:
    return [decode(p, RecordingSaved) for p in collector.on(keys.key(ROBOT, keys.RECORDING))]


def errors(collector: Collector) -> list[ErrorEvent]:
    return [decode(p, ErrorEvent) for p in collector.on(keys.error_key(ROBOT, "recorder"))]


PROBES = f"{keys.ROOT}/rec_probe/"


def drain(client: zenoh.Session, collector: Collector) -> None:
    """Send a marker and wait until it comes back: whatever reached the router before it
    (stray probes, a replay that has exited) has reached the collector too."""
    mark, token = keys.key("rec_probe", "mark"), os.urandom(8)
    client.put(mark, token)
    assert wait_for(lambda: token in collector.on(mark))


def synced_collector(client: zenoh.Session) -> Collector:
    """A ``fetch/**`` collector known to be routed (a probe came back through the router)."""
    collector = Collector(client, keys.everything())
    probe = keys.key("rec_probe", "probe")
    assert wait_for(lambda: (client.put(probe, b"?"), bool(collector.on(probe)))[1])
    drain(client, collector)
    collector.samples.clear()
    return collector


def replayed(collector: Collector) -> list[tuple[str, bytes]]:
    return [(k, p) for k, p in collector.samples if not k.startswith(PROBES)]


def test_recorder_records_trials_and_survives_bad_input(recorder, client: zenoh.Session):
    proc, out_dir, log = recorder
    collector = synced_collector(client)
    try:
        odom = keys.key(ROBOT, keys.ODOM)
        wrong_schema = encode(
            TrialStart(
                robot=ROBOT,
                trial="it1",
                text="not odometry",
                world="two_room_home",
                scenario="fork",
            )
        )
        oversized = b"\x00" * (Odometry.MAX_BYTES + 100)
        trial = trial_samples("it1", robot=ROBOT)  # its garbage odometry is sample 3
        trial[4:4] = [(odom, wrong_schema), (odom, oversized)]
        publish(client, trial)
        assert wait_for(lambda: saved_messages(collector), timeout=20), log.read_text()

        (saved,) = saved_messages(collector)
        path = Path(saved.path)
        assert path == out_dir / f"{ROBOT}-it1-fork.rrd" and saved.trial == "it1"
        assert len(RrdReader(path).store()) > 0  # footer written before the announcement
        raw = read_raw_samples(path)
        assert saved.samples == len(raw)
        assert [(s.key, s.payload) for s in raw if not is_error_key(s.key)] == trial
        chunks = {c.entity_path for c in RrdReader(path).stream()}
        assert {
            "/world/map/walls",
            "/world/map/furniture",
            "/world/robot/trajectory",
            "/language/chunks",
            "/language/rdt",
            "/trial/record",
            "/sensor/snapshot",
        } <= chunks
        (last,) = last_row(path, "/world/robot/trajectory", "LineStrips2D:strips")
        assert last == [pytest.approx([x, y], abs=1e-5) for x, y, _ in poses()]

        assert wait_for(lambda: len(errors(collector)) == 3), log.read_text()
        reports = errors(collector)
        assert [(e.key, e.error, e.trial) for e in reports] == [(odom, "decode_error", "it1")] * 3
        assert "not msgpack" in reports[0].detail and "schema" in reports[1].detail
        assert "exceeds" in reports[2].detail

        # a bad error event is never answered: the next report is for the odometry after it
        publish(client, [(keys.error_key(ROBOT, "somebody"), GARBAGE), (odom, GARBAGE)])
        assert wait_for(lambda: len(errors(collector)) == 4), log.read_text()
        assert errors(collector)[3].key == odom
        assert "recorder" in alive_services(client)
        assert proc.poll() is None

        trial2 = trial_samples("it2", robot=ROBOT, garbage=False)
        publish(client, trial2)
        assert wait_for(lambda: len(saved_messages(collector)) == 2, timeout=20), log.read_text()
        second = saved_messages(collector)[1]
        assert second.trial == "it2"
        assert [(s.key, s.payload) for s in read_raw_samples(second.path)] == trial2
    finally:
        collector.close()

    proc.send_signal(signal.SIGTERM)
    assert proc.wait(15) == 0, log.read_text()
    # late error reports aside, every sample went to its trial's file; the announcements
    # are logged in their trial's file and their echoes not recorded again
    names = sorted(p.name for p in out_dir.iterdir())
    assert names[:2] == [f"{ROBOT}-it1-fork.rrd", f"{ROBOT}-it2-fork.rrd"]
    assert set(names[2:]) <= {f"{ROBOT}-outside_trials.rrd", "rec_probe-outside_trials.rrd"}
    for name in names:
        assert len(RrdReader(out_dir / name).store()) > 0  # closed with a footer
        raw = read_raw_samples(out_dir / name)
        assert all(keys.parse(s.key)[1] != keys.RECORDING for s in raw), name
    assert "Traceback" not in log.read_text()


@pytest.fixture()
def recording(tmp_path: Path) -> tuple[Path, list[tuple[str, bytes]]]:
    """A recording made by the recorder's logic in-process (no recorder on the bus)."""
    samples = trial_samples("rp1", robot=ROBOT)
    samples.insert(5, (keys.key(ROBOT, keys.CMD_VEL), b""))
    recorder = Recorder(tmp_path, load_world())
    for i, (k, p) in enumerate(samples):
        recorder.handle(k, p, wall_s=2000.0 + 0.001 * i)
    recorder.close_all()
    return tmp_path / f"{ROBOT}-rp1-fork.rrd", samples


def run_replay(router: str, path: Path, tmp_path: Path, *extra: str) -> int:
    """Run replay to its end (``--speed 0``); its exit code."""
    proc = start_process(
        ["-m", "services.recorder.replay", str(path), "--speed", "0", "--router", router]
        + ["--namespace", "", *extra],  # the live keys: the collector listens there
        tmp_path / "replay.log",
    )
    try:
        return proc.wait(30)
    finally:
        stop_process(proc)


def test_replay_publishes_every_sample_in_order(
    router: str, client: zenoh.Session, recording, tmp_path: Path
):
    path, samples = recording
    collector = synced_collector(client)
    try:
        assert run_replay(router, path, tmp_path) == 0, (tmp_path / "replay.log").read_text()
        with warnings.catch_warnings():
            warnings.simplefilter("error")  # a closed file has its footer: no legacy warning
            expected = [(s.key, s.payload) for s in read_raw_samples(path)]
        assert expected == samples
        drain(client, collector)  # the replay has exited: all it sent is in
        assert replayed(collector) == expected
    finally:
        collector.close()


def test_replay_only_selected_streams(
    router: str, client: zenoh.Session, recording, tmp_path: Path
):
    path, samples = recording
    collector = synced_collector(client)
    try:
        code = run_replay(router, path, tmp_path, "--only-stream", "odom", "trial/end")
        assert code == 0, (tmp_path / "replay.log").read_text()
        expected = [
            (k, p)
            for k, p in samples
            if k in (keys.key(ROBOT, keys.ODOM), keys.key(ROBOT, keys.TRIAL_END))
        ]
        drain(client, collector)  # the replay has exited: all it sent is in
        assert replayed(collector) == expected
    finally:
        collector.close()


def test_replay_stops_on_sigterm(router: str, recording, tmp_path: Path):
    path, _samples = recording
    proc = start_process(
        ["-m", "services.recorder.replay", str(path), "--speed", "0.0001", "--router", router],
        tmp_path / "replay.log",
    )
    log = tmp_path / "replay.log"
    try:
        assert wait_for(lambda: "replaying 26 samples" in log.read_text(), timeout=20)
    finally:
        code = stop_process(proc)
    assert code == 0, log.read_text()
    assert "replayed 1 of 26 samples" in log.read_text()  # stopped during a 10 s gap


def test_replay_of_a_missing_file_fails_cleanly(router: str, tmp_path: Path):
    assert run_replay(router, tmp_path / "nope.rrd", tmp_path) == 2
    assert "cannot read" in (tmp_path / "replay.log").read_text()
