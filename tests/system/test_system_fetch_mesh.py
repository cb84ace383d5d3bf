"""Whole fetches through the real mesh: a router process and the six service processes."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import threading
from pathlib import Path

import pyarrow as pa
import pytest
from rerun.chunk import RrdReader

from services.experiment.client import MeshClient
from services.experiment.trials import run_trials
from services.experiment.watch import TrialRequest
from services.mesh.__main__ import wait_alive
from services.mesh.processes import Launcher
from services.recorder.raw_samples import read_raw_samples
from shared import keys
from shared.bus import open_client
from shared.codec import decode
from shared.schema import BehaviourState, Odometry, Status, TrialEnd
from tests.busutil import Collector, free_port, wait_for

FIG1 = "the fork is in the living room on the right on the table to the right side behind the couch"


@pytest.fixture(scope="module")
def mesh(tmp_path_factory):
    run_dir = tmp_path_factory.mktemp("mesh")
    router = f"tcp/127.0.0.1:{free_port()}"
    launcher = Launcher(router, run_dir=run_dir, recordings=run_dir / "recordings", scenario="fork")
    launcher.start()
    try:
        alive = wait_alive(router, launcher.expected(), timeout_s=60)
        assert set(launcher.expected()) <= alive, launcher.dead()
        yield router, launcher
        assert not launcher.dead(), f"a service died: {launcher.dead()}"
    finally:
        launcher.stop()


@pytest.fixture()
def session(mesh):
    s = open_client(router=mesh[0])
    yield s
    s.close()


def positions(path: Path, entity: str, component: str) -> list[list[float]]:
    rows = []
    for chunk in RrdReader(path).stream().filter(content=entity):
        if chunk.entity_path != entity:
            continue
        batch = chunk.to_record_batch()
        if component not in batch.schema.names:
            continue
        seq = batch.column("seq").cast(pa.int64()).to_pylist()
        rows += [
            (s, v)
            for s, v in zip(seq, batch.column(component).to_pylist(), strict=True)
            if v is not None
        ]
    return [v for _, v in sorted(rows, key=lambda r: r[0])]


def test_figure_1_fetch_end_to_end_with_recording(session):
    client = MeshClient(session, "sysrobot", "two_room_home")
    try:
        rec = client.run(TrialRequest(id="fig1-system", scenario="fork", text=FIG1), timeout_s=90)
    finally:
        client.close()
    assert rec.status == Status.SUCCEEDED and rec.success, rec.message
    assert (rec.target_room, rec.target_furniture) == ("living_room", "sofa_table")
    assert "fork" in rec.objects_in_view and rec.contacts == 0
    assert 3.0 < rec.path_length_m < 12.0 and rec.sim_duration_s > 1.0
    assert rec.recording.endswith("sysrobot-fig1-system-fork.rrd")

    path = Path(rec.recording)
    assert len(RrdReader(path).store()) > 0  # the footer is written: the file is complete
    raw = read_raw_samples(path)
    streams = {keys.parse(s.key)[1] for s in raw}
    assert {
        keys.TRIAL_START,
        keys.CHUNKS,
        keys.RDT,
        keys.ODOM,
        keys.PERCEPTS,
        keys.CMD_VEL,
        keys.BEHAVIOUR,
        keys.TRIAL_END,
        keys.SNAPSHOT,
        keys.TRIAL_RECORD,
    } <= streams
    odom = [decode(s.payload, Odometry) for s in raw if s.key.endswith("/odom")]
    assert [o.tick for o in odom] == list(range(len(odom)))
    # the robot's recorded positions over simulated time are the odometry poses, in order
    robot = positions(path, "/world/robot", "Points2D:positions")
    assert len(robot) == len(odom)
    for (p,), o in zip(robot, odom, strict=True):
        assert p == pytest.approx([o.x_m, o.y_m], abs=1e-4)
    traj = positions(path, "/world/robot/trajectory", "LineStrips2D:strips")
    assert traj[-1][0][-1] == pytest.approx([odom[-1].x_m, odom[-1].y_m], abs=1e-4)
    assert rec.final_pose.x_m == pytest.approx(odom[-1].x_m, abs=1e-6)


def test_description_from_the_zenoh_cli_reaches_the_planner(mesh, session):
    router = mesh[0]
    robot = "clirobot"
    behaviour = Collector(session, keys.key(robot, keys.BEHAVIOUR))
    ends = Collector(session, keys.key(robot, keys.TRIAL_END))
    try:
        zenoh_cli = Path(sys.executable).with_name("zenoh")
        done = subprocess.run(
            [
                str(zenoh_cli),
                "--mode",
                "client",
                "--cfg",
                f'connect/endpoints:["{router}"]',
                "--cfg",
                "scouting/multicast/enabled:false",
                "put",
                "-k",
                keys.key(robot, keys.INSTRUCTION),
                "-v",
                FIG1,
            ],
            capture_output=True,
            text=True,
            timeout=30,
        )
        assert done.returncode == 0, done.stderr
        assert wait_for(lambda: ends.samples, timeout=60)
        end = decode(ends.samples[0][1], TrialEnd)
        states = [decode(p, BehaviourState) for _, p in behaviour.samples]
    finally:
        behaviour.close()
        ends.close()
    assert end.trial.startswith(f"{robot}-")  # a trial id the parser gave the plain text
    assert end.status == Status.ARRIVED and end.target_furniture == "sofa_table"
    assert states and {s.trial for s in states} == {end.trial}
    assert "enter_room" in {s.subtask for s in states}


def test_unparseable_description_ends_with_a_clear_status(session):
    client = MeshClient(session, "sysrobot2", "two_room_home")
    try:
        rec = client.run(
            TrialRequest(id="garble", scenario="mug", text="blorp zzz quux"), timeout_s=60
        )
    finally:
        client.close()
    assert rec.status == Status.UNPARSEABLE and not rec.success
    assert "no spatial chunk" in rec.message and rec.path_length_m == 0.0


def test_a_robots_next_trial_does_not_wait_for_the_recorder_to_save_the_last(mesh, tmp_path):
    """The runner starts a robot's next trial while the recorder still has the last one's
    file to save: with the recorder stopped, both trials run; once it runs again, both
    records get their recordings."""
    router, launcher = mesh
    recorder = launcher.procs["recorder"]
    reqs = [TrialRequest(id=f"ahead{n}", scenario="fork", text=FIG1) for n in (1, 2)]
    watcher = open_client(router=router)
    ends = Collector(watcher, keys.key("robot1", keys.TRIAL_END))
    done: list[list[dict]] = []
    runner = threading.Thread(
        target=lambda: done.append(
            run_trials(router, "two_room_home", reqs, 1, tmp_path / "t.jsonl", 90, False)
        )
    )
    os.kill(recorder.pid, signal.SIGSTOP)
    try:
        runner.start()
        both_ran = wait_for(lambda: len(ends.samples) == 2, timeout=60)
    finally:
        os.kill(recorder.pid, signal.SIGCONT)
        runner.join(60)
        ends.close()
        watcher.close()
    assert both_ran, "the second trial waited for the first one's recording"
    assert done, "the runner did not finish"
    assert [r["id"] for r in done[0]] == ["ahead1", "ahead2"]
    for r in done[0]:
        assert r["success"], r["message"]
        assert Path(r["recording"]).name == f"robot1-{r['id']}-fork.rrd"
