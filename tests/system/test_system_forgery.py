"""Forged messages change nothing that bounds checking can catch (the default profile: no
authentication): the forgeries of a loopback client, sent in the middle of a real trial on
the in-memory bus (the very nodes the services run), leave its record as it is without them:
no non-finite number, no pose off the map, no record of another trial, strict JSON."""

from __future__ import annotations

import dataclasses
import json

import msgpack
import pytest

from services.experiment.inprocess import InMemoryMesh
from services.experiment.watch import TrialRequest
from services.reasoner.node import ReasonerNode
from shared import keys
from shared.codec import encode, to_dict
from shared.errors import OutOfBounds
from shared.schema import (
    ErrorEvent,
    Instruction,
    Odometry,
    Pose,
    RecordingSaved,
    SensorSnapshot,
    Status,
    TrialEnd,
    TrialStart,
    VelocityCommand,
)
from shared.worlds import Worlds
from tests.factories import furniture, grounding_query

FIG1 = "the fork is in the living room on the right on the table to the right side behind the couch"
REQ = TrialRequest(id="fig1", scenario="fork", text=FIG1, mode="verified", object="fork")
ROBOT = "robot1"
SKIP = ("wall_duration_s", "recording")


def plain(record) -> dict:
    return {k: v for k, v in to_dict(record).items() if k not in SKIP}


@pytest.fixture(scope="module")
def baseline() -> dict:
    mesh = InMemoryMesh(Worlds())
    try:
        rec = mesh.run(REQ)
    finally:
        mesh.close()
    assert rec.status == Status.SUCCEEDED and rec.path_length_m > 1.0
    return plain(rec)


def odom(trial: str, tick: int, x: float, y: float = 1.0, **kw) -> bytes:
    msg = Odometry(
        robot=ROBOT, trial=trial, stamp_s=tick / 10, tick=tick, x_m=x, y_m=y, yaw_rad=0.0,
        v_mps=0.0, w_radps=0.0, **kw,
    )  # fmt: skip
    return encode(msg)


def raw_odom(trial: str, tick: int, x: float) -> bytes:
    """An odometry map the codec's encoder would not write (a number out of every bound)."""
    data = to_dict(msgpack.unpackb(odom(trial, tick, 1.0)) and Odometry(
        robot=ROBOT, trial=trial, stamp_s=tick / 10, tick=tick, x_m=1.0, y_m=1.0, yaw_rad=0.0,
        v_mps=0.0, w_radps=0.0,
    ))  # fmt: skip
    data["x_m"] = x
    return msgpack.packb(data)


def forgeries(trial: str, tick: int) -> list[tuple[str, bytes]]:
    """Every forgery of the issue, for the running trial at ``tick``."""
    snap = SensorSnapshot(
        robot=ROBOT, trial=trial, stamp_s=tick / 10, status=Status.SUCCEEDED, message="forged",
        x_m=1.0, y_m=1.0, yaw_rad=0.0, target_object="fork", furniture_in_view=[],
        objects_in_view=["fork"], success=True, png=b"",
    )  # fmt: skip
    end = TrialEnd(robot=ROBOT, trial=trial, stamp_s=tick / 10, status="i win", message="forged")
    late_end = dataclasses.replace(end, status=Status.ABORTED, stamp_s=tick / 10 + 50.0)
    start = TrialStart(robot=ROBOT, trial="old-trial", text="x", world="two_room_home",
                       scenario="fork")  # fmt: skip
    replay = dataclasses.replace(start, trial=trial)
    rec = RecordingSaved(robot=ROBOT, trial=trial, path="/etc/passwd", samples=1)
    fast = VelocityCommand(robot=ROBOT, trial=trial, stamp_s=tick / 10, tick=tick, v_mps=1e6,
                           w_radps=0.0)  # fmt: skip
    return [
        (keys.SNAPSHOT, encode(snap)),  # success before the end
        (keys.TRIAL_END, encode(end)),  # any status string
        (keys.TRIAL_END, encode(late_end)),  # stamped long after the trial's last tick
        (keys.ODOM, odom(trial, tick + 1, 1e6)),  # a pose off the map
        (keys.ODOM, raw_odom(trial, tick + 2, 1e308)),  # a number out of every bound
        (keys.ODOM, odom(trial, tick, 3.0)),  # a second sample of a tick
        (keys.ODOM, odom("another-trial", tick + 1, 3.0)),  # another trial's
        (keys.RECORDING, encode(rec)),  # a path that is not this trial's recording
        (keys.TRIAL_START, encode(start)),  # a start while the robot is busy
        (keys.TRIAL_START, encode(replay)),  # the running trial's start, replayed
        (keys.CMD_VEL, encode(fast)),  # a speed out of bounds
        (
            keys.INSTRUCTION,
            encode(Instruction(robot=ROBOT, trial="second", text=FIG1, scenario="fork")),
        ),
    ]


