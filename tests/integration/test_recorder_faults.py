"""The recorder under faults: killed mid-trial (SIGKILL), and many fake robot names.

- A recorder killed with SIGKILL while a trial streams in leaves a file whose samples are
  the trial's, in order, up to about the last 0.2 s before the kill; ``rerun rrd verify``
  refuses it (no footer) until the recorder, started again, finishes it; then it verifies
  and keeps its blueprint. The rest of the trial goes to a file of its own.
- A standby recorder (started ahead of need, as the mesh's supervisor does) leaves the files
  of the recorder it stands in for alone while that one writes; when it takes over from a
  killed one, it finishes what the dead one left open.
- 200 fake robot names open 200 files; once the idle time (``--idle-s``) has passed they
  are closed and forgotten: file descriptors and threads back where they were, and memory
  not building up burst after burst (the rise per burst, fitted over six, under 0.8 MB).
"""

from __future__ import annotations

import os
import signal
import statistics
import subprocess
import sys
import time
import warnings
from pathlib import Path

import pytest
import zenoh
from conftest import alive_services, start_process, stop_process, wait_for
from rerun.chunk import RrdReader

from services.recorder.finalise import rerun_cli_path
from services.recorder.raw_samples import read_raw_samples
from shared import keys
from shared.codec import encode
from shared.runtime import ENV_STANDBY
from tests.recorder_load import ProcessStats, TrialLoad, process_stats, trial_stream
from tests.unit.recorder.recorder_samples import GARBAGE

BLOCK = zenoh.CongestionControl.BLOCK
KILL_LAG_S = 0.2  # what a killed recorder may lose at most, of what it had received
TRANSIT_S = 0.1  # publication to the recorder's queue, on a loaded machine


def start_recorder(router: str, out_dir: Path, log: Path, *extra: str) -> subprocess.Popen:
    args = ["-m", "services.recorder", "--router", router, "--out-dir", str(out_dir), *extra]
    return start_process(args, log)


def verify(path: Path) -> subprocess.CompletedProcess:
    return subprocess.run(
        [rerun_cli_path(), "rrd", "verify", str(path)], capture_output=True, text=True
    )


def test_a_killed_recorder_leaves_a_recording_that_is_finished_on_restart(
    router: str, client: zenoh.Session, tmp_path: Path
):
    out_dir, log = tmp_path / "recordings", tmp_path / "recorder.log"
    robot, trial = "killed", "k1"
    samples = trial_stream(robot, trial, ticks=600)
    proc = start_recorder(router, out_dir, log)
    published: list[float] = []
    try:
        assert wait_for(lambda: "recorder" in alive_services(client), timeout=20)
        head = 4 + 4 * 300  # instruction ... rdt, then 300 of the 600 ticks
        for key_expr, payload in samples[:head]:  # paced: about 150 samples per second
            client.put(key_expr, payload, congestion_control=BLOCK)
            published.append(time.monotonic())
            time.sleep(0.006)
        proc.send_signal(signal.SIGKILL)
        killed_at = time.monotonic()
        proc.wait(10)
    finally:
        stop_process(proc)
    (path,) = out_dir.glob("*.rrd")
    assert path.name == f"{robot}-{trial}-fork.rrd"
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # no footer yet
        kept = read_raw_samples(path)
    got = [(s.key, s.payload) for s in kept]
    assert got == samples[: len(got)]  # the trial's samples, in order, none missing
    lost = published[len(got) :]
    assert not lost or killed_at - lost[0] <= KILL_LAG_S + TRANSIT_S, (
        f"kept {len(got)} of {len(published)}; the first lost was published "
        f"{killed_at - lost[0]:.3f} s before the kill"
    )
    assert verify(path).returncode != 0  # no footer: refused

    proc = start_recorder(router, out_dir, tmp_path / "restarted.log")
    load = TrialLoad(client, robot)
    try:
        assert wait_for(lambda: "recorder" in alive_services(client), timeout=60)
        done = verify(path)
        assert done.returncode == 0, done.stdout + done.stderr
        assert [(s.key, s.payload) for s in read_raw_samples(path)] == got
        assert RrdReader(path).blueprints()  # the layout is kept
        assert not list(out_dir.glob("*.backup.rrd"))
        load.publish(samples[len(got) :])  # the rest of the trial, to the new recorder
        assert wait_for(lambda: load.saved, timeout=30)
        (saved,) = load.saved
        assert saved.trial == trial and Path(saved.path) != path
        rest = [(s.key, s.payload) for s in read_raw_samples(saved.path)]
        assert rest == samples[len(got) :]
    finally:
        load.close()
        stop_process(proc)


def written(out_dir: Path, trial: str) -> int:
    """How many samples of ``trial`` its file holds so far (0 before it exists)."""
    files = list(out_dir.glob(f"*-{trial}-*.rrd"))
    if not files:
        return 0
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # no footer yet
        try:
            return len(read_raw_samples(files[0]))
        except ValueError:  # nothing in it yet
            return 0
        except RuntimeError:  # a frame still being written, and not finished in time
            return -1


