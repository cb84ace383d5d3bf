"""The recorder's logic: every ``(key, payload)`` sample into the right ``.rrd`` file.

No Zenoh here. :meth:`Recorder.handle` never raises; it returns what the wiring must do
(errors to report, ``RecordingSaved`` messages to publish).

Routing: a ``TrialStart`` opens ``<out_dir>/<robot>-<trial>.rrd`` (closing that robot's
previous trial file first); every sample of a robot goes to its open trial file, else to
``<out_dir>/<robot>-untracked.rrd`` (opened lazily, closed on shutdown). The trial's
``TrialRecord`` is logged, then the file is closed (footer written) and a ``RecordingSaved``
is returned. Keys that are not ``fetch/<robot>/<stream>`` count as robot ``unknown``.
"""

from __future__ import annotations

import dataclasses
import logging
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from services.recorder.map_log import Display
from services.recorder.message_log import log_message
from services.recorder.raw_samples import RAW_MAX_BYTES
from services.recorder.recording_file import RecordingFile
from services.recorder.streams import decoder_for, is_error_stream
from shared import keys
from shared.errors import DecodeError, UnknownId, WorldFileError
from shared.schema import ErrorEvent, Message, RecordingSaved, TrialRecord, TrialStart
from shared.world import World
from shared.worlds import Worlds

UNKNOWN_ROBOT = "unknown"

log = logging.getLogger("fetch.recorder")


@dataclass(frozen=True)
class Problem:
    """An error the wiring reports as an ``ErrorEvent`` on ``fetch/<robot>/error/recorder``."""

    robot: str
    key: str
    error: str
    detail: str
    trial: str = ""


@dataclass
class Outcome:
    problems: list[Problem] = field(default_factory=list)
    saved: list[RecordingSaved] = field(default_factory=list)


