"""How well one perceived item fits one RDT node: the degree in [0, 1] of each relation.

- FURNITURE nodes: the histogram of forces (F2) between the candidate's and the
  reference's footprints, read around the direction the relation names, times a nearness
  factor. The direction is taken in two reference frames:
  * intrinsic: the reference's own front (``front_yaw``: a couch's seating side);
  * relative: as seen by the robot from the viewpoint (the pose entering the room), or from
    the item the node names as its viewpoint: the reference's "front" is its side facing
    the viewer, "behind" the far side, left and right the viewer's left and right.
  ``side`` (next to, beside), ``between`` and the named parts (head, foot, far/near end) do
  not depend on the frame.
- ROBOT nodes: the candidate's bearing from the viewpoint (a soft half-plane).
- ROOM / WALL nodes: where the candidate lies in the room's extent, seen from the entry;
  walls in metres.

``grounding.py`` combines these into rankings; ``potential.py`` rates places not yet seen.
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np

from services.reasoner.force_histogram import f2_histogram, footprint_raster
from shared.geometry import Box, wrap_angle
from shared.grounding import box_of, matches
from shared.schema import FurniturePercept, Pose, RdtNode

DIRECTION_ANGLE = {"front": 0.0, "left": math.pi / 2, "right": -math.pi / 2, "back": math.pi}
# "to your left" points into the visual field: ahead on the left more than square left
ROBOT_ANGLE = {"front": 0.0, "left": math.radians(75), "right": -math.radians(75), "back": math.pi}
FRAME_FREE = ("side", "between", "head", "foot", "far_end", "near_end")
UNSEEN_REFERENCE = 0.25  # degree of a relation whose reference has not been perceived
ADJACENT_WEIGHT, ADJACENT_M = 0.75, 0.6  # "next to": any close side, below its ends
ROBOT_NEAR_M = 8.0  # distance scale of the preference for near items in ROBOT relations
FRAME_RATIO = 2.0  # the best item's scores in the two frames differ this much: ambiguous
WALL_NEAR_M, WALL_FALLOFF_M = 0.6, 0.3  # "against the wall": within reach of it, then less
PIXEL_M = 0.05
N_DIRECTIONS = 72


@lru_cache(maxsize=4096)
def _histogram(a: Box, b: Box) -> np.ndarray:
    xmin, ymin = min(a.xmin, b.xmin) - 0.1, min(a.ymin, b.ymin) - 0.1
    xmax, ymax = max(a.xmax, b.xmax) + 0.1, max(a.ymax, b.ymax) + 0.1
    shape = (int(math.ceil((ymax - ymin) / PIXEL_M)), int(math.ceil((xmax - xmin) / PIXEL_M)))
    ra = footprint_raster([(a.xmin, a.ymin, a.xmax, a.ymax)], (xmin, ymin), shape, PIXEL_M)
    rb = footprint_raster([(b.xmin, b.ymin, b.xmax, b.ymax)], (xmin, ymin), shape, PIXEL_M)
    if (ra & rb).any():
        return np.zeros(N_DIRECTIONS + 1)
    return f2_histogram(ra, rb, N_DIRECTIONS)


def hof_degree(argument: Box, referent: Box, direction_rad: float) -> float:
    """Degree to which ``argument`` lies in world direction ``direction_rad`` of ``referent``:
    mu = sum_{|t_k - d| < pi/2} F2(t_k) cos^2(t_k - d) / sum_k F2(t_k)."""
    h = _histogram(argument, referent)[:-1]
    total = float(h.sum())
    if not math.isfinite(total) or total <= 0.0:
        return 0.0
    theta = 2.0 * math.pi * np.arange(len(h)) / len(h)
    diff = np.abs((theta - direction_rad + math.pi) % (2 * math.pi) - math.pi)
    weight = np.where(diff < math.pi / 2, np.cos(diff) ** 2, 0.0)
    return float((h * weight).sum() / total)


def box_gap(a: Box, b: Box) -> float:
    """The smallest distance between two boxes (0 when they touch or overlap)."""
    dx = max(b.xmin - a.xmax, 0.0, a.xmin - b.xmax)
    dy = max(b.ymin - a.ymax, 0.0, a.ymin - b.ymax)
    return math.hypot(dx, dy)


def nearness(a: Box, b: Box, scale_m: float = 1.2) -> float:
    ax, ay = a.center
    gap = max(b.distance(ax, ay) - math.hypot(a.xmax - a.xmin, a.ymax - a.ymin) / 2, 0.0)
    return math.exp(-gap / scale_m)


def frame_front(ref: FurniturePercept, frame: str, viewer: Pose) -> float:
    """World direction of the reference's 'front' in ``frame``."""
    if frame == "intrinsic":
        return ref.front_yaw_rad
    return math.atan2(viewer.y_m - ref.center_y_m, viewer.x_m - ref.center_x_m)


