"""The static map of a recording (``world/map/...``) and the robot's display geometry.

Coordinates are the world frame, metres (x east, y north). Rerun's 2D view draws +y
downwards, so north is at the bottom of the picture; the data is not flipped.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import rerun as rr

from shared.geometry import Point
from shared.world import World

WALL_COLOR = (90, 90, 90)
DOOR_COLOR = (60, 170, 80)
ROOM_COLOR = (120, 140, 200)
FURNITURE_COLOR = (200, 150, 90)


@dataclass(frozen=True, kw_only=True)
class Display:
    """Robot and sensor sizes used to draw the robot (the world's, else the paper's)."""

    robot_radius_m: float = 0.25
    fov_deg: float = 57.0
    range_m: float = 4.0
    heading_m: float = 0.5  # length of the heading arrow
    arc_points: int = 12
    trajectory_every: int = 1  # log the trajectory strip every N odometry ticks (and at the end)
    percepts_on_change: bool = False  # log percepts only when what is in view changes

    @classmethod
    def from_world(cls, world: World | None) -> Display:
        if world is None:
            return cls()
        sensor = world.robot.sensor
        return cls(
            robot_radius_m=world.robot.radius_m,
            fov_deg=sensor.horizontal_fov_deg,
            range_m=sensor.max_range_m,
        )


def view_cone(
    x: float, y: float, yaw: float, fov_deg: float, range_m: float, arc_points: int = 12
) -> list[Point]:
    """Closed wedge: apex, arc from the right edge (yaw - fov/2) to the left edge, apex."""
    half = math.radians(fov_deg) / 2
    arc = [
        (x + range_m * math.cos(a), y + range_m * math.sin(a))
        for a in np.linspace(yaw - half, yaw + half, max(2, arc_points))
    ]
    return [(x, y), *arc, (x, y)]


def log_map(rec: rr.RecordingStream, world: World) -> None:
    """Walls, door gaps, room outlines with names, furniture footprints; all static."""
    rec.log(
        "world/map/walls",
        rr.LineStrips2D([list(w) for w in world.walls], radii=0.04, colors=WALL_COLOR),
        static=True,
        strict=True,
    )
    if world.doors:
        rec.log(
            "world/map/doors",
            rr.LineStrips2D(
                [[d.a, d.b] for d in world.doors],
                radii=0.06,
                colors=DOOR_COLOR,
                labels=[d.id for d in world.doors],
            ),
            static=True,
            strict=True,
        )
    rec.log(
        "world/map/rooms",
        rr.LineStrips2D(
            [[*r.polygon_m, r.polygon_m[0]] for r in world.rooms],
            radii=0.02,
            colors=ROOM_COLOR,
            labels=[r.names[0] for r in world.rooms],
            show_labels=True,
        ),
        static=True,
        strict=True,
    )
    if world.furniture:
        rec.log(
            "world/map/furniture",
            rr.Boxes2D(
                centers=[f.center_m for f in world.furniture],
                sizes=[f.size_m for f in world.furniture],
                labels=[f.id for f in world.furniture],
                colors=FURNITURE_COLOR,
                show_labels=True,
            ),
            static=True,
            strict=True,
        )
