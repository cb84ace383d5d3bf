"""The recorder's logic: every ``(key, payload)`` sample into the right ``.rrd`` file.

No Zenoh here. :meth:`Recorder.handle` never raises; it returns what the wiring must do
(errors to report, ``RecordingSaved`` messages to publish). :meth:`Recorder.tick`, every
0.1 s of wall time, sends what is queued to the files and frees what has gone idle.

Routing, per robot (``fetch/<robot>/...``; keys that are not count as robot ``unknown``):

- An ``Instruction`` or ``TrialStart`` carrying a trial id opens that trial's file,
  ``<robot>-<trial>-<scenario>.rrd``, closing the robot's previous trial file first; the
  same trial again changes nothing (the trial start may name the scenario and home the
  instruction left open: the file is renamed and the map drawn).
- Every sample of the robot goes to its open trial file. With none open, a sample carrying
  a trial id opens that trial's file (a trial the recorder joined midway, after a restart)
  unless it is of the trial just closed; a plain-text instruction (no trial id yet) is held
  up to ``PENDING_S`` for the trial start it brings. The rest (late for its trial, or of
  no trial: garbage, a refusal) goes to ``<robot>-outside_trials.rrd``.
- The trial's ``TrialRecord`` is logged, the announcement is logged as ``trial/recording``,
  the file is closed (footer written) and a ``RecordingSaved`` is returned; its echo from
  the bus is not recorded again.
- A robot that sent nothing for ``idle_s`` has its files closed (an open trial is
  announced) and its state freed, so fake robot names cost nothing for long.
"""

from __future__ import annotations

import dataclasses
import logging
import math
import time
from collections import OrderedDict
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from services.recorder.live import ViewerProbe
from services.recorder.map_log import Display
from services.recorder.message_log import log_message, saved_line
from services.recorder.outcome import Outcome
from services.recorder.raw_samples import RAW_MAX_BYTES
from services.recorder.recording_file import RecordingFile, recording_path
from services.recorder.rerun_streams import free_closed_streams
from services.recorder.streams import decoder_for, is_error_stream
from shared import keys
from shared.codec import encode
from shared.errors import DecodeError, UnknownId, WorldFileError
from shared.schema import (
    ErrorEvent,
    Instruction,
    Message,
    RecordingSaved,
    TrialRecord,
    TrialStart,
)
from shared.world import World
from shared.worlds import Worlds

UNKNOWN_ROBOT = "unknown"
DEFAULT_IDLE_S = 60.0
PENDING_S = 0.2  # how long a sample with no trial waits for the trial it starts
MAX_ANNOUNCED = 1024  # announcements whose echo is still expected
MAX_SIM_S = 1e9  # |stamp_s| beyond this (or not finite) cannot be a timeline position

log = logging.getLogger("fetch.recorder")

Held = tuple[int, float, str, bytes, Message | None]  # seq, wall_s, key, payload, message


@dataclass
class RobotFiles:
    """What the recorder holds for one robot; dropped when the robot goes idle."""

    trial: RecordingFile | None = None
    outside: RecordingFile | None = None
    pending: list[Held] = field(default_factory=list)
    pending_since: float = 0.0
    last_seen: float = 0.0
    last_closed: str = ""  # the trial id of the file closed last


