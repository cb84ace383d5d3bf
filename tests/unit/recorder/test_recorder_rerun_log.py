"""The recorder's pure logic writes real .rrd files; read them back with rerun's reader."""

from __future__ import annotations

import math
import warnings
from pathlib import Path

import pyarrow as pa
import pytest
from rerun.chunk import RrdReader

from services.recorder.map_log import view_cone
from services.recorder.raw_samples import read_raw_samples
from services.recorder.recording_file import recording_path
from services.recorder.rerun_log import Recorder
from shared import keys
from shared.codec import decode, encode
from shared.schema import ErrorEvent, Odometry, RecordingSaved
from shared.world import load_world
from tests.factories import trial_start
from tests.unit.recorder.recorder_samples import GARBAGE, ROBOT, png, poses, trial_samples

WORLD = load_world()


def feed(recorder: Recorder, samples: list[tuple[str, bytes]], t0: float = 1000.0):
    """Handle every sample with wall times 10 ms apart; all outcomes merged."""
    problems, saved = [], []
    for i, (k, p) in enumerate(samples):
        out = recorder.handle(k, p, wall_s=t0 + 0.01 * i)
        problems += out.problems
        saved += out.saved
    return problems, saved


def rows(path: Path, entity: str, component: str) -> list[tuple[int | None, int | None, object]]:
    """(seq, sim_time ns, value) of every row of ``entity`` carrying ``component``, by seq."""
    out = []
    for chunk in RrdReader(path).stream().filter(content=entity):
        if chunk.entity_path != entity:
            continue
        batch = chunk.to_record_batch()
        if component not in batch.schema.names:
            continue
        values = batch.column(component).to_pylist()
        names = batch.schema.names
        seqs = batch.column("seq").to_pylist() if "seq" in names else [None] * len(values)
        sims = (
            batch.column("sim_time").cast(pa.int64()).to_pylist()
            if "sim_time" in names
            else [None] * len(values)
        )
        out += [(s, t, v) for s, t, v in zip(seqs, sims, values, strict=True) if v is not None]
    return sorted(out, key=lambda r: -1 if r[0] is None else r[0])


def entities(path: Path) -> set[str]:
    return {chunk.entity_path for chunk in RrdReader(path).stream()}


@pytest.fixture()
def recorded(tmp_path: Path):
    samples = trial_samples("t1")
    recorder = Recorder(tmp_path, WORLD)
    problems, saved = feed(recorder, samples)
    return tmp_path / f"{ROBOT}-t1-fork.rrd", samples, problems, saved, recorder


def test_trial_file_is_complete_and_announced(recorded):
    path, samples, problems, saved, recorder = recorded
    assert saved == [
        RecordingSaved(
            robot=ROBOT,
            trial="t1",
            stamp_s=pytest.approx(0.6),
            path=str(path),
            samples=len(samples),
        )
    ]
    assert recorder.trials == {}  # closed on its TrialRecord
    store = RrdReader(path).store()  # needs the footer: only a closed file has one
    assert len(store) > 0
    (entry,) = RrdReader(path).recordings()
    assert (entry.application_id, entry.recording_id) == ("fetch_robot", "t1")
    assert sorted(p.name for p in path.parent.iterdir()) == [path.name]  # nothing else


def test_footer_is_written_when_the_record_arrives_not_on_garbage_collection(tmp_path: Path):
    samples = trial_samples("t1")
    recorder = Recorder(tmp_path, WORLD)
    feed(recorder, samples[:-1])
    still_referenced = recorder.trials[ROBOT]  # keeps the RecordingStream alive
    out = recorder.handle(*samples[-1])
    assert out.saved and still_referenced.closed
    assert len(RrdReader(out.saved[0].path).store()) > 0  # store() requires the footer


def test_garbage_is_reported_once(recorded):
    _path, _samples, problems, _saved, _recorder = recorded
    assert [(p.robot, p.key, p.error, p.trial) for p in problems] == [
        (ROBOT, keys.key(ROBOT, keys.ODOM), "decode_error", "t1")
    ]
    assert "not msgpack" in problems[0].detail


