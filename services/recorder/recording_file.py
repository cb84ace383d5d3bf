"""One ``.rrd`` file: an explicit ``rr.RecordingStream`` with a file sink, and its state.

Each file carries its default blueprint (:mod:`services.recorder.blueprint`) and its home's
map as static data. What arrives is queued (raw samples, per-tick columns): the raw samples
are sent every :data:`SEND_PERIOD_S` of wall time, and the stream is asked to flush then
without waiting, so a recorder killed at any moment leaves a file holding every sample up to
about the last 0.2 s; the per-tick views (robot, cone, plots), which only a viewer needs, go
out every :data:`TICKS_SEND_S` and when the file closes, so a fast lock-step trial costs a
few sends a second whatever its tick rate. :meth:`RecordingFile.close` writes the footer and
frees everything the stream held (rerun keeps a dropped stream, with its two threads, until
orphans are cleaned up).
"""

from __future__ import annotations

import logging
import os
import re
import time
from pathlib import Path

import rerun as rr

from services.recorder.blueprint import recording_blueprint, save_with_blueprint, send_blueprint
from services.recorder.live import LiveStream, ViewerProbe
from services.recorder.map_log import Display, log_map
from services.recorder.raw_samples import Row, send_raw_batch
from services.recorder.rerun_streams import forget_time, free_closed_streams
from services.recorder.tick_columns import SEQ, SIM_TIME, TickColumns, log_tick_styles
from shared.world import World

APPLICATION_ID = "fetch_robot"
OUTSIDE = "outside_trials"  # the file of a robot's samples that belong to no trial
FLUSH_TIMEOUT_S = 5.0
SEND_PERIOD_S = 0.1
TICKS_SEND_S = 0.5
RAW_BATCH = 256  # raw samples sent together in columns

log = logging.getLogger("fetch.recorder")

_UNSAFE = re.compile(r"[^A-Za-z0-9_.-]+")


def safe_name(text: str, limit: int = 96) -> str:
    """A file-name-safe form of a robot or trial id (ids come off the network)."""
    return _UNSAFE.sub("_", text).lstrip(".")[:limit] or "_"


def file_stem(robot: str, trial: str, scenario: str = "") -> str:
    """``<robot>-<trial>-<scenario>`` (``-<scenario>`` only when it is known)."""
    parts = [safe_name(robot), safe_name(trial)] + ([safe_name(scenario)] if scenario else [])
    return "-".join(parts)


def recording_path(out_dir: Path, robot: str, trial: str, scenario: str = "") -> Path:
    """``<out_dir>/<robot>-<trial>-<scenario>.rrd``; ``-1``, ``-2``... appended rather than
    overwrite an existing file."""
    stem = file_stem(robot, trial, scenario)
    path, n = out_dir / f"{stem}.rrd", 0
    while path.exists():
        n += 1
        path = out_dir / f"{stem}-{n}.rrd"
    return path


