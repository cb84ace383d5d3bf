"""Furniture relations in the intrinsic and relative frames, and viewer relations.

Furniture relations ("behind the couch") hold in one of two frames:

- **intrinsic**: the ground's own axes. Its front is ``front_yaw_rad`` (seating side of a couch
  or chair, foot of a bed); its left is the front turned +90 deg (the left hand of someone
  sitting in it, or lying in it, facing its front). With ``a``/``b`` the figure centroid's
  offsets from the ground centroid along front/left and ``hf``/``hl`` the ground's
  half-extents along them, "front" holds when ``a > hf`` and ``|b| <= hl + (a - hf)`` (beyond
  the front edge, within 45 deg spreading from the edges: the acceptance region of projective
  prepositions); "behind", "left", "right" likewise along -front, left, -left.
- **relative** (the viewer's frame as English uses it: the ground "faces" the viewer).
  Seen from viewpoint ``v``, the ground subtends a window of bearings. "in front of G": the
  figure centroid's bearing lies in that window and it is nearer to ``v`` than G's centroid
  (it stands between the viewer and G); "behind G": same window, farther; "left of G" /
  "right of G": bearing outside the window on the viewer's left / right, by at most
  ``MAX_SIDE_DEG``.

Both need the footprints at most ``MAX_PROJECTIVE_GAP_M`` apart. Frame-free relations:
"next to" (footprint gap <= ``NEXT_TO_GAP_M``), "near" (<= ``NEAR_GAP_M``).

Viewer relations ("on your right", "to the right side", "in front of you": the paper's ROBOT
reference) use the bearing of the figure centroid relative to the viewer's heading.
Poses are :class:`shared.schema.Pose`; records store them as ``[x, y, yaw]`` lists
(:func:`pose_list`, :func:`pose_from`).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from shared.geometry import Box, pose_of, wrap_angle
from shared.schema import Pose
from shared.world import Furniture

MAX_PROJECTIVE_GAP_M = 1.5
NEXT_TO_GAP_M = 0.6
NEAR_GAP_M = 1.2
MAX_SIDE_DEG = 60.0
# viewer relations: bearing of the centroid relative to the heading, degrees
AHEAD_DEG = 30.0
SIDE_MIN_DEG, SIDE_MAX_DEG = 20.0, 160.0
VIEWER_RANGE_M = 6.0
# a route ends with its goal furniture this near and this close to the heading
GOAL_RANGE_M = 3.0
GOAL_CONE_DEG = 60.0

PROJECTIVE = ("front", "behind", "left", "right")
FRAME_FREE = ("next_to", "near")
FRAMES = ("intrinsic", "relative")


def pose_list(pose: Pose) -> list[float]:
    """A pose as a record stores it: ``[x, y, yaw]``, rounded to mm and 0.1 mrad."""
    return [round(pose.x_m, 3), round(pose.y_m, 3), round(pose.yaw_rad, 4)]


def pose_from(v: Sequence[float]) -> Pose:
    """The pose of a stored ``[x, y, yaw]`` list."""
    return pose_of(v[0], v[1], v[2])


# --- geometry helpers -------------------------------------------------------------------


def box_gap(a: Box, b: Box) -> float:
    """Distance between two footprints (0 when they touch or overlap)."""
    dx = max(a.xmin - b.xmax, 0.0, b.xmin - a.xmax)
    dy = max(a.ymin - b.ymax, 0.0, b.ymin - a.ymax)
    return math.hypot(dx, dy)


def _half_extent(box: Box, ux: float, uy: float) -> float:
    return (box.xmax - box.xmin) / 2 * abs(ux) + (box.ymax - box.ymin) / 2 * abs(uy)


def _bearing(x: float, y: float, px: float, py: float) -> float:
    return math.atan2(py - y, px - x)


def relative_bearing_deg(pose: Pose, px: float, py: float) -> float:
    """Bearing of the point (px, py) from the pose's heading, degrees, > 0 on the left."""
    return math.degrees(wrap_angle(_bearing(pose.x_m, pose.y_m, px, py) - pose.yaw_rad))


def _in_region(a: float, b: float, hf: float, hl: float, rel: str) -> bool:
    if rel == "front":
        return a > hf and abs(b) <= hl + (a - hf)
    if rel == "behind":
        return a < -hf and abs(b) <= hl + (-a - hf)
    if rel == "left":
        return b > hl and abs(a) <= hf + (b - hl)
    if rel == "right":
        return b < -hl and abs(a) <= hf + (-b - hl)
    raise ValueError(f"not a projective relation: {rel!r}")