def node_viewer(node: RdtNode, furniture, viewer: Pose) -> Pose:
    """Where a node's relative frame is seen from: the item it names as the viewpoint ("from
    the dresser") once perceived, else the robot's viewpoint."""
    if node.viewer_object:
        for f in furniture:
            if matches(f, node.viewer_object):
                return Pose(x_m=f.center_x_m, y_m=f.center_y_m, yaw_rad=0.0)
    return viewer


def frames_conflict(ref: FurniturePercept, viewer: Pose) -> bool:
    """The reference's intrinsic front faces away from the viewer (frames disagree)."""
    return (
        abs(
            wrap_angle(frame_front(ref, "intrinsic", viewer) - frame_front(ref, "relative", viewer))
        )
        > math.pi / 2
    )


def furniture_degree(
    c: FurniturePercept,
    node: RdtNode,
    memory: dict[str, FurniturePercept],
    frame: str,
    viewer: Pose,
) -> tuple[float, str]:
    refs = [f for f in memory.values() if matches(f, node.reference_object) and f.id != c.id]
    if not refs:
        return UNSEEN_REFERENCE, f"no {node.reference_object} seen yet"
    if node.viewer_object and not any(matches(f, node.viewer_object) for f in memory.values()):
        return UNSEEN_REFERENCE, f"no {node.viewer_object} seen yet (the viewpoint)"
    cb = box_of(c)
    best, why = 0.0, ""
    if node.direction == "between":
        second = node.second_reference_object or node.reference_object
        others = [f for f in memory.values() if matches(f, second) and f.id != c.id]
        for r1 in refs:
            for r2 in others:
                if r1.id == r2.id:
                    continue
                b1, b2 = box_of(r1), box_of(r2)
                (x1, y1), (x2, y2) = b1.center, b2.center
                d12 = math.atan2(y2 - y1, x2 - x1)
                deg = min(hof_degree(cb, b1, d12), hof_degree(cb, b2, d12 + math.pi))
                length = max(math.hypot(x2 - x1, y2 - y1), 1e-6)
                cx, cy = cb.center
                off = abs((x2 - x1) * (cy - y1) - (y2 - y1) * (cx - x1)) / length
                deg *= math.exp(-((off / (0.35 * length)) ** 2))
                if deg > best:
                    best, why = deg, f"between {r1.id} and {r2.id}"
        return best, why or "no pair of references seen"
    for r in refs:
        rb = box_of(r)
        if node.direction in ("head", "foot", "far_end", "near_end"):
            if node.direction in ("far_end", "near_end"):
                yaw = viewed_end_yaw(r, node.direction == "far_end", viewer)
            else:
                yaw = r.front_yaw_rad + (math.pi if node.direction == "head" else 0.0)
            deg = end_degree(cb, rb, yaw)
            if deg > best:
                best, why = deg, f"by the {node.direction.replace('_', ' ')} of {r.id}"
            continue
        # "next to" / "beside" name the item's own ends whatever the viewpoint
        front = r.front_yaw_rad if node.direction == "side" else frame_front(r, frame, viewer)
        if node.direction == "side":  # at either end, or at least close by on any side
            deg = max(
                max(hof_degree(cb, rb, front + a) for a in (math.pi / 2, -math.pi / 2)),
                ADJACENT_WEIGHT * math.exp(-box_gap(cb, rb) / ADJACENT_M),
            )
        else:
            angle = DIRECTION_ANGLE.get(node.direction, 0.0)
            if frame == "relative" and node.direction in ("left", "right"):
                angle = -angle  # facing the reference, the viewer's left is its right
            deg = hof_degree(cb, rb, front + angle)
        deg *= nearness(cb, rb)
        if deg > best:
            tag = "" if node.direction in FRAME_FREE else f", {frame} frame"
            best, why = deg, f"{node.direction} of {r.id}{tag}"
    return best, why


