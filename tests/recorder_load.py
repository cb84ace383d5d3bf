"""Many trials' worth of schema-valid samples through a real recorder process on a router.

Shared by the recorder's soak test and its benchmark (``bench/bench_recorder.py``). A trial
is what the mesh publishes for one fetch: the runner's ``Instruction`` (with its trial
id), the parser's trial start, chunks and RDT chain, ``ticks`` ticks of odometry, percepts,
behaviour and velocity commands, the end, the snapshot and the record. Like the runner,
:meth:`TrialLoad.run` publishes one trial and waits for the recorder's ``RecordingSaved``.
"""

from __future__ import annotations

import threading
from dataclasses import dataclass
from pathlib import Path

import psutil
import zenoh

from shared import keys
from shared.codec import decode, encode
from shared.schema import Instruction, RecordingSaved, VelocityCommand
from tests.unit.recorder.recorder_samples import TEXT, trial_samples

BLOCK = zenoh.CongestionControl.BLOCK


def trial_stream(robot: str, trial: str, ticks: int) -> list[tuple[str, bytes]]:
    ins = Instruction(robot=robot, trial=trial, text=TEXT, world="two_room_home", scenario="fork")
    out = [(keys.key(robot, keys.INSTRUCTION), encode(ins))]
    tick = 0
    for key_expr, payload in trial_samples(trial, robot=robot, garbage=False, ticks=ticks):
        out.append((key_expr, payload))
        if key_expr == keys.key(robot, keys.PERCEPTS):  # the planner answers every percept
            tick += 1
            cmd = VelocityCommand(
                robot=robot, trial=trial, stamp_s=0.1 * tick, tick=tick, v_mps=0.3, w_radps=0.1
            )
            out.append((keys.key(robot, keys.CMD_VEL), encode(cmd)))
    return out


@dataclass
class ProcessStats:
    rss_mb: float
    threads: int
    fds: int
    cpu_s: float


def process_stats(pid: int) -> ProcessStats:
    p = psutil.Process(pid)
    cpu = p.cpu_times()
    return ProcessStats(
        rss_mb=p.memory_info().rss / 1e6,
        threads=p.num_threads(),
        fds=p.num_fds(),
        cpu_s=cpu.user + cpu.system,
    )


class TrialLoad:
    """Publishes trials for one robot and collects the recorder's announcements."""

    def __init__(self, session: zenoh.Session, robot: str) -> None:
        self.session, self.robot = session, robot
        self.saved: list[RecordingSaved] = []
        self._changed = threading.Condition()
        self._sub = session.declare_subscriber(keys.key(robot, keys.RECORDING), self._on)
        self._pubs: dict[str, zenoh.Publisher] = {}

    def _on(self, sample: zenoh.Sample) -> None:
        msg = decode(sample.payload.to_bytes(), RecordingSaved)
        with self._changed:
            self.saved.append(msg)
            self._changed.notify_all()

    def publish(self, samples: list[tuple[str, bytes]]) -> None:
        for key_expr, payload in samples:
            pub = self._pubs.get(key_expr)
            if pub is None:
                pub = self._pubs[key_expr] = self.session.declare_publisher(
                    key_expr, congestion_control=BLOCK
                )
            pub.put(payload)

    def run(self, trial: str, ticks: int, timeout_s: float = 60.0) -> RecordingSaved:
        """Publish one trial and wait for its ``RecordingSaved``."""
        samples = trial_stream(self.robot, trial, ticks)
        self.publish(samples)
        with self._changed:
            ok = self._changed.wait_for(
                lambda: any(s.trial == trial for s in self.saved), timeout=timeout_s
            )
        assert ok, f"no recording announced for {trial} within {timeout_s} s"
        (saved,) = [s for s in self.saved if s.trial == trial]
        assert saved.samples == len(samples), (saved.samples, len(samples))
        assert Path(saved.path).exists()
        return saved

    def close(self) -> None:
        self._sub.undeclare()
        for pub in self._pubs.values():
            pub.undeclare()
