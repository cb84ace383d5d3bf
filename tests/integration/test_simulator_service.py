"""The simulator service over a real router: lock-step ticks, budget, real-time, bad input.

Uses the ``router`` and ``client`` fixtures of ``tests/integration/conftest.py``; every test
runs its own simulator process (``python -m services.simulator``) so that no two simulators
answer the same trial, and stops it with SIGTERM. Robot ids are unique per test because the
router is shared by the whole test session.
"""

from __future__ import annotations

import queue
import signal
import subprocess
import sys
import time
import uuid
from collections.abc import Callable, Iterator
from pathlib import Path

import msgpack
import pytest
import zenoh

from shared import keys
from shared.codec import decode, encode
from shared.schema import (
    ErrorEvent,
    Message,
    Odometry,
    Status,
    TrialEnd,
    TrialStart,
    VelocityCommand,
)
from shared.world import load_world

REPO = Path(__file__).resolve().parents[2]
SERVICE = "simulator"
SPEC = load_world().robot

BLOCK = zenoh.CongestionControl.BLOCK  # never let a test's own input be dropped


# --- helpers --------------------------------------------------------------------------------


def new_robot() -> str:
    return f"simtest_{uuid.uuid4().hex[:8]}"


class Inbox:
    """Samples of one key expression, decoded as ``cls`` when taken."""

    def __init__(self, session: zenoh.Session, key_expr: str, cls: type[Message]) -> None:
        self.key_expr, self.cls = key_expr, cls
        self._queue: queue.Queue[tuple[str, bytes]] = queue.Queue()
        self._sub = session.declare_subscriber(
            key_expr, lambda s: self._queue.put((str(s.key_expr), s.payload.to_bytes()))
        )

    def get(self, timeout: float = 10.0):
        try:
            key_expr, payload = self._queue.get(timeout=timeout)
        except queue.Empty:
            raise AssertionError(f"nothing on {self.key_expr} within {timeout} s") from None
        return decode(payload, self.cls, key_expr)

    def get_until(self, predicate: Callable[[Message], bool], timeout: float = 10.0):
        deadline = time.monotonic() + timeout
        while True:
            msg = self.get(max(0.01, deadline - time.monotonic()))
            if predicate(msg):
                return msg

    def none_within(self, timeout: float) -> bool:
        try:
            self._queue.get(timeout=timeout)
        except queue.Empty:
            return True
        return False

    def close(self) -> None:
        self._sub.undeclare()


def simulator_alive(session: zenoh.Session) -> bool:
    replies = session.liveliness().get(keys.alive(SERVICE), timeout=2.0)
    return any(reply.ok is not None for reply in replies)


def wait_for(predicate: Callable[[], bool], timeout: float = 15.0) -> bool:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if predicate():
            return True
        time.sleep(0.05)
    return predicate()


class SimulatorProcess:
    def __init__(self, router: str, log_path: Path, *extra: str) -> None:
        self.log_path = log_path
        with open(log_path, "wb") as log:  # the child keeps its own descriptor
            self.proc = subprocess.Popen(
                [sys.executable, "-m", "services.simulator", "--router", router, *extra],
                cwd=REPO,
                stdout=log,
                stderr=subprocess.STDOUT,
            )

    def log(self) -> str:
        return self.log_path.read_text(errors="replace")

    def sigterm(self, timeout: float = 10.0) -> int | None:
        """SIGTERM the process; its exit code, or None (after a kill) if it ignored it."""
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
            try:
                self.proc.wait(timeout)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait(5)
                return None
        return self.proc.returncode


@pytest.fixture()
def start_simulator(
    router: str, client: zenoh.Session, tmp_path: Path
) -> Iterator[Callable[..., SimulatorProcess]]:
    """Start ``python -m services.simulator [args]``, ready once its liveliness token shows."""
    started: list[SimulatorProcess] = []

    def start(*extra: str) -> SimulatorProcess:
        sim = SimulatorProcess(router, tmp_path / f"simulator{len(started)}.log", *extra)
        started.append(sim)
        ready = wait_for(lambda: sim.proc.poll() is not None or simulator_alive(client))
        assert ready and sim.proc.poll() is None, f"simulator did not start:\n{sim.log()}"
        return sim

    yield start
    for sim in started:
        code = sim.sigterm()
        assert code == 0, f"simulator exit code {code} after SIGTERM:\n{sim.log()}"
    # Its token goes with it, so the next test's readiness check is not fooled.
    assert wait_for(lambda: not simulator_alive(client), timeout=10.0)


def put(session: zenoh.Session, robot: str, stream: str, payload: Message | bytes) -> None:
    session.put(
        keys.key(robot, stream),
        payload if isinstance(payload, bytes) else encode(payload),
        congestion_control=BLOCK,
    )


def trial_start(robot: str, trial: str, scenario: str = "fork") -> TrialStart:
    return TrialStart(
        robot=robot, trial=trial, text="find the fork", world="two_room_home", scenario=scenario
    )


