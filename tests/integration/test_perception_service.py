"""The perception service over a real router: percepts per tick, the snapshot, bad input.

Uses the ``router`` and ``client`` fixtures of ``tests/integration/conftest.py``; the service
runs as its own process (``python -m services.perception``).
"""

from __future__ import annotations

import math
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Callable, Iterator
from pathlib import Path

import cv2
import msgpack
import numpy as np
import pytest
import zenoh

from shared import keys
from shared.bus import open_client
from shared.codec import decode, encode, to_dict
from shared.schema import (
    ErrorEvent,
    Message,
    Odometry,
    Percepts,
    SensorSnapshot,
    Status,
    TrialEnd,
    TrialStart,
    VelocityCommand,
)

REPO = Path(__file__).resolve().parents[2]
SERVICE = "perception"
START_POSE = (6.0, 0.6, math.pi / 2)
FORK_POSE = (10.1, 4.95, -math.pi / 2)  # north of the sofa table facing south, 1.3 m away

BLOCK = zenoh.CongestionControl.BLOCK  # never let a test's own input be dropped


def start_service(router: str, log_path: Path) -> subprocess.Popen:
    log = open(log_path, "wb")  # noqa: SIM115 - the child holds it; closed when we exit
    try:
        return subprocess.Popen(
            [sys.executable, "-m", "services.perception", "--router", router],
            cwd=REPO,
            stdout=log,
            stderr=subprocess.STDOUT,
        )
    finally:
        log.close()


def sigterm(proc: subprocess.Popen, timeout: float = 10.0) -> int | None:
    """SIGTERM ``proc``; its exit code, or None (after killing it) if it ignored the signal."""
    if proc.poll() is None:
        proc.send_signal(signal.SIGTERM)
        try:
            proc.wait(timeout)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait(5)
            return None
    return proc.returncode


def wait_until(predicate: Callable[[], bool], timeout: float = 10.0) -> bool:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if predicate():
            return True
        time.sleep(0.02)
    return predicate()


def token_present(session: zenoh.Session) -> bool:
    alive = keys.alive(SERVICE)
    return any(
        r.ok is not None and str(r.ok.key_expr) == alive
        for r in session.liveliness().get(alive, timeout=2.0)
    )


class Inbox:
    """Every sample under ``fetch/<robot>/**``, decoded on demand."""

    def __init__(self, session: zenoh.Session, robot: str) -> None:
        self.robot = robot
        self._samples: list[tuple[str, bytes]] = []
        self._lock = threading.Lock()
        self._sub = session.declare_subscriber(f"{keys.ROOT}/{robot}/**", self._on)

    def _on(self, sample: zenoh.Sample) -> None:
        with self._lock:
            self._samples.append((str(sample.key_expr), sample.payload.to_bytes()))

    def messages(self, key_expr: str, cls: type[Message]) -> list:
        with self._lock:
            payloads = [p for k, p in self._samples if k == key_expr]
        return [decode(p, cls, key_expr) for p in payloads]

    def wait(
        self,
        key_expr: str,
        cls: type[Message],
        pred: Callable = lambda m: True,
        timeout: float = 10.0,
    ):
        found: list = []

        def check() -> bool:
            found[:] = [m for m in self.messages(key_expr, cls) if pred(m)]
            return bool(found)

        assert wait_until(check, timeout), f"no {cls.__name__} on {key_expr}"
        return found[-1]

    def percepts(self, pred: Callable = lambda m: True) -> Percepts:
        return self.wait(keys.key(self.robot, keys.PERCEPTS), Percepts, pred)

    def snapshot(self) -> SensorSnapshot:
        return self.wait(keys.key(self.robot, keys.SNAPSHOT), SensorSnapshot)

    def error(self) -> ErrorEvent:
        return self.wait(keys.error_key(self.robot, SERVICE), ErrorEvent)

    def errors(self) -> list[ErrorEvent]:
        return self.messages(keys.error_key(self.robot, SERVICE), ErrorEvent)

    def close(self) -> None:
        self._sub.undeclare()


def odom(robot: str, tick: int, pose: tuple[float, float, float], trial: str = "t1") -> Odometry:
    return Odometry(
        robot=robot,
        trial=trial,
        stamp_s=tick * 0.1,
        tick=tick,
        x_m=pose[0],
        y_m=pose[1],
        yaw_rad=pose[2],
        v_mps=0.0,
        w_radps=0.0,
    )


