"""Following one trial from what the mesh publishes, and its record (pure: no bus).

The mesh client (Zenoh) and the in-memory runner both feed a :class:`TrialWatch` the samples
they see and build the trial's record with :meth:`TrialWatch.record`, so a record means the
same whichever bus ran the trial.

What the watch keeps must mean something for this trial (the rest is noted in ``errors``):
odometry on the map of the trial's home, one sample per tick (the first); the first end,
with a trial status and not stamped after the last tick; the first snapshot, only after the
end, stamped as the end and taken where the last odometry put the robot; a recording of
this robot's trial (``<robot>-<trial>[-n].rrd``).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from pathlib import PurePath

from shared import bounds, keys, metrics
from shared.codec import decode
from shared.errors import DecodeError, OutOfBounds
from shared.schema import (
    ErrorEvent,
    Message,
    Odometry,
    Pose,
    RecordingSaved,
    SensorSnapshot,
    Status,
    TrialEnd,
    TrialRecord,
)
from shared.world import World

PARSER_ERRORS = f"{keys.ERROR}/parser"  # a refused instruction: the trial never starts
_UNSAFE = re.compile(r"[^A-Za-z0-9_.-]+")  # as the recorder names its files


def _safe(text: str, limit: int = 96) -> str:
    return _UNSAFE.sub("_", text).lstrip(".")[:limit] or "_"


STAMP_SLACK_S = 0.2
MAX_PENDING = 16  # ends and snapshots held for the samples they follow
POSE_SLACK_M = 1e-6
WATCHED = {
    keys.ODOM: Odometry,
    keys.TRIAL_END: TrialEnd,
    keys.SNAPSHOT: SensorSnapshot,
    keys.RECORDING: RecordingSaved,
    PARSER_ERRORS: ErrorEvent,
}


@dataclass
class TrialRequest:
    id: str  # the description's id (corpus id); the record's id
    scenario: str
    text: str
    mode: str = "paper"
    world: str = ""  # the home's world id; "" = the runner's default home
    instruction: str = ""
    landmark: str = ""
    frame_ambiguous: bool = False
    trial: str = ""  # the bus trial id (unique per run); defaults to ``id``
    object: str = ""  # what the request asks for apart from the description ("" = none)
    retried: bool = False  # a second run of a trial a fault aborted (its own trial id)

    @property
    def trial_id(self) -> str:
        return self.trial or self.id


@dataclass
class TrialWatch:
    robot: str
    trial: str
    odom: list[Odometry] = field(default_factory=list)
    end: TrialEnd | None = None
    snapshot: SensorSnapshot | None = None
    recording: RecordingSaved | None = None
    errors: list[str] = field(default_factory=list)
    refused: str = ""  # why the parser refused this trial's instruction ("" = it did not)
    world: World | None = None  # the trial's home (poses are checked against its map)
    ticks: set[int] = field(default_factory=set)
    latest: Odometry | None = None  # the odometry of the highest tick kept
    pending: list[tuple[str, Message]] = field(default_factory=list)  # judged again later

    def on_sample(self, key_expr: str, payload: bytes) -> None:
        """Keep what belongs to this trial (undecodable or meaningless samples are noted in
        ``errors``, never fatal)."""
        try:
            robot, stream = keys.parse(key_expr)
        except ValueError:
            return
        cls = WATCHED.get(stream)
        if cls is None or robot != self.robot:
            return
        try:
            msg = decode(payload, cls, key_expr)
        except DecodeError as exc:
            self.errors.append(str(exc))
            return
        if msg.trial != self.trial:
            return
        why = self._refusal(msg)
        if why and isinstance(msg, TrialEnd | SensorSnapshot) and len(self.pending) < MAX_PENDING:
            # samples of different publishers arrive in any order: an end or a snapshot
            # that came before the odometry or the end it follows is judged again later
            self.pending.append((key_expr, msg))
            return
        if why:
            self.errors.append(f"{key_expr}: {why}")
            return
        self._keep(msg)
        while self.pending:  # what this sample may have made acceptable, in arrival order
            ready = [(k, m) for k, m in self.pending if not self._refusal(m)]
            if not ready:
                break
            self.pending.remove(ready[0])
            self._keep(ready[0][1])

    def _keep(self, msg) -> None:
        if isinstance(msg, Odometry):
            self.odom.append(msg)
            self.ticks.add(msg.tick)
            if self.latest is None or msg.tick > self.latest.tick:
                self.latest = msg
        elif isinstance(msg, TrialEnd):
            self.end = msg
        elif isinstance(msg, SensorSnapshot):
            self.snapshot = msg
        elif isinstance(msg, ErrorEvent):
            self.refused = self.refused or f"{msg.error}: {msg.detail}"
        else:
            self.recording = msg

    def _last(self) -> Odometry | None:
        return self.latest

    def _refusal(self, msg) -> str:
        """Why a sample of this trial is not kept ('' when it is)."""
        last = self._last()
        if isinstance(msg, Odometry):
            if msg.tick in self.ticks:
                return f"a second odometry sample for tick {msg.tick}"
            if self.end is not None and msg.stamp_s > self.end.stamp_s + STAMP_SLACK_S:
                return "odometry after the trial's end"
            if self.world is not None:
                try:
                    bounds.check_pose(self.world, msg.x_m, msg.y_m, "odometry pose")
                except OutOfBounds as exc:
                    return exc.reason
            return ""
        if isinstance(msg, TrialEnd):
            if self.end is not None:
                return "a second end"
            ran = last.stamp_s if last is not None else 0.0
            if msg.stamp_s > ran + STAMP_SLACK_S:
                return f"an end stamped {msg.stamp_s:g} s, after the last tick ({ran:g} s)"
            return ""
        if isinstance(msg, SensorSnapshot):
            if self.snapshot is not None:
                return "a second snapshot"
            if self.end is None:
                return "a snapshot before the trial's end"
            if abs(msg.stamp_s - self.end.stamp_s) > 1e-9:
                return f"a snapshot stamped {msg.stamp_s:g} s, the end {self.end.stamp_s:g} s"
            if (
                last is not None
                and math.hypot(msg.x_m - last.x_m, msg.y_m - last.y_m) > POSE_SLACK_M
            ):
                return "a snapshot taken away from the robot's last pose"
            return ""
        if isinstance(msg, RecordingSaved):
            if self.recording is not None:
                return "a second recording"
            name = PurePath(msg.path).name
            stem = re.escape(f"{_safe(self.robot)}-{_safe(self.trial)}")
            # <robot>-<trial>[-<scenario>][-<n>].rrd, as the recorder names its files
            tail = r"(-[A-Za-z0-9_.-]+)?\.rrd"
            if ".." in PurePath(msg.path).parts or not re.fullmatch(stem + tail, name):
                return f"a recording path {msg.path!r} that is not this trial's"
        return ""

    @property
    def done(self) -> bool:
        """The outcome is in: the final snapshot, or the parser's refusal (no trial runs)."""
        return self.snapshot is not None or bool(self.refused)

    def last_tick(self) -> int | None:
        return self.latest.tick if self.latest is not None else None

    def record(self, req: TrialRequest, world: str, wall_s: float, lost: str = "") -> TrialRecord:
        """The trial's record: the snapshot's verdict, or ``aborted`` with ``lost`` (why no
        outcome came), and the metrics of the odometry stream."""
        odom = sorted(self.odom, key=lambda o: o.tick)
        snap, end = self.snapshot, self.end
        if snap is not None:
            status, message, success = snap.status, snap.message, snap.success
            if snap.status == Status.ABORTED and lost:
                message = f"{lost} ({snap.message})"
            in_view = list(snap.objects_in_view)
            pose = Pose(x_m=snap.x_m, y_m=snap.y_m, yaw_rad=snap.yaw_rad)
        else:
            status, success, in_view = Status.ABORTED, False, []
            message = lost or (end.message if end is not None else "") or "no outcome"
            if self.refused:
                message = f"the parser refused the instruction ({self.refused})"
            last = odom[-1] if odom else None
            pose = Pose(
                x_m=last.x_m if last else 0.0,
                y_m=last.y_m if last else 0.0,
                yaw_rad=last.yaw_rad if last else 0.0,
            )
        return TrialRecord(
            robot=self.robot,
            trial=req.trial_id,
            stamp_s=odom[-1].stamp_s if odom else 0.0,
            id=req.id,
            world=world,
            scenario=req.scenario,
            text=req.text,
            mode=req.mode,
            status=status,
            message=message,
            success=success,
            path_length_m=metrics.path_length_m(odom),
            spin_pct=metrics.spin_pct(odom),
            stop_pct=metrics.stop_pct(odom),
            sim_duration_s=metrics.sim_duration_s(odom),
            wall_duration_s=wall_s,
            final_pose=pose,
            target_room=end.target_room if end else "",
            target_furniture=end.target_furniture if end else "",
            objects_in_view=in_view,
            contacts=odom[-1].contacts if odom else 0,
            instruction=req.instruction,
            landmark=req.landmark,
            frame_ambiguous=req.frame_ambiguous,
            local_grounding=bool(end and end.local_grounding),
            retried=req.retried,
        )
