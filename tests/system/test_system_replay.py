"""Replay beside a live mesh: the replay goes into its own Zenoh namespace, so the live
services do not run the trial again, and the replay's recorder writes a file that holds the
original's samples, sample for sample."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from services.experiment.client import MeshClient
from services.experiment.watch import TrialRequest
from services.mesh.__main__ import wait_alive
from services.mesh.processes import Launcher
from services.recorder.raw_samples import read_raw_samples
from shared import keys
from shared.bus import open_client
from shared.schema import Status
from tests.busutil import REPO, Collector, alive_services, free_port

FIG1 = "the fork is in the living room on the right on the table to the right side behind the couch"
ROBOT = "replayrobot"


def trial_files(folder: Path) -> list[Path]:
    """The trial recordings of a folder (not the untracked file, which the recorder opens
    for its own announcement of a saved file, maybe just after the client heard it)."""
    return sorted(p for p in folder.glob("*.rrd") if not p.stem.endswith("-untracked"))


@pytest.fixture(scope="module")
def mesh(tmp_path_factory):
    run_dir = tmp_path_factory.mktemp("replay_mesh")
    router = f"tcp/127.0.0.1:{free_port()}"
    launcher = Launcher(router, run_dir=run_dir, recordings=run_dir / "recordings", scenario="fork")
    launcher.start()
    try:
        alive = wait_alive(router, launcher.expected(), timeout_s=60)
        assert set(launcher.expected()) <= alive, launcher.dead()
        yield router, launcher, run_dir / "recordings"
    finally:
        launcher.stop()


def test_replay_into_a_namespace_records_the_same_samples_and_live_services_ignore_it(
    mesh, tmp_path
):
    router, launcher, live_recordings = mesh
    session = open_client(router=router)
    try:
        client = MeshClient(session, ROBOT, "two_room_home")
        try:
            rec = client.run(TrialRequest(id="replayed", scenario="fork", text=FIG1), timeout_s=90)
        finally:
            client.close()
        assert rec.status == Status.SUCCEEDED and rec.success, rec.message
        original = Path(rec.recording)
        before = trial_files(live_recordings)

        live = Collector(session, f"{keys.ROOT}/{ROBOT}/**")  # what the live mesh hears
        replays = tmp_path / "replays"
        done = subprocess.run(
            [sys.executable, "-m", "services.recorder.replay", str(original), "--speed", "0"]
            + ["--router", router, "--record", str(replays)],
            cwd=REPO,
            capture_output=True,
            text=True,
            timeout=120,
        )
        assert done.returncode == 0, done.stdout + done.stderr
        copy = replays / original.name
        assert f"recorded {copy} (" in done.stdout
        assert "into namespace replay" in done.stderr

        want = [(s.key, s.payload) for s in read_raw_samples(original)]
        got = [(s.key, s.payload) for s in read_raw_samples(copy)]
        assert len(want) > 100 and got == want  # sample for sample, in order

        # nothing reached the live keys: no service ran the trial again and the live
        # recorder wrote no second file; every service is still up
        assert live.samples == []
        assert trial_files(live_recordings) == before
        assert set(launcher.expected()) <= alive_services(session)
        assert not launcher.dead()
        live.close()
    finally:
        session.close()
