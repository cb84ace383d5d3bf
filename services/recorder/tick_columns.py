"""The per-tick part of a recording (odometry and velocity commands), sent in columns.

A trial sends odometry and a velocity command about ten times per simulated second and far
faster in lock-step; logging each as its own row would cost more than the rest of the
recorder together. Ticks are queued here and sent together with ``rr.send_columns`` (one
call per entity for all queued ticks) when the file is flushed, every 0.1 s of wall time.
What does not change from tick to tick (radii, colours, labels, series names) is logged
once per file as static data (:func:`log_tick_styles`).

The trajectory is logged in parts of ``TRAJECTORY_PART`` poses
(``world/robot/trajectory/part_<k>``): each part is a strip that grows with the ticks of its
part and then stays, so the viewer draws the whole way up to the time cursor while the data
grows with the number of poses, not with its square. The whole way is logged once more on
``world/robot/trajectory`` when the trial ends.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import rerun as rr

from services.recorder.map_log import Display, view_cone

ROBOT_COLOR = (40, 110, 230)
CONE_COLOR = (250, 200, 40)
TRAJECTORY_PART = 100  # poses per trajectory part
SIM_TIME, SEQ = "sim_time", "seq"


def log_tick_styles(rec: rr.RecordingStream, robot: str, d: Display) -> None:
    """Static styling of the per-tick entities, logged once per file."""
    rec.log(
        "world/robot",
        rr.Points2D.from_fields(radii=d.robot_radius_m, colors=ROBOT_COLOR, labels=[robot]),
        rr.Arrows2D.from_fields(colors=ROBOT_COLOR),
        static=True,
        strict=True,
    )
    rec.log(
        "world/robot/cone",
        rr.LineStrips2D.from_fields(radii=0.02, colors=CONE_COLOR),
        static=True,
        strict=True,
    )
    for entity, name in (
        ("plots/odom/v_mps", "measured v (m/s)"),
        ("plots/odom/w_radps", "measured w (rad/s)"),
        ("plots/odom/contacts", "contacts"),
        ("plots/cmd_vel/v_mps", "commanded v (m/s)"),
        ("plots/cmd_vel/w_radps", "commanded w (rad/s)"),
    ):
        rec.log(entity, rr.SeriesLines(names=name), static=True, strict=True)


def trajectory_strip(poses: list[tuple[float, float]]) -> rr.LineStrips2D:
    return rr.LineStrips2D([np.asarray(poses, dtype=np.float64)], radii=0.03, colors=ROBOT_COLOR)


@dataclass
class TickColumns:
    """Ticks of one file waiting to be sent; :meth:`send` empties it."""

    display: Display
    poses: list[tuple[float, float]] = field(default_factory=list)  # the whole way so far
    _odom: list[tuple[int, float, float, float, float, float, float, int]] = field(
        default_factory=list
    )  # seq, sim_s, x, y, yaw, v, w, contacts
    _cmd: list[tuple[int, float, float, float]] = field(default_factory=list)  # seq, sim, v, w
    _parts: dict[int, list[tuple[int, float, int]]] = field(default_factory=dict)
    _styled_parts: set[int] = field(default_factory=set)

    def __len__(self) -> int:
        return len(self._odom) + len(self._cmd)

    def odometry(
        self, seq: int, sim_s: float, x: float, y: float, yaw: float, v: float, w: float, c: int
    ) -> None:
        self.poses.append((x, y))
        self._odom.append((seq, sim_s, x, y, yaw, v, w, c))
        n = len(self.poses)
        part = (n - 1) // TRAJECTORY_PART
        if (n - 1) % max(self.display.trajectory_every, 1) == 0 or n % TRAJECTORY_PART == 0:
            self._parts.setdefault(part, []).append((seq, sim_s, n))

    def command(self, seq: int, sim_s: float, v: float, w: float) -> None:
        self._cmd.append((seq, sim_s, v, w))

    def send(self, recs: list[rr.RecordingStream]) -> None:
        """Send every queued tick to each of ``recs`` (columns built once), then forget
        them."""
        if self._odom:
            self._send_odometry(recs)
        if self._cmd:
            rows = self._cmd
            index = _indexes([r[0] for r in rows], [r[1] for r in rows])
            for entity, col in (("plots/cmd_vel/v_mps", 2), ("plots/cmd_vel/w_radps", 3)):
                _scalars(recs, entity, index, [r[col] for r in rows])
            self._cmd = []
        for part, rows in self._parts.items():
            self._send_part(recs, part, rows)
        self._parts = {}

    def _send_odometry(self, recs: list[rr.RecordingStream]) -> None:
        rows, d = self._odom, self.display
        index = _indexes([r[0] for r in rows], [r[1] for r in rows])
        xy = np.asarray([(r[2], r[3]) for r in rows], dtype=np.float64)
        heading = np.asarray(
            [(d.heading_m * math.cos(r[4]), d.heading_m * math.sin(r[4])) for r in rows]
        )
        robot = [
            *rr.Points2D.columns(positions=xy),
            *rr.Arrows2D.columns(origins=xy, vectors=heading),
        ]
        cones = [view_cone(r[2], r[3], r[4], d.fov_deg, d.range_m, d.arc_points) for r in rows]
        cone = rr.LineStrips2D.columns(strips=cones).partition([1] * len(rows))
        for rec in recs:
            rr.send_columns("world/robot", indexes=index, columns=robot, recording=rec)
            rr.send_columns("world/robot/cone", indexes=index, columns=cone, recording=rec)
        for entity, col in (
            ("plots/odom/v_mps", 5),
            ("plots/odom/w_radps", 6),
            ("plots/odom/contacts", 7),
        ):
            _scalars(recs, entity, index, [float(r[col]) for r in rows])
        self._odom = []

    def _send_part(self, recs: list[rr.RecordingStream], part: int, rows: list) -> None:
        entity = f"world/robot/trajectory/part_{part}"
        style = part not in self._styled_parts
        self._styled_parts.add(part)
        start = max(part * TRAJECTORY_PART - 1, 0)  # joined to the previous part's end
        strips = [np.asarray(self.poses[start:n], dtype=np.float64) for _, _, n in rows]
        columns = rr.LineStrips2D.columns(strips=strips).partition([1] * len(rows))
        index = _indexes([r[0] for r in rows], [r[1] for r in rows])
        for rec in recs:
            if style:
                rec.log(
                    entity,
                    rr.LineStrips2D.from_fields(radii=0.03, colors=ROBOT_COLOR),
                    static=True,
                    strict=True,
                )
            rr.send_columns(entity, indexes=index, columns=columns, recording=rec)


def _indexes(seqs: list[int], sims: list[float]) -> list[rr.TimeColumn]:
    return [rr.TimeColumn(SEQ, sequence=seqs), rr.TimeColumn(SIM_TIME, duration=sims)]


def _scalars(recs: list[rr.RecordingStream], entity: str, index: list, values: list) -> None:
    columns = rr.Scalars.columns(scalars=values)
    for rec in recs:
        rr.send_columns(entity, indexes=index, columns=columns, recording=rec)