def put(session: zenoh.Session, robot: str, stream: str, payload: bytes | Message) -> None:
    data = encode(payload) if isinstance(payload, Message) else payload
    session.put(keys.key(robot, stream), data)


def connect(session: zenoh.Session, robot: str, inbox: Inbox) -> None:
    """Publish odometry until percepts come back: routes exist both ways from here on."""

    attempts = iter(range(1000))

    def answered() -> bool:
        # a warm-up trial of its own per attempt, ended: the robot is free afterwards
        trial = f"warmup{next(attempts)}"
        start = TrialStart(
            robot=robot, trial=trial, text="x", world="two_room_home", scenario="fork"
        )
        put(session, robot, keys.TRIAL_START, start)
        put(session, robot, keys.ODOM, odom(robot, 0, START_POSE, trial=trial))
        ok = wait_until(lambda: bool(inbox.messages(keys.key(robot, keys.PERCEPTS), Percepts)), 0.3)
        put(
            session,
            robot,
            keys.TRIAL_END,
            TrialEnd(robot=robot, trial=trial, status=Status.ABORTED, message="warm-up"),
        )
        return ok

    assert wait_until(answered, 15.0), f"the service never answered odometry for {robot}"
    time.sleep(0.3)  # the warm-up's snapshot and any late sample of it
    with inbox._lock:
        inbox._samples.clear()


@pytest.fixture(scope="module")
def service(router: str, tmp_path_factory: pytest.TempPathFactory) -> Iterator[Path]:
    log = tmp_path_factory.mktemp("perception") / "perception.log"
    proc = start_service(router, log)
    probe = open_client(router=router)
    try:
        assert wait_until(lambda: token_present(probe) or proc.poll() is not None, 20.0)
        assert proc.poll() is None, f"service died: {log.read_text()}"
        yield log
    finally:
        probe.close()
        code = sigterm(proc)
    assert code == 0, f"service exit {code} after SIGTERM: {log.read_text()[-2000:]}"


@pytest.fixture()
def inbox_for(client: zenoh.Session, service: Path) -> Iterator[Callable[[str], Inbox]]:
    opened: list[Inbox] = []

    def make(robot: str) -> Inbox:
        box = Inbox(client, robot)
        opened.append(box)
        connect(client, robot, box)
        return box

    yield make
    for box in opened:
        box.close()


# --- the normal flow -----------------------------------------------------------------------------


def test_percepts_for_every_tick_with_the_odometry_pose(
    client: zenoh.Session, inbox_for: Callable
) -> None:
    robot = "percept_robot"
    inbox = inbox_for(robot)
    put(
        client,
        robot,
        keys.TRIAL_START,
        TrialStart(robot=robot, trial="t1", text="fork", world="two_room_home", scenario="fork"),
    )
    put(client, robot, keys.ODOM, odom(robot, 1, START_POSE))
    p = inbox.percepts(lambda m: m.tick == 1 and m.trial == "t1")
    assert (p.x_m, p.y_m, p.yaw_rad, p.stamp_s) == (*START_POSE, 0.1)
    assert p.furniture == [] and p.objects == []  # published although nothing is in view
    put(client, robot, keys.ODOM, odom(robot, 2, FORK_POSE))
    p = inbox.percepts(lambda m: m.tick == 2 and m.trial == "t1")
    assert "sofa_table" in [f.id for f in p.furniture]
    assert [o.name for o in p.objects] == ["fork"]
    assert inbox.errors() == []


def test_trial_end_arrived_with_the_fork_in_view_succeeds(
    client: zenoh.Session, inbox_for: Callable
) -> None:
    robot = "snapshot_robot"
    inbox = inbox_for(robot)
    put(
        client,
        robot,
        keys.TRIAL_START,
        TrialStart(robot=robot, trial="t2", text="fork", world="two_room_home", scenario="fork"),
    )
    put(client, robot, keys.ODOM, odom(robot, 5, FORK_POSE, trial="t2"))
    inbox.percepts(lambda m: m.tick == 5 and m.trial == "t2")
    put(
        client,
        robot,
        keys.TRIAL_END,
        TrialEnd(
            robot=robot,
            trial="t2",
            stamp_s=0.5,
            status=Status.ARRIVED,
            message="arrived",
            target_furniture="sofa_table",
        ),
    )
    s = inbox.snapshot()
    assert s.success is True and s.status == Status.SUCCEEDED
    assert (s.trial, s.target_object, s.message) == ("t2", "fork", "fork in view on sofa_table")
    assert (s.x_m, s.y_m, s.yaw_rad) == FORK_POSE
    assert "fork" in s.objects_in_view and "sofa_table" in s.furniture_in_view
    img = cv2.imdecode(np.frombuffer(s.png, np.uint8), cv2.IMREAD_COLOR)
    assert img is not None and img.shape[2] == 3