def viewed_end_yaw(ref: FurniturePercept, far: bool, viewer: Pose) -> float:
    """World direction of the end of ``ref``'s long axis farther from (``far``) or nearer to
    the viewer: "at the far end of the couch"."""
    base = 0.0 if ref.size_x_m >= ref.size_y_m else math.pi / 2
    ends = []
    for yaw in (base, base + math.pi):
        half = (ref.size_x_m if base == 0.0 else ref.size_y_m) / 2
        ex = ref.center_x_m + math.cos(yaw) * half
        ey = ref.center_y_m + math.sin(yaw) * half
        ends.append((math.hypot(ex - viewer.x_m, ey - viewer.y_m), yaw))
    return (max if far else min)(ends)[1]


def end_degree(c: Box, ref: Box, end_yaw: float, scale_m: float = 0.5) -> float:
    """How close ``c`` is to the end of ``ref`` facing ``end_yaw`` (a bed's head or foot):
    exp(-d / scale) with d the gap between ``c`` and a strip along that end, as deep as a
    third of the item and reaching 0.7 m beyond it on each side and outward."""
    ux, uy = math.cos(end_yaw), math.sin(end_yaw)
    cx, cy = ref.center
    hx, hy = (ref.xmax - ref.xmin) / 2, (ref.ymax - ref.ymin) / 2
    if abs(ux) >= abs(uy):  # the end is an east or west face
        x_end = cx + math.copysign(hx, ux)
        depth = 2 * hx / 3
        strip = Box(
            min(x_end, x_end - math.copysign(depth, ux)) - (0.7 if ux < 0 else 0.0),
            ref.ymin - 0.7,
            max(x_end, x_end - math.copysign(depth, ux)) + (0.7 if ux > 0 else 0.0),
            ref.ymax + 0.7,
        )
    else:
        y_end = cy + math.copysign(hy, uy)
        depth = 2 * hy / 3
        strip = Box(
            ref.xmin - 0.7,
            min(y_end, y_end - math.copysign(depth, uy)) - (0.7 if uy < 0 else 0.0),
            ref.xmax + 0.7,
            max(y_end, y_end - math.copysign(depth, uy)) + (0.7 if uy > 0 else 0.0),
        )
    gx = max(strip.xmin - c.xmax, 0.0, c.xmin - strip.xmax)
    gy = max(strip.ymin - c.ymax, 0.0, c.ymin - strip.ymax)
    inside = (
        c.xmin >= strip.xmin
        and c.xmax <= strip.xmax
        and c.ymin >= strip.ymin
        and c.ymax <= strip.ymax
    )
    d = math.hypot(gx, gy)
    return 1.0 if inside else math.exp(-d / scale_m) * (0.8 if d == 0.0 else 1.0)


def robot_degree(c: FurniturePercept, direction: str, pose: Pose) -> float:
    """'To your left', 'in front of you': max(0, cos(bearing - direction))^0.7, times a
    mild preference for what is near (exp(-d / 8 m)): of two items ahead, the nearer one."""
    if direction == "middle":
        return 1.0
    dx, dy = c.center_x_m - pose.x_m, c.center_y_m - pose.y_m
    diff = wrap_angle(math.atan2(dy, dx) - pose.yaw_rad - ROBOT_ANGLE.get(direction, 0.0))
    return max(0.0, math.cos(diff)) ** 0.7 * math.exp(-math.hypot(dx, dy) / ROBOT_NEAR_M)