def test_static_map(recorded):
    path = recorded[0]
    ((_, _, walls),) = rows(path, "/world/map/walls", "LineStrips2D:strips")
    assert [[tuple(p) for p in strip] for strip in walls] == [list(w) for w in WORLD.walls]
    ((_, _, doors),) = rows(path, "/world/map/doors", "LineStrips2D:labels")
    assert doors == [d.id for d in WORLD.doors]
    ((_, _, rooms),) = rows(path, "/world/map/rooms", "LineStrips2D:labels")
    assert rooms == [r.names[0] for r in WORLD.rooms]
    ((_, _, outlines),) = rows(path, "/world/map/rooms", "LineStrips2D:strips")
    assert all(strip[0] == strip[-1] for strip in outlines)  # closed outlines
    ((_, _, labels),) = rows(path, "/world/map/furniture", "Boxes2D:labels")
    assert labels == [f.id for f in WORLD.furniture]
    ((seq, sim, centers),) = rows(path, "/world/map/furniture", "Boxes2D:centers")
    assert (seq, sim) == (None, None)  # static
    assert centers == [pytest.approx(list(f.center_m)) for f in WORLD.furniture]


def test_trajectory_follows_odometry_over_sim_time(recorded):
    path = recorded[0]
    expected = [(x, y) for x, y, _ in poses()]
    # one strip per tick on the trajectory's first part, the whole way when the trial ends
    per_tick = rows(path, "/world/robot/trajectory/part_0", "LineStrips2D:strips")
    (final,) = rows(path, "/world/robot/trajectory", "LineStrips2D:strips")
    traj = [*per_tick, final]
    assert [sim for _, sim, _ in per_tick] == [round(0.1 * i * 1e9) for i in range(len(expected))]
    for i, (_, _, strips) in enumerate(per_tick):
        (strip,) = strips
        assert strip == [pytest.approx(list(p), abs=1e-5) for p in expected[: i + 1]]
    assert final[2][0] == [pytest.approx(list(p), abs=1e-5) for p in expected]
    robot = rows(path, "/world/robot", "Points2D:positions")
    assert [pos[0] for _, _, pos in robot] == [pytest.approx(list(p), abs=1e-5) for p in expected]
    seqs = [seq for seq, _, _ in traj]
    assert seqs == sorted(seqs) and len(set(seqs)) == len(seqs)


def test_view_cone_and_heading(recorded):
    path = recorded[0]
    x, y, yaw = poses()[-1]
    cone = rows(path, "/world/robot/cone", "LineStrips2D:strips")[-1][2][0]
    assert cone[0] == cone[-1] == pytest.approx([x, y], abs=1e-5)
    right, left = cone[1], cone[-2]
    for (px, py), sign in ((right, -1), (left, 1)):
        assert math.hypot(px - x, py - y) == pytest.approx(4.0, abs=1e-4)
        assert math.atan2(py - y, px - x) == pytest.approx(
            yaw + sign * math.radians(28.5), abs=1e-5
        )
    (vector,) = rows(path, "/world/robot", "Arrows2D:vectors")[-1][2]
    assert math.atan2(vector[1], vector[0]) == pytest.approx(yaw, abs=1e-5)


def test_percepts(recorded):
    path = recorded[0]
    boxes = rows(path, "/world/percepts/furniture", "Boxes2D:labels")
    assert [labels for _, _, labels in boxes] == [[], ["couch 3.9 m"]] * 3
    objects = rows(path, "/world/percepts/objects", "Points2D:labels")
    assert [labels for _, _, labels in objects] == [["fork"]] * 6