class Recorder:
    def __init__(
        self,
        out_dir: str | Path,
        world: World | None = None,
        clock: Callable[[], float] = time.time,
        sparse: bool = False,
        worlds: Worlds | None = None,
    ) -> None:
        self.out_dir = Path(out_dir)
        self.world = world
        self.worlds = worlds
        self.display = Display.from_world(world)
        if sparse:  # a lighter recording for long runs: sparse trajectory, percepts on change
            self.display = dataclasses.replace(
                self.display, trajectory_every=10, percepts_on_change=True
            )
        self.clock = clock
        self.trials: dict[str, RecordingFile] = {}  # robot -> open trial file
        self.untracked: dict[str, RecordingFile] = {}  # robot -> open untracked file
        self.next_seq = 0

    # --- samples ------------------------------------------------------------------------
    def handle(self, key_expr: str, payload: bytes, wall_s: float | None = None) -> Outcome:
        """Record one sample; never raises."""
        out = Outcome()
        seq, self.next_seq = self.next_seq, self.next_seq + 1
        wall_s = self.clock() if wall_s is None else wall_s
        try:
            robot, stream = keys.parse(key_expr)
        except ValueError as exc:
            robot, stream = UNKNOWN_ROBOT, ""
            out.problems.append(Problem(robot, key_expr, "bad_key", str(exc)))
        robot = robot or UNKNOWN_ROBOT
        quiet = is_error_stream(stream)  # never answer an error event with an error event
        msg = self._decode(key_expr, payload, robot, stream, out, quiet)
        try:
            self._record(seq, wall_s, key_expr, payload, robot, msg, out, quiet)
        except Exception as exc:  # a file or logging fault must not stop the recorder
            log.exception("could not record %s", key_expr)
            if not quiet:
                out.problems.append(
                    Problem(
                        robot,
                        key_expr,
                        "record_error",
                        f"{type(exc).__name__}: {exc}",
                        self._trial(robot),
                    )
                )
        return out

    def _trial(self, robot: str) -> str:
        f = self.trials.get(robot)
        return f.trial if f else ""

    def _decode(
        self, key_expr: str, payload: bytes, robot: str, stream: str, out: Outcome, quiet: bool
    ) -> Message | None:
        decoder = decoder_for(stream) if stream else None
        if decoder is None:
            return None
        try:
            return decoder(payload, robot, key_expr)
        except DecodeError as exc:
            if quiet:
                log.warning("undecodable error event on %s: %s", key_expr, exc)
            else:
                out.problems.append(
                    Problem(robot, key_expr, "decode_error", str(exc), self._trial(robot))
                )
        except Exception as exc:  # the codec promises DecodeError; be safe anyway
            if not quiet:
                out.problems.append(
                    Problem(
                        robot,
                        key_expr,
                        "decode_error",
                        f"{type(exc).__name__}: {exc}",
                        self._trial(robot),
                    )
                )
        return None

    def _record(
        self,
        seq: int,
        wall_s: float,
        key_expr: str,
        payload: bytes,
        robot: str,
        msg: Message | None,
        out: Outcome,
        quiet: bool,
    ) -> None:
        current = self.trials.get(robot)
        if isinstance(msg, TrialStart) and (current is None or current.trial != msg.trial):
            self._close_trial(robot, out)
            self.trials[robot] = RecordingFile.open(
                self.out_dir, robot, msg.trial, self._world_of(msg.world)
            )
        target = self.trials.get(robot) or self._untracked(robot)
        has_stamp = msg is not None and not isinstance(msg, ErrorEvent)
        target.set_time(seq, msg.stamp_s if has_stamp else None)
        target.log_raw(seq, wall_s, key_expr, payload)
        if len(payload) > RAW_MAX_BYTES and not quiet:
            out.problems.append(
                Problem(
                    robot,
                    key_expr,
                    "raw_truncated",
                    f"payload of {len(payload)} bytes stored as its first {RAW_MAX_BYTES}",
                    target.trial,
                )
            )
        if msg is not None:
            try:
                log_message(target, msg, self.display)
            except Exception as exc:
                log.exception("could not log %s", key_expr)
                if not quiet:
                    out.problems.append(
                        Problem(
                            robot,
                            key_expr,
                            "log_error",
                            f"{type(exc).__name__}: {exc}",
                            target.trial,
                        )
                    )
        if isinstance(msg, TrialRecord) and not target.untracked and msg.trial == target.trial:
            self._close_trial(robot, out, stamp_s=msg.stamp_s)

    def _world_of(self, world_id: str) -> World | None:
        """The trial's home, drawn as the recording's map (the default when unknown)."""
        if self.worlds is None:
            return self.world
        try:
            return self.worlds.get(world_id)
        except (UnknownId, WorldFileError):
            return self.world

    def _untracked(self, robot: str) -> RecordingFile:
        f = self.untracked.get(robot)
        if f is None:
            f = self.untracked[robot] = RecordingFile.open(self.out_dir, robot, None, self.world)
        return f

    # --- files --------------------------------------------------------------------------
    def _close_trial(self, robot: str, out: Outcome, stamp_s: float | None = None) -> None:
        f = self.trials.pop(robot, None)
        if f is None:
            return
        f.close()
        out.saved.append(
            RecordingSaved(
                robot=robot,
                trial=f.trial,
                stamp_s=f.last_sim_s if stamp_s is None else stamp_s,
                path=str(f.path),
                samples=f.samples,
            )
        )

    def open_files(self) -> list[RecordingFile]:
        return [*self.trials.values(), *self.untracked.values()]

    def flush(self) -> None:
        """Push buffered data into every open file (the service calls this every second)."""
        for f in self.open_files():
            try:
                f.flush()
            except Exception:
                log.exception("could not flush %s", f.path)

    def close_all(self) -> list[RecordingSaved]:
        """Close every file (footers written); the trial files closed are returned."""
        out = Outcome()
        for robot in list(self.trials):
            try:
                self._close_trial(robot, out)
            except Exception:
                log.exception("could not close the trial file of %s", robot)
        for f in self.untracked.values():
            try:
                f.close()
            except Exception:
                log.exception("could not close %s", f.path)
        self.untracked.clear()
        return out.saved
