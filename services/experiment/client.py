"""Run trials through a live mesh over Zenoh: send the instruction, follow the trial with a
:class:`~services.experiment.watch.TrialWatch`, and publish its record.

A trial ended ``aborted`` without a snapshot (the perception service died with it) is
recorded ``END_GRACE_S`` after its end; an instruction the parser refuses (``busy``, or a
bad one) ends the wait at once with the parser's reason. :meth:`MeshClient.run_retrying`
runs an aborted trial once more under a new trial id, once the mesh is whole again.
:meth:`MeshClient.run_ahead` leaves the wait for the trial's recording (its path goes into the
record) to :meth:`MeshClient.recorded`, so a runner can start the robot's next trial while
the recorder closes the last one's file."""

from __future__ import annotations

import dataclasses
import threading
import time

import zenoh

from services.experiment.watch import WATCHED, TrialRequest, TrialWatch
from shared import keys
from shared.codec import decode, encode
from shared.errors import DecodeError
from shared.graph import load_graph
from shared.schema import ErrorEvent, Instruction, Status, TrialEnd, TrialRecord
from shared.worlds import Worlds

END_GRACE_S = 2.0  # an aborted end's snapshot may never come (perception died with it)
WHOLE_WAIT_S = 20.0  # how long a retry waits for every service to be alive again
WAIT_POLL_S = 0.2  # how often a waiting trial looks at its odometry (stalls, deadline)
ODOM_SUFFIX = "/" + keys.ODOM
RECORDING_SUFFIX = "/" + keys.RECORDING
RECORDING_WAIT_S = 10.0  # how long a trial's record waits for its recording's path


@dataclasses.dataclass(frozen=True, kw_only=True)
class Recorded:
    """A trial run and recorded (its record published), its recording's path to come."""

    record: TrialRecord
    watch: TrialWatch