def test_text_entities(recorded):
    path = recorded[0]
    found = entities(path)
    for entity in (
        "/language/chunks",
        "/language/rdt",
        "/planner/behaviour",
        "/trial/start",
        "/trial/end",
        "/trial/snapshot",
        "/trial/record",
        "/sensor/snapshot",
    ):
        assert entity in found, entity
    ((_, _, [doc]),) = rows(path, "/language/chunks", "TextDocument:text")
    assert "FURTP" in doc and "behind the couch" in doc
    ((_, _, [doc]),) = rows(path, "/language/rdt", "TextDocument:text")
    assert "couch" in doc and "behind" in doc and "| frame |" in doc
    behaviour = rows(path, "/planner/behaviour", "TextLog:text")
    assert [t for _, _, [t] in behaviour] == [
        f"enter_room / go_to_door node 0 tick {i}" for i in range(6)
    ]
    ((_, _, [record]),) = rows(path, "/trial/record", "TextLog:text")
    assert '"status": "succeeded"' in record
    ((_, _, [end]),) = rows(path, "/trial/end", "TextLog:text")
    assert end.startswith("arrived")
    ((_, _, [snap]),) = rows(path, "/trial/snapshot", "TextLog:text")
    assert snap.startswith("success")
    ((_, _, [blob]),) = rows(path, "/sensor/snapshot", "EncodedImage:blob")
    assert bytes(blob) == png()


def test_raw_samples_round_trip_byte_exact(recorded):
    path, samples = recorded[0], recorded[1]
    raw = read_raw_samples(path)
    assert [(s.key, s.payload) for s in raw] == samples
    assert GARBAGE in [s.payload for s in raw]
    assert [s.seq for s in raw] == list(range(len(samples)))
    assert [s.wall_s for s in raw] == pytest.approx(
        [1000.0 + 0.01 * i for i in range(len(samples))]
    )
    assert all(s.complete for s in raw)


def test_samples_outside_any_trial_go_to_the_outside_trials_file(tmp_path: Path):
    recorder = Recorder(tmp_path, WORLD)
    odom = keys.key(ROBOT, keys.ODOM)
    samples = [
        (keys.key(ROBOT, keys.INSTRUCTION), b"bring me the fork"),
        (odom, b""),  # empty payload: undecodable but kept
        (odom, encode(ErrorEvent(robot=ROBOT, trial="", service="x", key="k", error="e"))),
        (odom, b"\x00" * (Odometry.MAX_BYTES + 1)),  # oversized
        (keys.key(ROBOT, "some/new_stream"), b"\x01\x02"),  # unknown stream: kept, silent
        (keys.error_key(ROBOT, "recorder"), GARBAGE),  # bad error event: never reported
        (
            keys.error_key(ROBOT, "planner"),
            encode(ErrorEvent(robot=ROBOT, trial="", service="planner", key=odom, error="boom")),
        ),
        ("fetch/nokey", b"x"),
    ]
    problems, saved = feed(recorder, samples)
    assert saved == []
    assert [(p.robot, p.key, p.error) for p in problems] == [
        (ROBOT, odom, "decode_error"),
        (ROBOT, odom, "decode_error"),
        (ROBOT, odom, "decode_error"),
        ("unknown", "fetch/nokey", "bad_key"),
    ]
    assert "schema" in problems[1].detail and "exceeds" in problems[2].detail
    assert recorder.close_all() == []
    untracked = tmp_path / f"{ROBOT}-outside_trials.rrd"
    assert [(s.key, s.payload) for s in read_raw_samples(untracked)] == samples[:-1]
    assert [
        (s.key, s.payload) for s in read_raw_samples(tmp_path / "unknown-outside_trials.rrd")
    ] == samples[-1:]
    ((_, _, [text]),) = rows(untracked, "/errors", "TextLog:text")
    assert text.startswith("[planner]") and "boom" in text
    ((_, _, [text]),) = rows(untracked, "/language/instruction", "TextLog:text")
    assert text.startswith("bring me the fork")
    assert "/world/map/walls" in entities(untracked)


