"""The experiment runner stopped with SIGTERM stops the mesh it started: no router or
service process of it is left running."""

from __future__ import annotations

import signal
import subprocess
import sys
import time

import psutil
import pytest

from tests.busutil import REPO
from tests.experiment_runs import corpus_sample


@pytest.mark.timeout(300)
def test_a_terminated_runner_stops_the_mesh_it_started(tmp_path):
    corpus, _ = corpus_sample(tmp_path, every=19)
    out = tmp_path / "run"
    cmd = [sys.executable, "-m", "services.experiment", "--corpus", str(corpus), "--out",
           str(out), "--mode", "paper", "--robots", "1", "--no-progress"]  # fmt: skip
    proc = subprocess.Popen(cmd, cwd=REPO, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    runner = psutil.Process(proc.pid)
    records = out / "paper" / "trials.jsonl"
    deadline = time.monotonic() + 240
    # the mesh is up and serving once a first trial is recorded
    while not (records.exists() and records.read_text().strip()):
        assert proc.poll() is None, proc.communicate()
        assert time.monotonic() < deadline, "no trial recorded"
        time.sleep(0.2)
    mesh = runner.children(recursive=True)
    assert len(mesh) >= 7  # the router and the six services
    proc.send_signal(signal.SIGTERM)
    assert proc.wait(timeout=60) == 128 + signal.SIGTERM
    _, alive = psutil.wait_procs(mesh, timeout=30)
    assert alive == [], [p.cmdline() for p in alive]