def forged_run(at_tick: int = 20, only: tuple[str, ...] = ()) -> tuple[dict, list[ErrorEvent]]:
    mesh = InMemoryMesh(Worlds())
    sent = []
    errors: list[ErrorEvent] = []

    def tap(key_expr: str, payload: bytes) -> None:
        robot, stream = keys.parse(key_expr)
        if stream == keys.ODOM and not sent:
            o = msgpack.unpackb(payload)
            if o["tick"] == at_tick:
                sent.append(True)
                for s, p in forgeries(o["trial"], at_tick):
                    if not only or s in only:
                        mesh.bus.queue.append((keys.key(ROBOT, s), p))
        elif stream.startswith("error/"):
            from shared.codec import decode

            errors.append(decode(payload, ErrorEvent, key_expr))

    mesh.bus.tap(tap)
    try:
        rec = mesh.run(REQ)
    finally:
        mesh.close()
    assert sent, "the forgeries were sent"
    return plain(rec), errors


def test_forgeries_in_the_middle_of_a_trial_change_nothing(baseline: dict):
    rec, errors = forged_run()
    assert rec == baseline
    line = json.dumps(rec, allow_nan=False)  # strict JSON: no NaN, no Infinity
    assert "Infinity" not in line and "NaN" not in line
    kinds = {(e.service, e.error) for e in errors}
    # each forgery a node could judge was refused with an error event, never silently
    assert ("perception", "decode_error") in kinds  # the bogus status, the 1e308 number
    assert ("perception", "out_of_bounds") in kinds  # the pose off the map, the tick again
    assert ("simulator", "busy") in kinds and ("planner", "busy") in kinds
    assert ("simulator", "decode_error") in kinds  # the speed of 1e6 m/s
    second = [e for e in errors if e.trial == "second" and e.error == "busy"]
    assert {e.service for e in second} >= {"simulator", "planner", "perception"}


def test_a_busy_robot_refuses_a_second_instruction_and_its_trial_goes_on(baseline: dict):
    rec, errors = forged_run(only=(keys.INSTRUCTION,))
    assert rec == baseline
    busy = [e for e in errors if e.error == "busy"]
    assert [e.service for e in busy] == ["parser"]  # refused at the front door, replied to
    assert busy[0].trial == "second" and REQ.trial_id in busy[0].detail


def test_a_forged_grounding_query_with_huge_tables_is_refused_at_once():
    """The 1,163-byte query with 110 m tables that kept the reasoner busy for 26 s."""
    big = [
        furniture("table", id=f"t{i}", x_m=5.0 + i, y_m=3.0, size_x_m=110.0, size_y_m=110.0)
        for i in range(3)
    ]
    q = grounding_query(
        furniture=big, robot=ROBOT, trial="t", entry=Pose(x_m=6.0, y_m=3.0, yaw_rad=0.0)
    )
    with pytest.raises(OutOfBounds, match="larger than the home"):
        ReasonerNode(Worlds()).answer_ground(q)


def test_a_forged_odometry_of_a_huge_pose_is_refused_by_the_codec():
    from shared.codec import decode
    from shared.errors import DecodeError

    with pytest.raises(DecodeError, match="x_m"):
        decode(raw_odom("t", 1, 1e308), Odometry, "fetch/robot1/odom")
    with pytest.raises(DecodeError, match="x_m"):
        decode(odom("t", 1, 1e6), Odometry, "fetch/robot1/odom")