def test_a_new_trial_closes_the_previous_one(tmp_path: Path):
    recorder = Recorder(tmp_path, WORLD)
    first = trial_samples("t1", garbage=False)[:5]  # no TrialRecord
    problems, saved = feed(recorder, first)
    assert problems == [] and saved == []
    start2 = (
        keys.key(ROBOT, keys.TRIAL_START),
        encode(trial_start("x", robot=ROBOT, trial="t2")),
    )
    out = recorder.handle(*start2)
    assert [(s.trial, s.samples) for s in out.saved] == [("t1", 5)]
    assert len(RrdReader(tmp_path / f"{ROBOT}-t1-fork.rrd").store()) > 0  # footer written
    again = recorder.handle(*start2)  # a repeated TrialStart does not restart the file
    assert again.saved == [] and recorder.trials[ROBOT].samples == 2
    closed = recorder.close_all()
    assert [(s.trial, s.samples) for s in closed] == [("t2", 2)]
    assert [s.payload for s in read_raw_samples(tmp_path / f"{ROBOT}-t2-fork.rrd")] == [
        start2[1]
    ] * 2


def test_robots_are_recorded_separately(tmp_path: Path):
    recorder = Recorder(tmp_path, WORLD)
    a, b = trial_samples("ta", robot="robot_a"), trial_samples("tb", robot="robot_b")
    mixed = [s for pair in zip(a, b, strict=True) for s in pair]
    _problems, saved = feed(recorder, mixed)
    assert sorted(s.trial for s in saved) == ["ta", "tb"]
    assert [(s.key, s.payload) for s in read_raw_samples(tmp_path / "robot_a-ta-fork.rrd")] == a
    assert [(s.key, s.payload) for s in read_raw_samples(tmp_path / "robot_b-tb-fork.rrd")] == b


def test_existing_files_are_never_overwritten(tmp_path: Path):
    (tmp_path / f"{ROBOT}-t1-fork.rrd").write_bytes(b"older recording")
    recorder = Recorder(tmp_path, WORLD)
    _problems, saved = feed(recorder, trial_samples("t1"))
    assert [s.path for s in saved] == [str(tmp_path / f"{ROBOT}-t1-fork-1.rrd")]
    assert (tmp_path / f"{ROBOT}-t1-fork.rrd").read_bytes() == b"older recording"


def test_hostile_trial_ids_stay_in_the_out_dir(tmp_path: Path):
    path = recording_path(tmp_path, "robot1", "../../etc/passwd")
    assert path.parent == tmp_path and path.name == "robot1-_.._etc_passwd.rrd"
    recorder = Recorder(tmp_path / "out", WORLD)
    start = encode(trial_start("t", robot=ROBOT, trial="../x y"))
    recorder.handle(keys.key(ROBOT, keys.TRIAL_START), start)
    recorder.close_all()
    assert [p.name for p in (tmp_path / "out").iterdir()] == [f"{ROBOT}-_x_y-fork.rrd"]
    (entry,) = RrdReader(tmp_path / "out" / f"{ROBOT}-_x_y-fork.rrd").recordings()
    assert entry.recording_id == "../x y"


def test_flushed_data_is_readable_while_the_file_is_open(tmp_path: Path):
    recorder = Recorder(tmp_path, WORLD)
    samples = trial_samples("t1")[:6]
    feed(recorder, samples)
    recorder.flush()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # "no footer": the file is still being written
        raw = read_raw_samples(tmp_path / f"{ROBOT}-t1-fork.rrd")
    assert [(s.key, s.payload) for s in raw] == samples
    recorder.close_all()


def test_recording_saved_is_a_valid_message(recorded):
    saved = recorded[3][0]
    assert decode(encode(saved), RecordingSaved) == saved


def test_view_cone_geometry():
    cone = view_cone(1.0, 2.0, 0.0, 90.0, 2.0, arc_points=3)
    assert cone == [
        (1.0, 2.0),
        pytest.approx((1 + math.sqrt(2), 2 - math.sqrt(2))),
        pytest.approx((3.0, 2.0)),
        pytest.approx((1 + math.sqrt(2), 2 + math.sqrt(2))),
        (1.0, 2.0),
    ]
