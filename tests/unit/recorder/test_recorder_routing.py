"""Which file each sample goes to, idle robots, bad stamps, blueprints, unfinished files."""

from __future__ import annotations

import shutil
import subprocess
import sys
import threading
import warnings
from pathlib import Path

import pytest
import rerun.blueprint as rrb
from rerun.chunk import RrdReader

from services.recorder.blueprint import recording_blueprint
from services.recorder.finalise import claim, finalise_unfinished, has_footer
from services.recorder.raw_samples import read_raw_samples
from services.recorder.rerun_log import PENDING_S, Recorder
from shared import keys
from shared.codec import encode
from shared.schema import Instruction
from shared.world import load_world
from tests.factories import odometry
from tests.unit.recorder.recorder_samples import ROBOT, TEXT, trial_samples

WORLD = load_world()


class Clock:
    def __init__(self) -> None:
        self.now = 100.0

    def __call__(self) -> float:
        return self.now


def instruction(trial: str, scenario: str = "fork") -> tuple[str, bytes]:
    ins = Instruction(robot=ROBOT, trial=trial, text=TEXT, scenario=scenario)
    return keys.key(ROBOT, keys.INSTRUCTION), encode(ins)


def feed(recorder: Recorder, samples):
    out = [recorder.handle(k, p) for k, p in samples]
    return [p for o in out for p in o.problems], [s for o in out for s in o.saved]


def test_instruction_record_and_announcement_are_in_the_trial_file(tmp_path: Path):
    recorder = Recorder(tmp_path, WORLD)
    samples = [instruction("t1"), *trial_samples("t1", garbage=False)]
    _problems, (saved,) = feed(recorder, samples)
    path = tmp_path / f"{ROBOT}-t1-fork.rrd"
    assert saved.path == str(path) and saved.samples == len(samples)
    assert [(s.key, s.payload) for s in read_raw_samples(path)] == samples
    echo = (keys.key(ROBOT, keys.RECORDING), encode(saved))
    assert feed(recorder, [echo]) == ([], [])  # its own announcement is not recorded again
    recorder.close_all()
    assert [p.name for p in tmp_path.iterdir()] == [path.name]  # no other file
    assert RrdReader(path).blueprints()  # the file opens with its layout
    entities = {c.entity_path for c in RrdReader(path).stream()}
    assert {"/trial/recording", "/language/instruction", "/trial/record"} <= entities


def test_a_plain_text_instruction_joins_the_trial_it_starts(tmp_path: Path):
    recorder = Recorder(tmp_path, WORLD)
    text = (keys.key(ROBOT, keys.INSTRUCTION), b"bring me the fork")
    samples = [text, *trial_samples("t1", garbage=False)]
    feed(recorder, samples)
    assert [(s.key, s.payload) for s in read_raw_samples(tmp_path / f"{ROBOT}-t1-fork.rrd")] == (
        samples
    )
    assert len(list(tmp_path.iterdir())) == 1


def test_a_refused_plain_text_instruction_goes_to_the_outside_file(tmp_path: Path):
    clock = Clock()
    recorder = Recorder(tmp_path, WORLD, monotonic=clock)
    text = (keys.key(ROBOT, keys.INSTRUCTION), b"bring me the fork")
    feed(recorder, [text])
    recorder.tick(clock.now)
    assert not list(tmp_path.iterdir())  # held for its trial start
    clock.now += PENDING_S
    recorder.tick(clock.now)
    recorder.close_all()
    outside = tmp_path / f"{ROBOT}-outside_trials.rrd"
    assert [(s.key, s.payload) for s in read_raw_samples(outside)] == [text]


def test_a_trial_start_names_the_file_an_instruction_without_scenario_opened(tmp_path: Path):
    recorder = Recorder(tmp_path, WORLD)
    samples = [instruction("t1", scenario=""), *trial_samples("t1", garbage=False)]
    _problems, (saved,) = feed(recorder, samples)
    assert Path(saved.path).name == f"{ROBOT}-t1-fork.rrd"
    assert [p.name for p in tmp_path.iterdir()] == [f"{ROBOT}-t1-fork.rrd"]
    assert len(read_raw_samples(saved.path)) == len(samples)


def test_an_absurd_stamp_is_reported_and_the_trial_still_recorded(tmp_path: Path):
    recorder = Recorder(tmp_path, WORLD)
    samples = trial_samples("t1", garbage=False)
    bad = odometry(3, 6.0, 1.0, 0.0, robot=ROBOT, trial="t1", stamp_s=1e12)
    samples.insert(5, (keys.key(ROBOT, keys.ODOM), encode(bad)))
    problems, (saved,) = feed(recorder, samples)
    # the codec's bounds refuse it (a decode error naming the field); the recorder's own
    # stamp check stands behind them for a payload that passes
    assert [(p.error, p.trial) for p in problems] == [("decode_error", "t1")]
    assert "stamp_s" in problems[0].detail and "1e+12" in problems[0].detail
    assert [(s.key, s.payload) for s in read_raw_samples(saved.path)] == samples
    assert len(RrdReader(saved.path).store()) > 0


