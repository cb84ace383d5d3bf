"""Whole fetches through the secure mesh: a TLS router with the profile's passwords and the
graph's ACL, the six services each as its own user, the runner as the runner.

Forgeries sent during a trial by an authenticated but unauthorised user (a person with the
command-line tool) change nothing: the record is the one of the same trial without them, and
the recording holds none of them. The same forgeries sent as a user the graph does allow
(perception, for snapshots) do change the outcome, so the check can fail."""

from __future__ import annotations

import json
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from services.experiment.client import MeshClient
from services.experiment.watch import TrialRequest
from services.mesh.__main__ import secure_mesh, wait_alive
from services.mesh.processes import Launcher
from services.recorder.raw_samples import read_raw_samples
from shared import keys
from shared.codec import decode, encode, to_dict
from shared.errors import SecureProfileError
from shared.graph import load_graph
from shared.schema import (
    Odometry,
    RecordingSaved,
    SensorSnapshot,
    Status,
    TrialEnd,
    TrialStart,
    VelocityCommand,
)
from shared.secure import SecureProfile
from tests.busutil import REPO, free_port
from tests.secureutil import open_as

FIG1 = "the fork is in the living room on the right on the table to the right side behind the couch"
FORGED = "forged: the fork is in your hand"
# what may differ between two runs of one trial: its bus id, wall time and recording file
RUN_FIELDS = ("trial", "wall_duration_s", "recording")


@pytest.fixture(scope="module")
def secure(tmp_path_factory):
    run_dir = tmp_path_factory.mktemp("secure-mesh")
    profile = SecureProfile(run_dir / "profile")
    profile.create(["cli"])
    names = [n.id for n in load_graph().launched]
    endpoint, env, config = secure_mesh(profile, free_port(), names)
    launcher = Launcher(
        endpoint, run_dir=run_dir, recordings=run_dir / "recordings", scenario="fork", env=env
    )
    launcher.start()
    try:
        alive = wait_alive(endpoint, launcher.expected(), timeout_s=60, config_file=config)
        assert set(launcher.expected()) <= alive, launcher.dead()
        yield profile, endpoint
        assert not launcher.dead(), f"a service died: {launcher.dead()}"
    finally:
        launcher.stop()


def run_trial(profile, endpoint, robot: str, req: TrialRequest, timeout_s: float = 90):
    session = open_as(profile, endpoint, "runner")
    client = MeshClient(session, robot, "two_room_home")
    try:
        return client.run(req, timeout_s=timeout_s)
    finally:
        client.close()
        session.close()


def same_outcome(rec) -> dict:
    return {k: v for k, v in to_dict(rec).items() if k not in RUN_FIELDS}


def test_a_fetch_succeeds_through_the_secure_mesh(secure):
    profile, endpoint = secure
    rec = run_trial(
        profile, endpoint, "secrobot", TrialRequest(id="fig1", scenario="fork", text=FIG1)
    )
    assert rec.status == Status.SUCCEEDED and rec.success, rec.message
    assert (rec.target_room, rec.target_furniture) == ("living_room", "sofa_table")
    assert rec.recording.endswith("secrobot-fig1-fork.rrd")
    streams = {keys.parse(s.key)[1] for s in read_raw_samples(rec.recording)}
    assert {keys.TRIAL_START, keys.CHUNKS, keys.RDT, keys.CMD_VEL, keys.ODOM} <= streams
    assert {keys.PERCEPTS, keys.TRIAL_END, keys.SNAPSHOT, keys.TRIAL_RECORD} <= streams


class Forger:
    """Sends forged messages for one trial, as ``user``, every few milliseconds until
    stopped; replays the trial's real start as soon as an observer has seen it."""

    def __init__(self, profile, endpoint, user: str, robot: str, trial: str) -> None:
        self.robot, self.trial = robot, trial
        self.session = open_as(profile, endpoint, user)
        self.observer = open_as(profile, endpoint, "recorder")  # may hear every stream
        self.real_start: bytes | None = None
        self.sent: set[bytes] = set()
        self.replays = 0
        self._stop = threading.Event()
        self._sub = self.observer.declare_subscriber(
            keys.key(robot, keys.TRIAL_START), self._on_start
        )
        self._thread = threading.Thread(target=self._run, daemon=True)

    def _on_start(self, sample) -> None:
        start = decode(sample.payload.to_bytes(), TrialStart)
        if start.trial == self.trial and self.real_start is None:
            self.real_start = sample.payload.to_bytes()

    def forgeries(self, tick: int) -> list[tuple[str, bytes]]:
        ids = {"robot": self.robot, "trial": self.trial, "stamp_s": 0.1 * tick}
        msgs = [
            (keys.SNAPSHOT, SensorSnapshot(**ids, status=Status.SUCCEEDED, message=FORGED,
                                           x_m=1e6, y_m=0.0, yaw_rad=0.0, target_object="fork",
                                           furniture_in_view=["bed"], objects_in_view=["fork"],
                                           success=True, png=b"")),
            (keys.TRIAL_END, TrialEnd(**ids, status=Status.SUCCEEDED, message=FORGED,
                                      target_room="bedroom", target_furniture="bed")),
            (keys.CMD_VEL, VelocityCommand(**ids, tick=tick, v_mps=5.0, w_radps=3.0)),
            (keys.ODOM, Odometry(**ids, tick=tick, x_m=1e6, y_m=1e6, yaw_rad=0.0, v_mps=0.0,
                                 w_radps=0.0)),
            (keys.RECORDING, RecordingSaved(**ids, path="/tmp/forged.rrd", samples=1)),
            (keys.TRIAL_START, TrialStart(**ids, text="the mug is on the night stand",
                                          world="two_room_home", scenario="mug")),
        ]  # fmt: skip
        return [(stream, encode(msg)) for stream, msg in msgs]

    def _run(self) -> None:
        tick = 0
        while not self._stop.is_set():
            for stream, payload in self.forgeries(tick % 50):
                self.session.put(keys.key(self.robot, stream), payload)
                self.sent.add(payload)
            if self.real_start is not None:
                self.session.put(keys.key(self.robot, keys.TRIAL_START), self.real_start)
                self.replays += 1
            tick += 1
            time.sleep(0.02)

    def __enter__(self) -> Forger:
        time.sleep(0.3)  # let the router learn of the observer's subscription
        self._thread.start()
        return self

    def __exit__(self, *exc) -> None:
        self._stop.set()
        self._thread.join(5)
        self._sub.undeclare()
        self.observer.close()
        self.session.close()