class Recorder:
    def __init__(
        self,
        out_dir: str | Path,
        world: World | None = None,
        clock: Callable[[], float] = time.time,
        sparse: bool = False,
        worlds: Worlds | None = None,
        idle_s: float = DEFAULT_IDLE_S,
        monotonic: Callable[[], float] = time.monotonic,
        live_url: str | None = None,
    ) -> None:
        self.out_dir = Path(out_dir)
        self.world = world
        self.worlds = worlds
        self.display = Display.from_world(world)
        if sparse:  # a lighter recording for long runs: sparse trajectory, percepts on change
            self.display = dataclasses.replace(
                self.display, trajectory_every=10, percepts_on_change=True
            )
        self.clock, self.monotonic = clock, monotonic
        self.idle_s = idle_s
        self.live = ViewerProbe(live_url) if live_url else None
        self.robots: dict[str, RobotFiles] = {}
        self.announced: OrderedDict[tuple[str, bytes], None] = OrderedDict()  # echoes to skip
        self.next_seq = 0

    @property
    def trials(self) -> dict[str, RecordingFile]:
        """robot -> its open trial file."""
        return {r: s.trial for r, s in self.robots.items() if s.trial is not None}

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
            out.problem(robot, key_expr, "bad_key", str(exc))
        robot = robot or UNKNOWN_ROBOT
        quiet = is_error_stream(stream)  # never answer an error event with an error event
        msg = self._decode(key_expr, payload, robot, stream, out, quiet)
        try:
            self._route((seq, wall_s, key_expr, payload, msg), robot, stream, out, quiet)
        except Exception as exc:  # a file or logging fault must not stop the recorder
            log.exception("could not record %s", key_expr)
            if not quiet:
                out.problem(
                    robot,
                    key_expr,
                    "record_error",
                    f"{type(exc).__name__}: {exc}",
                    self._trial(robot),
                )
        return out

    def _trial(self, robot: str) -> str:
        state = self.robots.get(robot)
        return state.trial.trial if state and state.trial else ""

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
                out.problem(robot, key_expr, "decode_error", str(exc), self._trial(robot))
        except Exception as exc:  # the codec promises DecodeError; be safe anyway
            if not quiet:
                out.problem(
                    robot,
                    key_expr,
                    "decode_error",
                    f"{type(exc).__name__}: {exc}",
                    self._trial(robot),
                )
        return None

    def _route(self, held: Held, robot: str, stream: str, out: Outcome, quiet: bool) -> None:
        _seq, _wall, key_expr, payload, msg = held
        if stream == keys.RECORDING and (key_expr, payload) in self.announced:
            del self.announced[(key_expr, payload)]  # our own announcement: in its file
            return
        state = self.robots.get(robot)
        if state is None:
            state = self.robots[robot] = RobotFiles()
        state.last_seen = self.monotonic()
        target = self._target(robot, state, msg, out)
        if target is None:
            if not state.pending:
                state.pending_since = state.last_seen
            state.pending.append(held)
            return
        self._write(target, held, robot, out, quiet)
        if isinstance(msg, TrialRecord) and not target.outside and msg.trial == target.trial:
            self._close_trial(robot, state, out, stamp_s=msg.stamp_s)

    def _target(
        self, robot: str, state: RobotFiles, msg: Message | None, out: Outcome
    ) -> RecordingFile | None:
        trial = msg.trial if msg is not None else ""
        current = state.trial
        if isinstance(msg, (Instruction, TrialStart)) and trial:
            if current is None or current.trial != trial:
                self._close_trial(robot, state, out)
                return self._open_trial(robot, state, msg, out)
            if isinstance(msg, TrialStart):
                self._complete(current, msg)
            return current
        if current is not None:
            return current
        if trial and trial != state.last_closed:
            return self._open_trial(robot, state, msg, out)  # joined midway
        if isinstance(msg, Instruction) and not state.pending:
            return None  # plain text: held for the trial start it brings
        return self._outside(robot, state)  # late for its trial, or of no trial

    def _open_trial(
        self, robot: str, state: RobotFiles, msg: Message, out: Outcome
    ) -> RecordingFile:
        scenario = getattr(msg, "scenario", "")
        world = self._world_of(getattr(msg, "world", ""))
        f = RecordingFile.open(
            self.out_dir, robot, msg.trial, world, self.display, scenario, self.live
        )
        state.trial = f
        held, state.pending = state.pending, []
        for sample in held:  # what came before the trial's first message (e.g. plain text)
            self._write(f, sample, robot, out, quiet=True)
        return f

    def _complete(self, f: RecordingFile, start: TrialStart) -> None:
        """The trial start of a file its instruction opened: scenario and home settled."""
        if start.scenario and not f.scenario:
            f.scenario = start.scenario
            f.rename(recording_path(self.out_dir, f.robot, f.trial, start.scenario))
        if start.world:
            f.show_world(self._world_of(start.world))

    def _write(self, f: RecordingFile, held: Held, robot: str, out: Outcome, quiet: bool) -> None:
        seq, wall_s, key_expr, payload, msg = held
        f.set_time(seq, self._sim_time(msg, robot, key_expr, f, out, quiet))
        f.log_raw(seq, wall_s, key_expr, payload)
        if len(payload) > RAW_MAX_BYTES and not quiet:
            out.problem(
                robot,
                key_expr,
                "raw_truncated",
                f"payload of {len(payload)} bytes stored as its first {RAW_MAX_BYTES}",
                f.trial,
            )
        if msg is None:
            return
        try:
            log_message(f, msg, self.display)
        except Exception as exc:
            log.exception("could not log %s", key_expr)
            if not quiet:
                out.problem(robot, key_expr, "log_error", f"{type(exc).__name__}: {exc}", f.trial)

    def _sim_time(
        self,
        msg: Message | None,
        robot: str,
        key_expr: str,
        f: RecordingFile,
        out: Outcome,
        quiet: bool,
    ) -> float | None:
        """The sample's ``sim_time``: its ``stamp_s``; ``None`` (keep the last one) for error
        events, undecodable samples and stamps no timeline can hold (reported)."""
        if msg is None or isinstance(msg, ErrorEvent):
            return None
        stamp = msg.stamp_s
        if math.isfinite(stamp) and abs(stamp) <= MAX_SIM_S:
            return stamp
        if not quiet:
            out.problem(
                robot,
                key_expr,
                "bad_stamp",
                f"stamp_s {stamp:g} is out of range (|stamp_s| <= {MAX_SIM_S:g}): "
                f"recorded at sim_time {f.last_sim_s:g} s",
                f.trial,
            )
        return None

    def _world_of(self, world_id: str) -> World | None:
        """The trial's home, drawn as the recording's map (the default when unknown)."""
        if self.worlds is None or not world_id:
            return self.world
        try:
            return self.worlds.get(world_id)
        except (UnknownId, WorldFileError):
            return self.world

    def _outside(self, robot: str, state: RobotFiles) -> RecordingFile:
        if state.outside is None:
            state.outside = RecordingFile.open(
                self.out_dir, robot, None, self.world, self.display, live=self.live
            )
        return state.outside

    def _release_pending(self, robot: str, state: RobotFiles, out: Outcome) -> None:
        held, state.pending = state.pending, []
        if held:
            f = state.trial or self._outside(robot, state)
            for sample in held:
                self._write(f, sample, robot, out, quiet=True)

    # --- files --------------------------------------------------------------------------
    def _close_trial(
        self,
        robot: str,
        state: RobotFiles,
        out: Outcome,
        stamp_s: float | None = None,
        free: bool = True,
    ) -> None:
        f, state.trial = state.trial, None
        if f is None:
            return
        state.last_closed = f.trial
        saved = RecordingSaved(
            robot=robot,
            trial=f.trial,
            stamp_s=f.last_sim_s if stamp_s is None else stamp_s,
            path=str(f.path),
            samples=f.samples,
        )
        try:
            f.log("trial/recording", saved_line(saved))
        finally:
            f.close(free)
        self.announced[(keys.key(robot, keys.RECORDING), encode(saved))] = None
        while len(self.announced) > MAX_ANNOUNCED:
            self.announced.popitem(last=False)
        out.saved.append(saved)

    def open_files(self) -> list[RecordingFile]:
        return [f for s in self.robots.values() for f in (s.trial, s.outside) if f is not None]

    def tick(self, now: float | None = None) -> Outcome:
        """Every 0.1 s: held samples past ``PENDING_S`` to the outside-trials file, idle
        robots closed and forgotten, queued data sent to every open file."""
        out = Outcome()
        now = self.monotonic() if now is None else now
        forgot = False
        for robot, state in list(self.robots.items()):
            try:
                if state.pending and now - state.pending_since >= PENDING_S:
                    self._release_pending(robot, state, out)
                if now - state.last_seen >= self.idle_s:
                    forgot = True
                    self._forget(robot, state, out)
            except Exception:
                log.exception("could not tidy the files of %s", robot)
        if forgot:
            free_closed_streams()
        self.flush(wait=False)
        return out

    def _forget(self, robot: str, state: RobotFiles, out: Outcome) -> None:
        """Close the robot's files and drop its state (the caller frees the streams)."""
        self._release_pending(robot, state, out)
        try:
            self._close_trial(robot, state, out, free=False)
        finally:
            if state.outside is not None:
                state.outside.close(free=False)
            del self.robots[robot]

    def flush(self, wait: bool = True) -> None:
        """Send what is queued to every open file (the service does this every 0.1 s, not
        waiting for the writes); ``wait``: until it is written."""
        for f in self.open_files():
            try:
                f.send(wait)
            except Exception:
                log.exception("could not flush %s", f.path)

    def close_all(self) -> list[RecordingSaved]:
        """Close every file (footers written); the trial files closed are returned."""
        out = Outcome()
        for robot, state in list(self.robots.items()):
            try:
                self._forget(robot, state, out)
            except Exception:
                log.exception("could not close the files of %s", robot)
        self.robots.clear()
        free_closed_streams()
        return out.saved
