"""Decoded messages to Rerun entities (the visual side of a recording; no Zenoh).

The caller has already positioned the ``sim_time`` and ``seq`` timelines.
"""

from __future__ import annotations

import json
from collections.abc import Callable
from typing import Any

import numpy as np
import rerun as rr

from services.recorder.map_log import Display
from services.recorder.recording_file import RecordingFile
from services.recorder.tick_columns import trajectory_strip
from shared.codec import to_dict
from shared.schema import (
    BehaviourState,
    Chunk,
    ChunkTree,
    ErrorEvent,
    Instruction,
    Message,
    Odometry,
    Percepts,
    RdtChain,
    RecordingSaved,
    SensorSnapshot,
    Status,
    TrialEnd,
    TrialRecord,
    TrialStart,
    VelocityCommand,
)

PERCEIVED_COLOR = (230, 80, 60)
GOOD = {Status.SUCCEEDED, Status.ARRIVED, Status.RUNNING}


def _log(f: RecordingFile, entity: str, *archetypes: Any) -> None:
    f.log(entity, *archetypes)


def _text(f: RecordingFile, entity: str, text: str, level: str = rr.TextLogLevel.INFO) -> None:
    _log(f, entity, rr.TextLog(text, level=level))


def _status_level(status: str) -> str:
    return rr.TextLogLevel.INFO if status in GOOD else rr.TextLogLevel.WARN


def _odometry(f: RecordingFile, m: Odometry, _d: Display) -> None:
    f.ticks.odometry(
        f.seq, f.last_sim_s, m.x_m, m.y_m, m.yaw_rad, m.v_mps, m.w_radps, int(m.contacts)
    )


def _percepts(f: RecordingFile, m: Percepts, d: Display) -> None:
    view = (tuple(p.id for p in m.furniture), tuple(o.name for o in m.objects))
    if d.percepts_on_change and view == f.last_view:
        return
    f.last_view = view
    fur = m.furniture
    _log(
        f,
        "world/percepts/furniture",
        rr.Boxes2D(
            centers=np.asarray([(p.center_x_m, p.center_y_m) for p in fur]).reshape(-1, 2),
            sizes=np.asarray([(p.size_x_m, p.size_y_m) for p in fur]).reshape(-1, 2),
            labels=[f"{p.id} {p.range_m:.1f} m" for p in fur],
            colors=PERCEIVED_COLOR,
        ),
    )
    objs = m.objects
    _log(
        f,
        "world/percepts/objects",
        rr.Points2D(
            np.asarray([(o.x_m, o.y_m) for o in objs]).reshape(-1, 2),
            radii=0.08,
            labels=[o.name for o in objs],
            colors=PERCEIVED_COLOR,
        ),
    )


def _chunk_lines(chunks: list[Chunk], depth: int = 0) -> list[str]:
    lines = []
    for c in chunks:
        lines.append(f"{'  ' * depth}- **{c.type}** `{c.text}` [{c.start}:{c.end}]")
        lines.extend(_chunk_lines(c.children, depth + 1))
    return lines


def _chunks(f: RecordingFile, m: ChunkTree, _d: Display) -> None:
    body = "\n".join(_chunk_lines(m.chunks)) or "_no chunks_"
    doc = f"**text:** {m.text}\n\n**status:** {m.status} {m.message}\n\n{body}\n"
    _log(f, "language/chunks", rr.TextDocument(doc, media_type=rr.MediaType.MARKDOWN))


def _rdt(f: RecordingFile, m: RdtChain, _d: Display) -> None:
    rows = [
        f"| {i} | {n.reference} | {n.reference_object} {n.second_reference_object} | "
        f"{n.direction} | {n.frame or 'both'}"
        f"{' from ' + n.viewer_object if n.viewer_object else ''} | {n.target} | "
        f"{n.distance_m:g} | {n.phrase} |"
        for i, n in enumerate(m.nodes)
    ]
    notes = "".join(f"- {note}\n" for note in m.notes)
    doc = (
        f"**status:** {m.status} {m.message}\n\n**kind:** {m.instruction_kind} "
        f"**room:** {m.room or '?'} **object:** {m.object or '(withheld)'}\n\n"
        "| # | reference | object | direction | frame | target | distance m | phrase |\n"
        "|---|---|---|---|---|---|---|---|\n"
        + "\n".join(rows)
        + "\n"
        + (f"\n**notes:**\n{notes}" if notes else "")
    )
    _log(f, "language/rdt", rr.TextDocument(doc, media_type=rr.MediaType.MARKDOWN))