def room_degree(c: FurniturePercept, node: RdtNode, pose: Pose, room: Box, wall: bool) -> float:
    """Where the candidate lies in the room, in the frame of the entry pose."""
    fwd = (math.cos(pose.yaw_rad), math.sin(pose.yaw_rad))
    left = (-fwd[1], fwd[0])

    def fraction(axis: tuple[float, float]) -> float:
        vals = [(x - pose.x_m) * axis[0] + (y - pose.y_m) * axis[1] for x, y in room.corners()]
        v = (c.center_x_m - pose.x_m) * axis[0] + (c.center_y_m - pose.y_m) * axis[1]
        return (v - min(vals)) / max(max(vals) - min(vals), 1e-6)

    def half(axis: tuple[float, float]) -> float:
        return abs(axis[0]) * c.size_x_m / 2 + abs(axis[1]) * c.size_y_m / 2

    extent = (_extent(room, fwd), _extent(room, left))
    return float(
        region_degree(
            node.direction, fraction(fwd), fraction(left), wall, extent, (half(fwd), half(left))
        )
    )


def _extent(room: Box, axis: tuple[float, float]) -> float:
    vals = [x * axis[0] + y * axis[1] for x, y in room.corners()]
    return max(vals) - min(vals)


def wall_degree(direction: str, depth, lateral, extent_m, half_m):
    """How close a footprint is to the wall(s) ``direction`` names, in metres: full within
    ``WALL_NEAR_M`` of it (against it, or close enough to reach), then falling off over
    ``WALL_FALLOFF_M``. ``depth``/``lateral`` are centroid fractions as for
    :func:`region_degree`; ``extent_m`` the room's (depth, width) and ``half_m`` the
    footprint's half-extents along them. Works on floats and NumPy arrays."""
    (d_m, w_m), (hd, hw) = extent_m, half_m
    gaps = {
        "back": (1.0 - depth) * d_m - hd,
        "front": depth * d_m - hd,
        "left": (1.0 - lateral) * w_m - hw,
        "right": lateral * w_m - hw,
    }
    gaps["side"] = np.minimum(gaps["left"], gaps["right"])
    gaps["any"] = np.minimum(np.minimum(gaps["back"], gaps["front"]), gaps["side"])
    gap = gaps.get(direction)
    if gap is None:
        return 0.5 + 0.0 * depth
    return np.exp(-np.maximum(gap - WALL_NEAR_M, 0.0) / WALL_FALLOFF_M)


def region_degree(direction: str, depth, lateral, wall: bool, extent_m=None, half_m=(0.0, 0.0)):
    """Degree of a room region from the position's depth (0 at the entry, 1 at the far
    side) and lateral fraction (0 on the right, 1 on the left), seen from the entry: a ramp
    over the far 60% of the room toward that side ("in the back", "on the left side").
    A wall ("against the back wall") with the room's ``extent_m`` known is measured in
    metres (:func:`wall_degree`). Works on floats and NumPy arrays."""
    if wall and extent_m is not None:
        return wall_degree(direction, depth, lateral, extent_m, half_m)
    t = {
        "back": depth,
        "front": 1.0 - depth,
        "left": lateral,
        "right": 1.0 - lateral,
        "side": np.maximum(lateral, 1.0 - lateral),
        "any": np.maximum(np.maximum(depth, 1.0 - depth), np.maximum(lateral, 1.0 - lateral)),
        # any corner: near a side wall and near an end wall at once
        "corner": np.minimum(np.maximum(depth, 1.0 - depth), np.maximum(lateral, 1.0 - lateral)),
    }.get(direction)
    if t is None:
        if direction == "middle":
            return np.clip(1.0 - 2.5 * np.abs(depth - 0.5) - 1.5 * np.abs(lateral - 0.5), 0, 1)
        return 0.5 + 0.0 * depth
    lo = 0.55 if wall else 0.4
    return np.clip((t - lo) / (0.95 - lo), 0.0, 1.0)
