"""Following one trial from what the mesh publishes, and its record (pure: no bus).

The mesh client (Zenoh) and the in-memory runner both feed a :class:`TrialWatch` the samples
they see and build the trial's record with :meth:`TrialWatch.record`, so a record means the
same whichever bus ran the trial.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from shared import keys, metrics
from shared.codec import decode
from shared.errors import DecodeError
from shared.schema import (
    ErrorEvent,
    Odometry,
    Pose,
    RecordingSaved,
    SensorSnapshot,
    Status,
    TrialEnd,
    TrialRecord,
)

PARSER_ERRORS = f"{keys.ERROR}/parser"  # a refused instruction: the trial never starts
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

    def on_sample(self, key_expr: str, payload: bytes) -> None:
        """Keep what belongs to this trial (undecodable samples are noted, not fatal)."""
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
        if isinstance(msg, Odometry):
            self.odom.append(msg)
        elif isinstance(msg, TrialEnd):
            self.end = self.end or msg
        elif isinstance(msg, SensorSnapshot):
            self.snapshot = msg
        elif isinstance(msg, ErrorEvent):
            self.refused = self.refused or f"{msg.error}: {msg.detail}"
        else:
            self.recording = msg

    @property
    def done(self) -> bool:
        """The outcome is in: the final snapshot, or the parser's refusal (no trial runs)."""
        return self.snapshot is not None or bool(self.refused)

    def last_tick(self) -> int | None:
        return max((o.tick for o in self.odom), default=None)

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
            message = lost or "no outcome"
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
        )
