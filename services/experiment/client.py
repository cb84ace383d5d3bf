"""Run trials through a live mesh over Zenoh: send the instruction, follow the trial with a
:class:`~services.experiment.watch.TrialWatch`, and publish its record."""

from __future__ import annotations

import dataclasses
import threading
import time

import zenoh

from services.experiment.watch import WATCHED, TrialRequest, TrialWatch
from shared import keys
from shared.codec import encode
from shared.graph import load_graph
from shared.schema import Instruction, Status, TrialEnd, TrialRecord


class MeshClient:
    """Follows one robot's trials on the bus (one trial at a time per robot)."""

    def __init__(self, session: zenoh.Session, robot: str, default_world: str) -> None:
        self.session, self.robot, self.default_world = session, robot, default_world
        self._watch: TrialWatch | None = None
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
        with self._changed:
            if self._watch is not None:
                self._watch.on_sample(str(sample.key_expr), sample.payload.to_bytes())
                self._changed.notify_all()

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
                self._changed.wait(0.2)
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
        recording_wait_s: float = 10.0,
        stall_s: float = 15.0,
    ) -> TrialRecord:
        watch = TrialWatch(robot=self.robot, trial=req.trial_id)
        with self._lock:
            self._watch = watch
        world = req.world or self.default_world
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
        lost = self._wait(watch, lambda: watch.done, timeout_s, stall_s)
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
            self._wait(watch, lambda: watch.done, 2.0, stall_s)
        if lost:
            lost += self._missing_nodes()
        record = watch.record(req, world, time.monotonic() - t0, lost)
        self._pubs[keys.TRIAL_RECORD].put(encode(record))
        if not watch.refused:  # a refused instruction started no trial: nothing is recorded
            self._wait(
                watch, lambda: watch.recording is not None, recording_wait_s, recording_wait_s
            )
        if watch.recording is not None:
            record = dataclasses.replace(record, recording=watch.recording.path)
        with self._lock:
            self._watch = None
        return record