def command(robot: str, trial: str, tick: int, v: float = 0.5, w: float = 0.0):
    return VelocityCommand(
        robot=robot, trial=trial, stamp_s=tick * 0.1, tick=tick, v_mps=v, w_radps=w
    )


# --- tests ----------------------------------------------------------------------------------


def test_lockstep_trial_advances_and_ends(client, start_simulator):
    start_simulator()
    robot, trial = new_robot(), "trial_a"
    odom = Inbox(client, keys.key(robot, keys.ODOM), Odometry)
    errors = Inbox(client, keys.error_key(robot, SERVICE), ErrorEvent)
    try:
        put(client, robot, keys.TRIAL_START, trial_start(robot, trial))
        first = odom.get()
        assert (first.robot, first.trial, first.tick, first.stamp_s) == (robot, trial, 0, 0.0)
        assert (first.x_m, first.y_m) == pytest.approx((SPEC.start_x_m, SPEC.start_y_m))
        for k in range(20):
            put(client, robot, keys.CMD_VEL, command(robot, trial, k, v=0.5))
            msg = odom.get()
            assert (msg.tick, msg.trial) == (k + 1, trial)
            assert msg.stamp_s == pytest.approx((k + 1) * 0.1)
        assert msg.y_m - SPEC.start_y_m == pytest.approx(1.0, abs=0.01)
        assert msg.v_mps == pytest.approx(0.5, abs=1e-3)

        put(client, robot, keys.CMD_VEL, command(robot, trial, 3))  # stale tick
        put(client, robot, keys.CMD_VEL, command(robot, "other_trial", 20))
        assert odom.none_within(0.5)
        put(client, robot, keys.CMD_VEL, command(robot, trial, 20, v=0.0, w=1.0))
        msg = odom.get()
        assert msg.tick == 21 and msg.w_radps == pytest.approx(1.0, abs=1e-3)

        put(
            client,
            robot,
            keys.TRIAL_END,
            TrialEnd(robot=robot, trial=trial, stamp_s=2.1, status=Status.ARRIVED, message="done"),
        )
        # Samples of different keys may reach the service's queue in either order (each
        # subscriber has its own callback thread), so prove the end was handled first: a
        # bad payload on the same key is reported only after it.
        put(client, robot, keys.TRIAL_END, b"\xc1 marker")
        assert errors.get().key == keys.key(robot, keys.TRIAL_END)
        put(client, robot, keys.CMD_VEL, command(robot, trial, 21))
        assert odom.none_within(0.5)  # no more odometry after the trial ended

        put(client, robot, keys.TRIAL_START, trial_start(robot, "trial_b"))
        again = odom.get()
        assert (again.trial, again.tick, again.contacts) == ("trial_b", 0, 0)
        assert (again.x_m, again.y_m) == pytest.approx((SPEC.start_x_m, SPEC.start_y_m))
    finally:
        odom.close()
        errors.close()


def test_two_robots_tick_independently(client, start_simulator):
    start_simulator()
    a, b = new_robot(), new_robot()
    odom_a = Inbox(client, keys.key(a, keys.ODOM), Odometry)
    odom_b = Inbox(client, keys.key(b, keys.ODOM), Odometry)
    try:
        put(client, a, keys.TRIAL_START, trial_start(a, "ta"))
        put(client, b, keys.TRIAL_START, trial_start(b, "tb"))
        assert odom_a.get().tick == 0 and odom_b.get().tick == 0
        for k in range(10):
            put(client, a, keys.CMD_VEL, command(a, "ta", k, v=0.5))
            assert odom_a.get().tick == k + 1
        put(client, b, keys.CMD_VEL, command(b, "tb", 0, v=0.0, w=1.0))
        msg_b = odom_b.get()
        assert (msg_b.robot, msg_b.trial, msg_b.tick) == (b, "tb", 1)
        assert msg_b.y_m == pytest.approx(SPEC.start_y_m, abs=1e-6)
        assert odom_b.none_within(0.2)  # a's ticks never show on b's key
    finally:
        odom_a.close()
        odom_b.close()


def test_budget_timeout_and_lockstep_throughput(client, start_simulator):
    """A whole 300 s trial answered by a trivial controller; prints ticks per second."""
    start_simulator("--max-sim-s", "300")
    robot, trial = new_robot(), "long"
    odom = Inbox(client, keys.key(robot, keys.ODOM), Odometry)
    ends = Inbox(client, keys.key(robot, keys.TRIAL_END), TrialEnd)
    pub = client.declare_publisher(keys.key(robot, keys.CMD_VEL))
    try:
        put(client, robot, keys.TRIAL_START, trial_start(robot, trial))
        msg = odom.get()
        t0 = time.perf_counter()
        while True:
            pub.put(encode(command(robot, trial, msg.tick, v=0.3, w=0.4)))
            msg = odom.get()
            if msg.tick == 3000:
                break
        elapsed = time.perf_counter() - t0
        print(
            f"\nlock-step throughput over the bus: {3000 / elapsed:.0f} ticks/s "
            f"(3000 ticks in {elapsed:.2f} s)"
        )
        assert msg.stamp_s == pytest.approx(300.0)
        end = ends.get()
        assert (end.robot, end.trial, end.status) == (robot, trial, Status.TIMEOUT)
        assert end.message == "simulated-time budget of 300 s exhausted"
        assert end.stamp_s == pytest.approx(300.0)
        pub.put(encode(command(robot, trial, 3000)))
        assert odom.none_within(0.5)  # stopped
    finally:
        pub.undeclare()
        odom.close()
        ends.close()