def test_a_standby_recorder_leaves_the_live_recorders_files_alone_until_it_takes_over(
    router: str, client: zenoh.Session, tmp_path: Path
):
    out_dir, log = tmp_path / "recordings", tmp_path / "standby.log"
    robot = "watched"
    first, second = trial_stream(robot, "w1", ticks=200), trial_stream(robot, "w2", ticks=200)
    live = start_recorder(router, out_dir, tmp_path / "live.log")
    load = TrialLoad(client, robot)
    args = [sys.executable, "-m", "services.recorder", "--router", router]
    standby = None
    try:
        assert wait_for(lambda: "recorder" in alive_services(client), timeout=30)
        half = len(first) // 2
        load.publish(first[:half])  # the live recorder's file is open, with no footer yet
        assert wait_for(lambda: written(out_dir, "w1") == half, timeout=10)
        with open(log, "wb") as sink:
            standby = subprocess.Popen(
                [*args, "--out-dir", str(out_dir)],
                stdin=subprocess.PIPE,
                stdout=sink,
                stderr=subprocess.STDOUT,
                env={**os.environ, ENV_STANDBY: "1"},
            )
        assert wait_for(lambda: "ready on standby" in log.read_text(), timeout=60)
        load.publish(first[half:])
        assert wait_for(lambda: load.saved, timeout=30)
        (saved,) = load.saved
        assert [(s.key, s.payload) for s in read_raw_samples(saved.path)] == first  # whole

        load.publish(second[:half])
        assert wait_for(lambda: written(out_dir, "w2") == half, timeout=10)
        live.send_signal(signal.SIGKILL)
        live.wait(10)
        (left,) = [p for p in out_dir.glob("*.rrd") if p != Path(saved.path)]
        assert verify(left).returncode != 0  # no footer: the dead recorder's
        standby.stdin.write(b"go\n")
        standby.stdin.flush()
        assert wait_for(lambda: verify(left).returncode == 0, timeout=60), log.read_text()
        assert "taking over" in log.read_text()
    finally:
        load.close()
        stop_process(live)
        if standby is not None:
            standby.stdin.close()
            stop_process(standby)


BURSTS = 6  # of 200 fake robot names, after a first one


def fake_robot_samples(n: int, tag: str) -> list[tuple[str, bytes]]:
    from tests.factories import odometry

    out = []
    for i in range(n):
        robot = f"fake_{tag}_{i}"
        odom = odometry(1, 1.0, 2.0, 0.0, robot=robot, trial=f"forged-{i}", stamp_s=0.1)
        out += [(keys.key(robot, keys.ODOM), encode(odom)), (keys.key(robot, keys.ODOM), GARBAGE)]
    return out


@pytest.mark.timeout(900)  # seven bursts of 200 robots, each waited out past the idle time
def test_fake_robots_are_forgotten_after_the_idle_time(
    router: str, client: zenoh.Session, tmp_path: Path
):
    out_dir, log = tmp_path / "recordings", tmp_path / "recorder.log"
    idle_s = 3.0
    proc = start_recorder(router, out_dir, log, "--idle-s", str(idle_s))
    try:
        assert wait_for(lambda: "recorder" in alive_services(client), timeout=20)

        start = process_stats(proc.pid)

        def publish(tag: str) -> None:
            """200 fake robots' samples, until each has its file."""
            for key_expr, payload in fake_robot_samples(200, tag):
                client.put(key_expr, payload, congestion_control=BLOCK)

            def robots_seen() -> int:
                return len({p.name.split("-")[0] for p in out_dir.glob(f"fake_{tag}_*.rrd")})

            assert wait_for(lambda: robots_seen() == 200, 60)

        def settle(baseline_fds: int) -> ProcessStats:
            """Once the idle time has passed: every fake robot's file closed."""
            assert wait_for(lambda: process_stats(proc.pid).fds <= baseline_fds, timeout=60), (
                baseline_fds,
                process_stats(proc.pid).fds,
            )
            time.sleep(idle_s)
            return process_stats(proc.pid)

        publish("warm")  # what the first files cost once (imports, caches)
        before = settle(start.fds)
        after, peaks = [], []
        for burst in range(BURSTS):
            publish(f"again{burst}")  # 200 files written: the recorder held each robot
            peaks.append(process_stats(proc.pid))
            after.append(settle(before.fds))
        assert [a.fds for a in after] == [before.fds] * BURSTS
        # never more threads (Zenoh's runtime retires an idle helper thread of its own after
        # about 10 s, so one fewer may be seen)
        assert all(before.threads - 1 <= a.threads <= before.threads for a in after), (
            before,
            after,
        )
        # the memory of 200 open files (about 1 MB each) is given back once they are closed,
        # and nothing builds up from one burst to the next: each 200 names once left about
        # 1.5 MB for good. A burst's level moves by about 0.5 MB either way as the allocators
        # go, so the rise per burst is the slope fitted over all of them (docs/recordings.md)
        for a, peak in zip(after, peaks, strict=True):
            assert a.rss_mb < before.rss_mb + 0.25 * (peak.rss_mb - before.rss_mb), (
                before,
                peak,
                a,
            )
        levels = [before.rss_mb] + [a.rss_mb for a in after]
        rise = statistics.linear_regression(range(len(levels)), levels).slope
        assert rise < 0.8, (rise, levels)
        for path in out_dir.glob("fake_again*.rrd"):  # each closed with its footer
            assert len(RrdReader(path).store()) > 0, path
        assert proc.poll() is None
    finally:
        stop_process(proc)
    assert "Traceback" not in log.read_text()
