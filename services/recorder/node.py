"""The recorder node: every ``fetch/**`` sample in (undecoded); ``recording`` out.

Samples arrive on the bus's one dispatch thread, so the Rerun streams are only ever touched
from one thread. Every 0.1 s (on a wall-clock bus) what is queued goes to the files and idle
robots' files are closed (a trial closed so is announced); all are closed (footers written)
when the bus stops. Problems become error events, except about error
events themselves (an error about an error would echo forever).
"""

from __future__ import annotations

from services.recorder.rerun_log import Outcome, Recorder
from shared import keys
from shared.node import Node, Out

FLUSH_PERIOD_S = 0.1


class RecorderNode(Node):
    id = "recorder"

    def __init__(self, recorder: Recorder) -> None:
        super().__init__()
        self.recorder = recorder

    def on_sample(self, key_expr: str, payload: bytes) -> list[Out]:
        try:
            return self._outs(self.recorder.handle(key_expr, payload))
        except Exception:  # Recorder.handle promises not to raise; never echo a fault
            self.log.exception("recorder failed on %s", key_expr)
            return []

    def _outs(self, outcome: Outcome) -> list[Out]:
        out = [self.error(p.robot, p.key, p.error, p.detail, p.trial) for p in outcome.problems]
        for saved in outcome.saved:
            self.log.info("trial %s of %s saved: %s", saved.trial, saved.robot, saved.path)
            out.append((keys.RECORDING, saved))
        return out

    def timers(self):
        return [(FLUSH_PERIOD_S, self._flush)]

    def _flush(self, now_s: float) -> list[Out]:
        return self._outs(self.recorder.tick(now_s))

    def close(self) -> list[Out]:
        for saved in self.recorder.close_all():
            self.log.info("closed on shutdown: %s (%d samples)", saved.path, saved.samples)
        return []