def test_realtime_mode_ticks_on_its_own_and_times_out(client, start_simulator):
    start_simulator("--realtime", "--max-sim-s", "3")
    robot, trial = new_robot(), "rt"
    odom = Inbox(client, keys.key(robot, keys.ODOM), Odometry)
    ends = Inbox(client, keys.key(robot, keys.TRIAL_END), TrialEnd)
    try:
        put(client, robot, keys.TRIAL_START, trial_start(robot, trial))
        assert odom.get().tick == 0
        moving = None
        for _ in range(10):  # keep a fresh command in place: the robot drives
            put(client, robot, keys.CMD_VEL, command(robot, trial, 0, v=0.5))
            msg = odom.get()
            if msg.v_mps == pytest.approx(0.5, abs=1e-3):
                moving = msg
        assert moving is not None and moving.y_m > SPEC.start_y_m
        # No more commands: once the last is older than 0.5 s the robot stands still.
        stopped = odom.get_until(lambda m: abs(m.v_mps) < 1e-6)
        assert stopped.tick > moving.tick
        last = odom.get_until(lambda m: m.tick == 30)
        assert abs(last.v_mps) < 1e-6
        end = ends.get()
        assert (end.trial, end.status) == (trial, Status.TIMEOUT)
        assert end.message == "simulated-time budget of 3 s exhausted"
        assert odom.none_within(0.5)
    finally:
        odom.close()
        ends.close()


def _oversized(cls: type[Message]) -> bytes:
    return msgpack.packb({"schema": cls.SCHEMA, "pad": "x" * (cls.MAX_BYTES + 1)})


@pytest.mark.parametrize("stream", [keys.CMD_VEL, keys.TRIAL_START, keys.TRIAL_END])
def test_bad_input_is_reported_and_survived(client, start_simulator, stream):
    start_simulator()
    robot, trial = new_robot(), "trial_bad"
    key_expr = keys.key(robot, stream)
    odom = Inbox(client, keys.key(robot, keys.ODOM), Odometry)
    errors = Inbox(client, keys.error_key(robot, SERVICE), ErrorEvent)
    cls = {keys.CMD_VEL: VelocityCommand, keys.TRIAL_START: TrialStart, keys.TRIAL_END: TrialEnd}[
        stream
    ]
    bad_inputs = {
        "garbage": b"\xc1\xc1 not msgpack \xff",
        "wrong schema": encode(
            Odometry(
                robot=robot,
                trial=trial,
                tick=0,
                x_m=0.0,
                y_m=0.0,
                yaw_rad=0.0,
                v_mps=0.0,
                w_radps=0.0,
            )
        ),
        "missing field": msgpack.packb({"schema": cls.SCHEMA, "robot": robot, "trial": trial}),
        "oversized": _oversized(cls),
    }
    assert len(bad_inputs["oversized"]) > VelocityCommand.MAX_BYTES
    try:
        put(client, robot, keys.TRIAL_START, trial_start(robot, trial))
        assert odom.get().tick == 0
        for tick, (what, payload) in enumerate(bad_inputs.items()):
            put(client, robot, stream, payload)
            event = errors.get()
            assert (event.robot, event.service, event.key) == (robot, SERVICE, key_expr), what
            assert event.error == "decode_error", what
            assert key_expr in event.detail, what
            assert simulator_alive(client), what
            # The next valid command is handled: the trial goes on undisturbed.
            put(client, robot, keys.CMD_VEL, command(robot, trial, tick))
            assert odom.get().tick == tick + 1, what
        assert errors.none_within(0.2)
    finally:
        odom.close()
        errors.close()


def test_unknown_scenario_is_an_error_and_starts_no_trial(client, start_simulator):
    start_simulator()
    robot = new_robot()
    odom = Inbox(client, keys.key(robot, keys.ODOM), Odometry)
    errors = Inbox(client, keys.error_key(robot, SERVICE), ErrorEvent)
    try:
        put(client, robot, keys.TRIAL_START, trial_start(robot, "t_bad", scenario="unicorn"))
        event = errors.get()
        assert (event.error, event.trial, event.key) == (
            "unknown_scenario",
            "t_bad",
            keys.key(robot, keys.TRIAL_START),
        )
        assert "unicorn" in event.detail
        put(client, robot, keys.CMD_VEL, command(robot, "t_bad", 0))
        assert odom.none_within(0.5)
        put(client, robot, keys.TRIAL_START, trial_start(robot, "t_ok", scenario="mug"))
        assert (odom.get().trial, simulator_alive(client)) == ("t_ok", True)
    finally:
        odom.close()
        errors.close()