class MeshClient:
    """Follows one robot's trials on the bus (one trial at a time per robot)."""

    def __init__(
        self,
        session: zenoh.Session,
        robot: str,
        default_world: str,
        worlds: Worlds | None = None,
    ) -> None:
        self.session, self.robot, self.default_world = session, robot, default_world
        self.worlds = worlds
        self._watch: TrialWatch | None = None
        self._awaiting: list[TrialWatch] = []  # trials recorded, their recording still to come
        self._end_at: float | None = None
        self._refused = ""
        self._lock = threading.Lock()
        self._changed = threading.Condition(self._lock)
        # direct callbacks (on the network thread) keep the samples' order across keys:
        # a trial's end always reaches us before its snapshot
        self._subs = [
            session.declare_subscriber(
                keys.key(robot, stream), zenoh.handlers.Callback(self._on, indirect=False)
            )
            for stream in WATCHED
        ]
        self._subs.append(
            session.declare_subscriber(
                keys.error_key(robot, "parser"),
                zenoh.handlers.Callback(self._on_error, indirect=False),
            )
        )
        block = zenoh.CongestionControl.BLOCK
        self._pubs = {
            stream: session.declare_publisher(keys.key(robot, stream), congestion_control=block)
            for stream in (keys.INSTRUCTION, keys.TRIAL_RECORD, keys.TRIAL_END)
        }

    def close(self) -> None:
        for s in self._subs:
            s.undeclare()
        for p in self._pubs.values():
            p.undeclare()

    def _on(self, sample: zenoh.Sample) -> None:
        key_expr = str(sample.key_expr)
        with self._changed:
            if self._awaiting and key_expr.endswith(RECORDING_SUFFIX):
                payload = sample.payload.to_bytes()
                for watch in self._awaiting:  # each keeps only its own trial's
                    watch.on_sample(key_expr, payload)
                self._changed.notify_all()
            if self._watch is not None:
                self._watch.on_sample(key_expr, sample.payload.to_bytes())
                if self._watch.end is not None and self._end_at is None:
                    self._end_at = time.monotonic()
                # odometry ends no wait: the waiter sees its count when it looks (every
                # WAIT_POLL_S), and the trial's thread is not woken once per tick
                if not key_expr.endswith(ODOM_SUFFIX):
                    self._changed.notify_all()

    def _on_error(self, sample: zenoh.Sample) -> None:
        """The parser's refusal of this trial's instruction (a busy robot, say)."""
        try:
            ev = decode(sample.payload.to_bytes(), ErrorEvent, str(sample.key_expr))
        except DecodeError:
            return
        with self._changed:
            if self._watch is not None and ev.trial == self._watch.trial:
                self._refused = f"the parser refused the instruction ({ev.error}): {ev.detail}"
                self._changed.notify_all()

    def _finished(self, watch: TrialWatch) -> bool:
        if watch.done or self._refused:
            return True
        if watch.end is not None and watch.end.status == Status.ABORTED:
            return self._end_at is not None and time.monotonic() - self._end_at > END_GRACE_S
        return False

    def _wait(self, watch: TrialWatch, until, timeout_s: float, stall_s: float) -> str:
        """Wait until ``until()``; "" when it came, else why not: the wall-time budget ran
        out, or the trial stalled (odometry stopped for ``stall_s``: a fault or a lost
        sample)."""
        deadline = time.monotonic() + timeout_s
        last_count, last_change = -1, time.monotonic()
        with self._changed:
            while not until():
                now = time.monotonic()
                if now >= deadline:
                    return (
                        f"no outcome within {timeout_s:.0f} s of wall time (last tick "
                        f"{watch.last_tick()}); is every service up?"
                    )
                if len(watch.odom) != last_count:
                    last_count, last_change = len(watch.odom), now
                elif watch.odom and watch.end is None and now - last_change > stall_s:
                    return (
                        f"stalled at tick {watch.last_tick()}: no odometry for "
                        f"{stall_s:.0f} s of wall time"
                    )
                self._changed.wait(WAIT_POLL_S)
        return ""

    def _missing_nodes(self) -> str:
        """Which of the graph's launched nodes hold no liveliness token now (", not alive:
        reasoner"), so a trial that got no outcome names the node that is down."""
        try:
            alive = {
                str(r.ok.key_expr).rsplit("/", 1)[-1]
                for r in self.session.liveliness().get(keys.alive_all(), timeout=2.0)
                if r.ok is not None
            }
        except Exception:  # noqa: BLE001 - a report about a fault must not add one
            return ""
        missing = [n.id for n in load_graph().launched if n.id not in alive]
        return f"; not alive: {', '.join(missing)}" if missing else ""

    def run(
        self,
        req: TrialRequest,
        timeout_s: float = 120.0,
        recording_wait_s: float = RECORDING_WAIT_S,
        stall_s: float = 15.0,
    ) -> TrialRecord:
        """Run one trial: its record, with the path of its recording."""
        return self.recorded(self.run_ahead(req, timeout_s, stall_s), recording_wait_s)

    def run_ahead(
        self, req: TrialRequest, timeout_s: float = 120.0, stall_s: float = 15.0
    ) -> Recorded:
        """Run one trial and publish its record; its recording's path is still to come
        (:meth:`recorded`), so the robot's next trial need not wait for the recorder to
        close this one's file."""
        world = req.world or self.default_world
        watch = TrialWatch(
            robot=self.robot,
            trial=req.trial_id,
            world=self.worlds.get(world) if self.worlds is not None else None,
        )
        with self._lock:
            self._watch, self._end_at, self._refused = watch, None, ""
        t0 = time.monotonic()
        self._pubs[keys.INSTRUCTION].put(
            encode(
                Instruction(
                    robot=self.robot,
                    trial=req.trial_id,
                    text=req.text,
                    world=world,
                    scenario=req.scenario,
                    mode=req.mode,
                    object=req.object,
                )
            )
        )
        lost = self._wait(watch, lambda: self._finished(watch), timeout_s, stall_s)
        lost = lost or self._refused
        if lost and watch.end is None:  # end it on the bus so the simulator stops ticking it
            last = watch.odom[-1] if watch.odom else None
            self._pubs[keys.TRIAL_END].put(
                encode(
                    TrialEnd(
                        robot=self.robot,
                        trial=req.trial_id,
                        stamp_s=last.stamp_s if last else 0.0,
                        status=Status.ABORTED,
                        message="the runner stopped a trial that had no outcome",
                    )
                )
            )
            self._wait(watch, lambda: self._finished(watch), 2.0, stall_s)
        if lost:
            lost += self._missing_nodes()
        record = watch.record(req, world, time.monotonic() - t0, lost)
        with self._lock:
            self._watch = None
            if not watch.refused:  # a refused instruction started no trial: no recording
                self._awaiting.append(watch)
        self._pubs[keys.TRIAL_RECORD].put(encode(record))
        return Recorded(record=record, watch=watch)

    def recorded(self, ran: Recorded, wait_s: float = RECORDING_WAIT_S) -> TrialRecord:
        """The record of a trial :meth:`run_ahead` ran, with its recording's path once the
        recorder has saved it (waiting up to ``wait_s``; without it, after that)."""
        watch = ran.watch
        if not watch.refused:
            self._wait(watch, lambda: watch.recording is not None, wait_s, wait_s)
        with self._lock:
            if watch in self._awaiting:
                self._awaiting.remove(watch)
        if watch.recording is None:
            return ran.record
        return dataclasses.replace(ran.record, recording=watch.recording.path)

    def ready(self, ran: Recorded) -> bool:
        """Whether the recording of a trial :meth:`run_ahead` ran has come (or none will)."""
        with self._lock:
            return ran.watch.recording is not None or bool(ran.watch.refused)

    def alive(self) -> set[str]:
        try:
            replies = self.session.liveliness().get(keys.alive_all(), timeout=2.0)
            return {str(r.ok.key_expr).rsplit("/", 1)[-1] for r in replies if r.ok is not None}
        except Exception:  # noqa: BLE001 - a session between two routers
            return set()

    def wait_whole(self, timeout_s: float = WHOLE_WAIT_S) -> bool:
        """Wait until every launched node of the graph holds its liveliness token."""
        expected = {n.id for n in load_graph().launched}
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            if expected <= self.alive():
                return True
            time.sleep(0.2)
        return False

    def run_retrying(self, req: TrialRequest, retries: int = 1, **kw) -> Recorded:
        """``run_ahead(req)``; while it ends ``aborted`` (a fault), run it again under a new
        trial id, up to ``retries`` times, once the mesh is whole; the record says so."""
        ran = self.run_ahead(req, **kw)
        for n in range(1, retries + 1):
            if ran.record.status != Status.ABORTED:
                break
            self.recorded(ran)  # the aborted trial's recording, before its retry
            self.wait_whole()
            again = dataclasses.replace(req, trial=f"{req.trial_id}-retry{n}", retried=True)
            ran = self.run_ahead(again, **kw)
        return ran