def _instruction(f: RecordingFile, m: Instruction, _d: Display) -> None:
    _text(f, "language/instruction", f"{m.text} (scenario {m.scenario or '-'}, {m.mode})")


def _cmd_vel(f: RecordingFile, m: VelocityCommand, _d: Display) -> None:
    f.ticks.command(f.seq, f.last_sim_s, m.v_mps, m.w_radps)


def _behaviour(f: RecordingFile, m: BehaviourState, _d: Display) -> None:
    node = f" node {m.node_index}" if m.node_index >= 0 else ""
    _text(f, "planner/behaviour", f"{m.subtask} / {m.behaviour}{node} {m.detail}".rstrip())


def _trial_start(f: RecordingFile, m: TrialStart, _d: Display) -> None:
    _text(f, "trial/start", f"trial {m.trial}: {m.text!r} (scenario {m.scenario or '-'}, {m.mode})")


def _trial_end(f: RecordingFile, m: TrialEnd, _d: Display) -> None:
    if f.trajectory:  # the whole way at once, however it was logged on the way
        _log(f, "world/robot/trajectory", trajectory_strip(f.trajectory))
    target = f" -> {m.target_room}/{m.target_furniture}" if m.target_furniture else ""
    _text(f, "trial/end", f"{m.status}: {m.message}{target}", _status_level(m.status))


def _snapshot(f: RecordingFile, m: SensorSnapshot, _d: Display) -> None:
    _text(
        f,
        "trial/snapshot",
        f"{'success' if m.success else 'no success'} ({m.status}): {m.message}; target "
        f"{m.target_object!r}; furniture {m.furniture_in_view}; objects {m.objects_in_view}",
        rr.TextLogLevel.INFO if m.success else rr.TextLogLevel.WARN,
    )
    if m.png:
        _log(f, "sensor/snapshot", rr.EncodedImage(contents=m.png, media_type="image/png"))


def _record(f: RecordingFile, m: TrialRecord, _d: Display) -> None:
    _text(f, "trial/record", json.dumps(to_dict(m), sort_keys=True), _status_level(m.status))


def saved_line(saved: RecordingSaved) -> rr.TextLog:
    """The ``trial/recording`` line of a file's announcement (the recorder's own, or one
    from another recorder heard on the bus)."""
    return rr.TextLog(f"trial {saved.trial} saved to {saved.path} ({saved.samples} samples)")


def _recording(f: RecordingFile, m: RecordingSaved, _d: Display) -> None:
    _log(f, "trial/recording", saved_line(m))


def _error(f: RecordingFile, m: ErrorEvent, _d: Display) -> None:
    _text(
        f, "errors", f"[{m.service}] {m.key}: {m.error} {m.detail}".rstrip(), rr.TextLogLevel.ERROR
    )


LOGGERS: dict[type[Message], Callable[[RecordingFile, Any, Display], None]] = {
    Odometry: _odometry,
    Percepts: _percepts,
    ChunkTree: _chunks,
    RdtChain: _rdt,
    Instruction: _instruction,
    VelocityCommand: _cmd_vel,
    BehaviourState: _behaviour,
    TrialStart: _trial_start,
    TrialEnd: _trial_end,
    SensorSnapshot: _snapshot,
    TrialRecord: _record,
    RecordingSaved: _recording,
    ErrorEvent: _error,
}


def log_message(f: RecordingFile, msg: Message, display: Display) -> None:
    """Log ``msg`` on its entities; a type with no view is kept only as a raw sample."""
    logger = LOGGERS.get(type(msg))
    if logger is not None:
        logger(f, msg, display)
