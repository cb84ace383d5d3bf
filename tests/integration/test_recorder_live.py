"""``--connect``: the recorder also streams each trial to a Rerun viewer, on loopback.

The viewer end is rerun's own gRPC server (``rerun --serve-grpc``, what a viewer connects
to), saving what it receives; the recorder process is given its URL. A recorder told to
connect to a viewer that is not there records its trials as promptly as ever.
"""

from __future__ import annotations

import signal
import subprocess
import warnings
from pathlib import Path

import zenoh
from conftest import alive_services, free_port, start_process, stop_process, wait_for
from rerun.chunk import RrdReader

from services.recorder.finalise import rerun_cli_path
from services.recorder.raw_samples import read_raw_samples
from tests.recorder_load import TrialLoad, trial_stream


def recorder(router: str, out_dir: Path, log: Path, url: str) -> subprocess.Popen:
    args = ["-m", "services.recorder", "--router", router, "--out-dir", str(out_dir)]
    return start_process([*args, "--connect", url], log)


def test_trials_stream_to_a_live_viewer(router: str, client: zenoh.Session, tmp_path: Path):
    port = free_port()
    received = tmp_path / "viewer.rrd"
    viewer = subprocess.Popen(
        [rerun_cli_path(), "--serve-grpc", "--bind", "127.0.0.1", "--port", str(port)]
        + ["--save", str(received)],
        stdout=open(tmp_path / "viewer.log", "wb"),  # noqa: SIM115 - closed with the process
        stderr=subprocess.STDOUT,
    )
    proc = recorder(
        router, tmp_path / "rec", tmp_path / "rec.log", f"rerun+http://127.0.0.1:{port}/proxy"
    )
    load = TrialLoad(client, "live")
    try:
        assert wait_for(lambda: "recorder" in alive_services(client), timeout=20)
        saved = load.run("live-1", ticks=40)
        assert len(read_raw_samples(saved.path)) == len(trial_stream("live", "live-1", 40))
        assert wait_for(lambda: received.exists() and received.stat().st_size > 10_000, 20)
    finally:
        load.close()
        stop_process(proc)
        viewer.send_signal(signal.SIGINT)
        viewer.wait(20)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        entities = {c.entity_path for c in RrdReader(received).stream()}
    assert {"/world/map/walls", "/world/robot", "/language/chunks", "/trial/record"} <= entities
    assert not any(e.startswith("/raw") for e in entities)  # the viewer gets the visuals only


def test_an_absent_viewer_does_not_hold_the_recorder_back(
    router: str, client: zenoh.Session, tmp_path: Path
):
    url = f"rerun+http://127.0.0.1:{free_port()}/proxy"  # nothing listens there
    proc = recorder(router, tmp_path / "rec", tmp_path / "rec.log", url)
    load = TrialLoad(client, "nolive")
    try:
        assert wait_for(lambda: "recorder" in alive_services(client), timeout=20)
        for i in range(3):  # each would wait 5 s twice if the recorder waited for the viewer
            load.run(f"nolive-{i}", ticks=20, timeout_s=4.0)
    finally:
        load.close()
        stop_process(proc)