def test_forgeries_of_an_unauthorised_user_change_no_outcome(secure):
    profile, endpoint = secure
    robot = "forgedrobot"
    first = TrialRequest(id="fig1", scenario="fork", text=FIG1, trial="fig1-clean")
    clean = run_trial(profile, endpoint, robot, first)
    assert clean.success, clean.message
    req = TrialRequest(id="fig1", scenario="fork", text=FIG1, trial="fig1-forged")
    with Forger(profile, endpoint, "cli", robot, req.trial_id) as forger:
        forged = run_trial(profile, endpoint, robot, req)
    assert forger.replays > 0  # forgeries went on after the real start of the trial
    assert same_outcome(forged) == same_outcome(clean)
    # the recorder (which hears all that the router delivers) got none of them
    raw = read_raw_samples(forged.recording)
    assert not forger.sent & {s.payload for s in raw}
    assert [keys.parse(s.key)[1] for s in raw].count(keys.TRIAL_START) == 1
    assert all(abs(decode(s.payload, Odometry).x_m) < 100 for s in raw if s.key.endswith("/odom"))


def test_the_same_forgery_from_a_user_the_graph_allows_does_change_the_outcome(secure):
    """The control: the planner may end a trial, so its forged ends (in bounds) stop the
    trial before it runs: the outcome changes. (Perception's forged snapshot at x = 1e6 is
    refused even so: the bounds refuse a pose off the map and a snapshot away from the
    robot's last pose.)"""
    profile, endpoint = secure
    req = TrialRequest(id="fig1", scenario="fork", text=FIG1, trial="fig1-control")
    with Forger(profile, endpoint, "planner", "controlrobot", req.trial_id):
        rec = run_trial(profile, endpoint, "controlrobot", req, timeout_s=20)
    assert not rec.success and rec.path_length_m == 0.0, rec


def test_a_secure_mesh_refuses_to_start_without_its_profile(tmp_path):
    with pytest.raises(SecureProfileError, match="make certs"):
        secure_mesh(SecureProfile(tmp_path / "none"), free_port(), ["parser"])


def experiment(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "services.experiment", *args],
        cwd=REPO,
        capture_output=True,
        text=True,
        timeout=180,
    )


def test_the_experiment_runner_starts_its_own_secure_mesh(tmp_path):
    profile = SecureProfile(tmp_path / "profile")
    profile.create()
    out = tmp_path / "out"
    done = experiment("--secure", str(profile.root), "--text", FIG1, "--mode", "verified",
                      "--out", str(out))  # fmt: skip
    assert done.returncode == 0, done.stdout + done.stderr
    assert "mesh up on tls/127.0.0.1:" in done.stdout
    (line,) = (out / "trials.jsonl").read_text().splitlines()
    rec = json.loads(line)
    assert rec["success"] and rec["mode"] == "verified" and Path(rec["recording"]).exists()


def test_a_fetch_on_a_running_secure_mesh_logs_in_as_the_runner(secure, tmp_path):
    """``make fetch SECURE=1``: the runner joins a mesh that is up, with its credentials."""
    profile, endpoint = secure
    out = tmp_path / "out"
    done = experiment("--secure", str(profile.root), "--router", endpoint, "--text", FIG1,
                      "--scenario", "fork", "--out", str(out))  # fmt: skip
    assert done.returncode == 0, done.stdout + done.stderr
    (line,) = (out / "trials.jsonl").read_text().splitlines()
    assert json.loads(line)["success"]


def test_the_experiment_runner_names_a_missing_profile_in_one_line(tmp_path):
    done = experiment("--secure", str(tmp_path / "none"), "--text", FIG1, "--out", str(tmp_path))
    assert done.returncode == 2
    assert done.stderr.startswith("error: secure profile") and "make certs" in done.stderr
    assert "Traceback" not in done.stderr and len(done.stderr.strip().splitlines()) == 1