class RecordingFile:
    """A trial's (or a robot's outside-trials) recording, open until :meth:`close`."""

    def __init__(
        self,
        path: Path,
        robot: str,
        trial: str,
        scenario: str,
        rec: rr.RecordingStream,
        display: Display,
        outside: bool = False,
        live: LiveStream | None = None,
    ) -> None:
        self.path, self.robot, self.trial, self.scenario = path, robot, trial, scenario
        self.rec, self.live, self.outside = rec, live, outside
        self.world_name = ""
        self.samples = 0
        self.seq = 0
        self.last_sim_s = 0.0
        self.ticks = TickColumns(display)
        self.last_view: tuple = ()  # what the last logged percepts showed
        self._raw: list[Row] = []  # queued raw samples
        self._ticks_sent_at = time.monotonic()
        self._queued = 0
        self._dirty = False
        self.closed = False

    @property
    def trajectory(self) -> list[tuple[float, float]]:
        return self.ticks.poses

    @classmethod
    def open(
        cls,
        out_dir: Path,
        robot: str,
        trial: str | None,
        world: World | None,
        display: Display,
        scenario: str = "",
        live: ViewerProbe | None = None,
    ) -> RecordingFile:
        """``trial=None`` opens the robot's outside-trials file; ``live``: also stream it to
        that viewer, if it is there."""
        out_dir.mkdir(parents=True, exist_ok=True)
        name = trial if trial is not None else OUTSIDE
        path = recording_path(out_dir, robot, name, scenario)
        recording_id = trial or f"{robot}-{OUTSIDE if trial is None else 'no_trial_id'}"
        title = f"{robot} {name}" + (f" {scenario}" if scenario else "")
        blueprint = recording_blueprint(world)
        rec = rr.RecordingStream(APPLICATION_ID, recording_id=recording_id)
        save_with_blueprint(rec, path, blueprint)
        rec.send_recording_name(title)
        stream = None
        if live is not None and live.there():
            stream = LiveStream.open(live.url, APPLICATION_ID, recording_id, title, blueprint)
        f = cls(path, robot, trial or "", scenario, rec, display, trial is None, stream)
        f.show_world(world)
        for stream in f.streams():
            log_tick_styles(stream, robot, display)
        log.info("recording %s", path)
        return f

    def streams(self) -> list[rr.RecordingStream]:
        """The file's stream, and the live viewer's when there is one (visual data only)."""
        return [self.rec] if self.live is None else [self.rec, self.live.rec]

    def show_world(self, world: World | None) -> None:
        """The home's map, as static data (a trial start naming another home redraws it)."""
        if world is None or world.name == self.world_name:
            return
        if self.world_name:  # the file was opened before its home was known
            blueprint = recording_blueprint(world)
            for stream in self.streams():
                send_blueprint(stream, blueprint)
        self.world_name = world.name
        for stream in self.streams():
            log_map(stream, world)

    def rename(self, path: Path) -> None:
        """Give the open file another name (the sink keeps writing the same file)."""
        os.replace(self.path, path)
        self.path = path

    def set_time(self, seq: int, sim_s: float | None) -> None:
        """Position both timelines for what follows; ``None`` keeps the last sim time."""
        if sim_s is not None:
            self.last_sim_s = sim_s
        self.seq = seq

    def place(self, rec: rr.RecordingStream) -> None:
        """Set ``rec``'s timelines to the current sample (before a row-wise ``log``)."""
        rec.set_time(SEQ, sequence=self.seq)
        rec.set_time(SIM_TIME, duration=self.last_sim_s)

    def log(self, entity: str, *archetypes: object, static: bool = False) -> None:
        """Log a row at the current sample on every stream of the file."""
        for rec in self.streams():
            if not static:
                self.place(rec)
            rec.log(entity, *archetypes, static=static, strict=True)
        self._dirty = True

    def log_raw(self, seq: int, wall_s: float, key_expr: str, payload: bytes) -> None:
        """Queue a raw sample; queued samples go out in columns (far cheaper than a row
        each) when RAW_BATCH have gathered and on :meth:`send`."""
        self._raw.append((seq, self.last_sim_s, wall_s, key_expr, payload))
        self._queued += 1
        self.samples += 1
        if self._queued >= RAW_BATCH:
            self._send_raw()

    def _send_raw(self) -> None:
        send_raw_batch(self.rec, self._raw)
        self._raw = []
        self._queued = 0
        self._dirty = True

    def send(self, wait: bool = False) -> None:
        """Send the queued raw samples, the per-tick views too when ``TICKS_SEND_S`` has
        passed since they last went (or ``wait``), and start a flush to the file (``wait``:
        until it is written, at most ``FLUSH_TIMEOUT_S``)."""
        if self.closed:
            return
        if self._queued:
            self._send_raw()
        now = time.monotonic()
        if len(self.ticks) and (wait or now - self._ticks_sent_at >= TICKS_SEND_S):
            self.ticks.send(self.streams())
            self._ticks_sent_at = now
            self._dirty = True
        if self._dirty:
            self._dirty = False
            self.rec.flush(timeout_sec=FLUSH_TIMEOUT_S if wait else 0.0)

    def close(self, free: bool = True) -> None:
        """Send, flush, disconnect (the file sink writes the footer and closes the file),
        then free the stream's threads and buffers (``free=False``: the caller will, once
        for many files: rerun's clean-up flushes every open stream)."""
        if self.closed:
            return
        try:
            if len(self.ticks):
                self.ticks.send(self.streams())
            self.send()
            self.closed = True
            self.rec.flush(timeout_sec=FLUSH_TIMEOUT_S)
        finally:
            self.closed = True
            for rec in self.streams():
                forget_time(rec)
            self.rec.disconnect()
            if self.live is not None:
                self.live.close()
                self.live = None
            del self.rec
            if free:
                free_closed_streams()
        log.info("closed %s (%d samples)", self.path, self.samples)