# --- furniture relations ----------------------------------------------------------------


def intrinsic_holds(rel: str, figure: Furniture, ground: Furniture) -> bool:
    """``figure`` is ``rel`` of ``ground`` in the ground's intrinsic frame."""
    if box_gap(figure.box, ground.box) > MAX_PROJECTIVE_GAP_M:
        return False
    fx, fy = math.cos(ground.front_yaw_rad), math.sin(ground.front_yaw_rad)
    lx, ly = -fy, fx
    dx = figure.center_m[0] - ground.center_m[0]
    dy = figure.center_m[1] - ground.center_m[1]
    a, b = dx * fx + dy * fy, dx * lx + dy * ly
    return _in_region(a, b, _half_extent(ground.box, fx, fy), _half_extent(ground.box, lx, ly), rel)


def bearing_window(box: Box, vx: float, vy: float) -> tuple[float, float, float]:
    """(centre bearing, lowest, highest offset from it) of a footprint seen from (vx, vy)."""
    cx, cy = box.center
    mid = _bearing(vx, vy, cx, cy)
    offs = [wrap_angle(_bearing(vx, vy, px, py) - mid) for px, py in box.corners()]
    return mid, min(offs), max(offs)


def relative_holds(rel: str, figure: Furniture, ground: Furniture, viewer: Pose) -> bool:
    """``figure`` is ``rel`` of ``ground`` as seen from ``viewer`` (relative frame)."""
    if box_gap(figure.box, ground.box) > MAX_PROJECTIVE_GAP_M:
        return False
    vx, vy = viewer.x_m, viewer.y_m
    mid, lo, hi = bearing_window(ground.box, vx, vy)
    off = wrap_angle(_bearing(vx, vy, *figure.center_m) - mid)
    d_fig = math.dist((vx, vy), figure.center_m)
    d_gnd = math.dist((vx, vy), ground.center_m)
    inside = lo <= off <= hi
    side = math.radians(MAX_SIDE_DEG)
    if rel == "front":
        return inside and d_fig < d_gnd
    if rel == "behind":
        return inside and d_fig > d_gnd
    if rel == "left":  # counter-clockwise of the window, as the viewer sees it
        return hi < off <= hi + side
    if rel == "right":
        return lo - side <= off < lo
    raise ValueError(f"not a projective relation: {rel!r}")


def frame_free_holds(rel: str, figure: Furniture, ground: Furniture) -> bool:
    gap = box_gap(figure.box, ground.box)
    if rel == "next_to":
        return gap <= NEXT_TO_GAP_M
    if rel == "near":
        return gap <= NEAR_GAP_M
    raise ValueError(f"not a frame-free relation: {rel!r}")


def furniture_readings(
    rel: str, figure: Furniture, ground: Furniture, viewer: Pose
) -> dict[str, bool]:
    """Truth of the relation in each frame (equal for frame-free relations).

    ``foot_of`` ("at the foot of the bed") names an intrinsic part: the ground's front in
    every frame.
    """
    if rel == "foot_of":
        v = intrinsic_holds("front", figure, ground)
        return {"intrinsic": v, "relative": v}
    if rel in FRAME_FREE:
        v = frame_free_holds(rel, figure, ground)
        return {"intrinsic": v, "relative": v}
    return {
        "intrinsic": intrinsic_holds(rel, figure, ground),
        "relative": relative_holds(rel, figure, ground, viewer),
    }


# --- viewer relations -------------------------------------------------------------------


def viewer_holds(rel: str, figure: Furniture, pose: Pose) -> bool:
    """ROBOT reference: the figure is ``rel`` (front/left/right) of the viewer at ``pose``."""
    if math.dist((pose.x_m, pose.y_m), figure.center_m) > VIEWER_RANGE_M:
        return False
    b = relative_bearing_deg(pose, *figure.center_m)
    if rel == "front":
        return abs(b) <= AHEAD_DEG
    if rel == "left":
        return SIDE_MIN_DEG <= b <= SIDE_MAX_DEG
    if rel == "right":
        return -SIDE_MAX_DEG <= b <= -SIDE_MIN_DEG
    raise ValueError(f"not a viewer relation: {rel!r}")


def goal_in_view(pose: Pose, furniture: Furniture) -> bool:
    """The furniture within ``GOAL_RANGE_M`` and ``GOAL_CONE_DEG`` of the heading."""
    return (
        math.dist((pose.x_m, pose.y_m), furniture.center_m) <= GOAL_RANGE_M
        and abs(relative_bearing_deg(pose, *furniture.center_m)) <= GOAL_CONE_DEG
    )
