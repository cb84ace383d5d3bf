"""Where to stand to see what lies on a furniture top, from the robot's own sensor model.

The planner reasons only with what it knows (structure walls and perceived furniture): a
viewpoint is good when the top's centre is in range of small-object recognition, inside the
vertical field of view, not closer than the depth sensor's minimum range, and not hidden
by a wall or a taller perceived item.
"""

from __future__ import annotations

import math

from shared.geometry import Box, Point, segments_intersect
from shared.world import SensorSpec


def sight_clear(
    sensor_xy: Point,
    sensor_h: float,
    target: tuple[float, float, float],
    walls: list[tuple[Point, Point]],
    boxes: list[tuple[Box, float]],
) -> bool:
    for p, q in walls:
        if segments_intersect(sensor_xy, target[:2], p, q):
            return False
    for box, height in boxes:
        span = box.segment_interval(sensor_xy, target[:2])
        if span is None:
            continue
        z0 = sensor_h + span[0] * (target[2] - sensor_h)
        z1 = sensor_h + span[1] * (target[2] - sensor_h)
        if min(z0, z1) < height - 1e-6:
            return False
    return True


def viewpoints(
    top: Box,
    top_height_m: float,
    sensor: SensorSpec,
    walls,
    boxes,
    free=lambda x, y: True,
    margin_m: float = 0.12,
) -> list[tuple[Point, float]]:
    """Candidate (position, distance to the top's centre) to look at the top from."""
    tan_v = math.tan(math.radians(sensor.vertical_fov_deg) / 2)
    drop = sensor.height_m - top_height_m
    near = max(sensor.min_range_m + margin_m, abs(drop) / tan_v + margin_m)
    far = sensor.small_object_recognition_range_m - margin_m
    cx, cy = top.center
    out = []
    for k in range(48):
        a = 2 * math.pi * k / 48
        ux, uy = math.cos(a), math.sin(a)
        for extra in (0.05, 0.25, 0.45, 0.7):
            # distance from the centre so that the nearest top edge is `near` + extra away
            r = _exit_distance(top, ux, uy) + near + extra
            x, y = cx + ux * r, cy + uy * r
            if math.hypot(r, drop) > far or not free(x, y):  # the top's centre in range
                continue
            if sight_clear(
                (x, y),
                sensor.height_m,
                (cx, cy, top_height_m),
                walls,
                [(b, h) for b, h in boxes if b != top],
            ):
                out.append(((x, y), r))
                break
    return out


def sees_top(
    xy: Point,
    top: Box,
    top_height_m: float,
    sensor: SensorSpec,
    walls,
    boxes,
    margin_m: float = 0.12,
) -> bool:
    """From ``xy``, facing its centre, all of the top is in view: its nearest edge far enough
    for the vertical field of view and the minimum range, its farthest corner within
    small-object recognition range, its width inside the horizontal field of view, and
    nothing hides its centre. Stricter than the spots :func:`viewpoints` offers, since it
    judges where the robot already is and the object may lie anywhere on the top."""
    tan_v = math.tan(math.radians(sensor.vertical_fov_deg) / 2)
    drop = sensor.height_m - top_height_m
    near = max(sensor.min_range_m + margin_m, abs(drop) / tan_v + margin_m)
    far = sensor.small_object_recognition_range_m - margin_m
    cx, cy = top.center
    nx = min(max(xy[0], top.xmin), top.xmax)
    ny = min(max(xy[1], top.ymin), top.ymax)
    if math.hypot(xy[0] - nx, xy[1] - ny) < near:
        return False
    corners = [
        (top.xmin, top.ymin),
        (top.xmin, top.ymax),
        (top.xmax, top.ymin),
        (top.xmax, top.ymax),
    ]
    if max(math.hypot(math.hypot(xy[0] - px, xy[1] - py), drop) for px, py in corners) > far:
        return False
    mid = math.atan2(cy - xy[1], cx - xy[0])
    spread = max(
        abs(math.remainder(math.atan2(py - xy[1], px - xy[0]) - mid, math.tau))
        for px, py in corners
    )
    if spread > math.radians(sensor.horizontal_fov_deg) / 2 - math.radians(3):
        return False
    others = [(b, h) for b, h in boxes if b != top]
    return sight_clear(xy, sensor.height_m, (cx, cy, top_height_m), walls, others)


def _exit_distance(box: Box, ux: float, uy: float) -> float:
    """Distance from the box centre to its boundary along unit direction (ux, uy)."""
    hx, hy = (box.xmax - box.xmin) / 2, (box.ymax - box.ymin) / 2
    tx = hx / abs(ux) if abs(ux) > 1e-9 else math.inf
    ty = hy / abs(uy) if abs(uy) > 1e-9 else math.inf
    return min(tx, ty)