def test_an_idle_robot_is_closed_announced_and_forgotten(tmp_path: Path):
    clock = Clock()
    recorder = Recorder(tmp_path, WORLD, idle_s=5.0, monotonic=clock)
    feed(recorder, trial_samples("t1", garbage=False)[:6])  # no end, no record
    clock.now += 4.9
    assert recorder.tick(clock.now).saved == [] and ROBOT in recorder.robots
    clock.now += 0.2
    (saved,) = recorder.tick(clock.now).saved
    assert saved.trial == "t1" and recorder.robots == {}
    assert len(RrdReader(saved.path).store()) > 0  # footer written


def test_an_unfinished_file_is_finished(tmp_path: Path):
    recorder = Recorder(tmp_path / "live", WORLD)
    samples = trial_samples("t1", garbage=False)[:10]
    feed(recorder, samples)
    recorder.flush()
    recorder.trials[ROBOT].rec.flush(timeout_sec=5.0)
    out = tmp_path / "killed"
    out.mkdir()
    copy = out / f"{ROBOT}-t1-fork.rrd"
    shutil.copy(tmp_path / "live" / copy.name, copy)  # what a killed recorder leaves
    recorder.close_all()
    assert not has_footer(copy)
    assert finalise_unfinished(out) == [copy]
    assert has_footer(copy) and [p.name for p in out.iterdir()] == [copy.name]
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a footer now: no warning
        assert [(s.key, s.payload) for s in read_raw_samples(copy)] == samples
    assert RrdReader(copy).blueprints()
    assert finalise_unfinished(out) == []  # nothing left to do


def test_a_folder_another_recorder_writes_in_is_left_alone(tmp_path: Path):
    # a second recorder (or a standby started early) must not rewrite a live file: its sink
    # would go on writing into the file migrate replaced, and the rest of the trial be lost
    recorder = Recorder(tmp_path / "live", load_world())
    feed(recorder, trial_samples("t1", garbage=False)[:10])
    recorder.flush()
    path = recorder.trials[ROBOT].path
    recorder.trials[ROBOT].rec.flush(timeout_sec=5.0)
    assert claim(path.parent)  # this process is the folder's recorder
    other = subprocess.run(
        [sys.executable, "-c", FINALISE, str(path.parent)],
        capture_output=True,
        text=True,
        cwd=Path(__file__).resolve().parents[3],
    )
    assert other.returncode == 0 and other.stdout.strip() == "[]", other.stderr
    assert not has_footer(path)  # untouched
    recorder.close_all()
    assert has_footer(path)


FINALISE = (
    "import sys; from pathlib import Path;"
    " from services.recorder.finalise import finalise_unfinished;"
    " print(finalise_unfinished(Path(sys.argv[1])))"
)


def torn_copy(tmp_path: Path) -> tuple[Path, bytes, list]:
    """A whole recording's bytes, and a copy of it cut in the middle of its last frame."""
    recorder = Recorder(tmp_path / "whole", WORLD)
    samples = [instruction("t1"), *trial_samples("t1", garbage=False)]
    _problems, (saved,) = feed(recorder, samples)
    recorder.close_all()
    data = Path(saved.path).read_bytes()
    torn = tmp_path / "torn.rrd"
    torn.write_bytes(data[: len(data) - 40])
    return torn, data, samples


def test_a_live_file_read_half_way_through_a_frame_is_read_once_the_frame_is_whole(
    tmp_path: Path,
):
    torn, data, samples = torn_copy(tmp_path)

    def write_the_rest() -> None:  # the writer goes on
        with open(torn, "ab") as sink:
            sink.write(data[torn.stat().st_size :])

    finish = threading.Timer(0.2, write_the_rest)
    finish.start()
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            got = read_raw_samples(torn)
    finally:
        finish.join()
    assert [(s.key, s.payload) for s in got] == samples


def test_a_file_torn_by_a_dead_writer_is_an_error_not_a_wait(tmp_path: Path):
    torn, _data, _samples = torn_copy(tmp_path)
    with warnings.catch_warnings(), pytest.raises(RuntimeError, match="exceeds file size"):
        warnings.simplefilter("ignore")
        read_raw_samples(torn)


def blueprint_ids(part) -> list[str]:
    children = part.contents if isinstance(part, rrb.Container) else []
    return [str(part.id), *(i for child in children for i in blueprint_ids(child))]


def test_every_recording_names_its_views_alike_so_rerun_keeps_no_new_paths():
    """rerun keeps every entity path it has seen for good: a blueprint's views and containers
    (``view/<id>``, ``container/<id>``) carry the same ids in every recording, whatever the
    home, rather than fresh random ones per file."""
    first = blueprint_ids(recording_blueprint(WORLD).root_container)
    assert len(first) == len(set(first)) >= 10  # every view and container, each its own id
    assert blueprint_ids(recording_blueprint(WORLD).root_container) == first
    assert blueprint_ids(recording_blueprint(None).root_container) == first