def test_unknown_scenario_is_an_error_event_and_starts_no_trial(
    client: zenoh.Session, inbox_for: Callable
) -> None:
    robot = "scenario_robot"
    inbox = inbox_for(robot)
    put(
        client,
        robot,
        keys.TRIAL_START,
        TrialStart(robot=robot, trial="t3", text="x", world="two_room_home", scenario="unicorn"),
    )
    err = inbox.error()
    assert (err.service, err.error, err.trial) == (SERVICE, "unknown_scenario", "t3")
    assert "unicorn" in err.detail
    put(
        client,
        robot,
        keys.TRIAL_START,
        TrialStart(robot=robot, trial="t4", text="x", world="two_room_home", scenario="mug"),
    )
    put(
        client,
        robot,
        keys.TRIAL_END,
        TrialEnd(robot=robot, trial="t4", status=Status.ARRIVED, message=""),
    )
    assert inbox.snapshot().target_object == "mug"  # the next trial runs as it names


# --- bad input ---------------------------------------------------------------------------------


def valid(stream: str, robot: str) -> Message:
    if stream == keys.ODOM:
        return odom(robot, 9, FORK_POSE, trial="after")
    if stream == keys.TRIAL_START:
        return TrialStart(
            robot=robot, trial="after", text="mug", world="two_room_home", scenario="mug"
        )
    return TrialEnd(robot=robot, trial="after", status=Status.ARRIVED, message="")


def oversized(msg: Message) -> bytes:
    """``msg`` encoded with an unknown padding field: only its size is wrong."""
    data = to_dict(msg)
    data["padding"] = "x" * (type(msg).MAX_BYTES + 10)
    return msgpack.packb(data, use_bin_type=True)


BAD = {
    "garbage": lambda msg: b"\xc1\xc1 definitely not msgpack \xff\x00",
    "wrong_schema": lambda msg: encode(
        VelocityCommand(robot=msg.robot, trial="x", tick=1, v_mps=0.0, w_radps=0.0)
    ),
    "oversized": oversized,
}
REASON = {"garbage": "not msgpack", "wrong_schema": "schema", "oversized": "exceeds"}


@pytest.mark.parametrize("kind", sorted(BAD))
@pytest.mark.parametrize("stream", [keys.ODOM, keys.TRIAL_START, keys.TRIAL_END])
def test_bad_payload_is_reported_and_the_service_keeps_going(
    client: zenoh.Session, inbox_for: Callable, stream: str, kind: str
) -> None:
    robot = f"bad_{stream.replace('/', '_')}_{kind}"
    inbox = inbox_for(robot)
    good = valid(stream, robot)
    client.put(keys.key(robot, stream), BAD[kind](good), congestion_control=BLOCK)
    err = inbox.error()
    assert (err.service, err.key, err.error) == (SERVICE, keys.key(robot, stream), "decode_error")
    assert REASON[kind] in err.detail
    assert token_present(client)

    if stream != keys.TRIAL_START:  # odometry and ends of a trial that has started
        after = TrialStart(
            robot=robot, trial="after", text="x", world="two_room_home", scenario="fork"
        )
        put(client, robot, keys.TRIAL_START, after)
    put(client, robot, stream, good)  # the next valid message is handled
    if stream == keys.ODOM:
        p = inbox.percepts(lambda m: m.trial == "after")
        assert p.tick == 9 and [o.name for o in p.objects] == ["fork"]
    elif stream == keys.TRIAL_START:
        # the service has a thread per subscription, so trial/start and a later odom or
        # trial/end are not ordered: wait until percepts show the mug scenario (no fork)
        ticks = iter(range(10, 1000))

        def switched() -> bool:
            put(client, robot, keys.ODOM, odom(robot, next(ticks), FORK_POSE, trial="after"))
            return wait_until(
                lambda: any(
                    not m.objects
                    for m in inbox.messages(keys.key(robot, keys.PERCEPTS), Percepts)
                    if m.trial == "after"
                ),
                0.3,
            )

        assert wait_until(switched, 10.0)
        put(client, robot, keys.TRIAL_END, valid(keys.TRIAL_END, robot))
        assert inbox.snapshot().target_object == "mug"
    else:
        assert inbox.snapshot().trial == "after"
    assert len(inbox.errors()) == 1
