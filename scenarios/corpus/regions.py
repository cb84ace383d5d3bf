"""Room regions, room sides, and what a whole description picks out (its referents).

Room regions ("at the far end of the room") are measured in the room's box from the pose the
description takes: the entry pose for static descriptions (through the door the route from
the start takes), the start pose when the robot starts in the room, the route's end for
route descriptions. A room's side ("the living room on the right") is where the first door
of the route to it lies seen from the start pose: ``left``/``right`` when it is off the
heading line by at least ``SIDE_OFFSET_M``, ``ahead`` when on it, ``behind`` when behind
the robot, ``here`` when the robot starts in the room.
"""

from __future__ import annotations

import math
from typing import Any

from scenarios.corpus.paths import door_path, start_pose
from scenarios.corpus.relations import (
    PROJECTIVE,
    furniture_readings,
    pose_from,
    viewer_holds,
)
from shared.geometry import Point
from shared.schema import Pose
from shared.world import Furniture, Room, World

MIDDLE_RADIUS_M = 1.25
WALL_GAP_M = 0.6
CORNER_RADIUS_M = 1.8
# a door nearer the heading line than this is ahead, not on a side (the walker agrees)
SIDE_OFFSET_M = 0.3
ROOM_SIDES = ("left", "right", "ahead", "behind", "here")


def _room_axes(pose: Pose) -> tuple[tuple[int, int], tuple[int, int]]:
    """Unit heading and unit left of an axis-aligned view (the heading rounded to 90 deg)."""
    q = round(pose.yaw_rad / (math.pi / 2)) * (math.pi / 2)
    h = (round(math.cos(q)), round(math.sin(q)))
    return h, (-h[1], h[0])


def region_holds(region: str, figure: Furniture, room: Room, pose: Pose) -> bool:
    """A region of ``room`` as seen from ``pose`` (facing into the room).

    ``far`` / ``near``: the centroid in the last / first third of the room along the heading;
    ``middle``: within ``MIDDLE_RADIUS_M`` of the room's centre; ``far_wall``, ``left_wall``,
    ``right_wall``: footprint within ``WALL_GAP_M`` of that wall; ``far_left_corner`` etc.:
    centroid within ``CORNER_RADIUS_M`` of that corner.
    """
    b = room.bounds
    (hx, hy), (lx, ly) = _room_axes(pose)
    cx, cy = figure.center_m
    rcx, rcy = b.center
    depth = (b.xmax - b.xmin) * abs(hx) + (b.ymax - b.ymin) * abs(hy)
    width = (b.xmax - b.xmin) * abs(lx) + (b.ymax - b.ymin) * abs(ly)
    # centroid along the heading, 0 at the near wall, and along left, 0 at the centre line
    t = (cx - rcx) * hx + (cy - rcy) * hy + depth / 2
    s = (cx - rcx) * lx + (cy - rcy) * ly
    fb = figure.box
    # footprint extremes along heading / left, measured like t / s
    f_far = max((px - rcx) * hx + (py - rcy) * hy for px, py in fb.corners()) + depth / 2
    f_left = max((px - rcx) * lx + (py - rcy) * ly for px, py in fb.corners())
    f_right = min((px - rcx) * lx + (py - rcy) * ly for px, py in fb.corners())
    if region == "far":
        return t > 2 * depth / 3
    if region == "near":
        return t < depth / 3
    if region == "middle":
        return math.dist((cx, cy), (rcx, rcy)) <= MIDDLE_RADIUS_M
    if region == "far_wall":
        return depth - f_far <= WALL_GAP_M
    if region == "left_wall":
        return width / 2 - f_left <= WALL_GAP_M
    if region == "right_wall":
        return f_right + width / 2 <= WALL_GAP_M
    corners = {
        "far_left_corner": (depth, width / 2),
        "far_right_corner": (depth, -width / 2),
        "near_left_corner": (0.0, width / 2),
        "near_right_corner": (0.0, -width / 2),
    }
    if region in corners:
        ct, cs = corners[region]
        return math.hypot(t - ct, s - cs) <= CORNER_RADIUS_M
    raise ValueError(f"unknown region {region!r}")


def side_of(pose: Pose, point: Point) -> str:
    """'left', 'right', 'ahead' or 'behind': where ``point`` lies for a robot at ``pose``."""
    hx, hy = math.cos(pose.yaw_rad), math.sin(pose.yaw_rad)
    dx, dy = point[0] - pose.x_m, point[1] - pose.y_m
    along, lateral = dx * hx + dy * hy, dx * -hy + dy * hx
    if along < -0.05:
        return "behind"
    if abs(lateral) < SIDE_OFFSET_M:
        return "ahead"
    return "left" if lateral > 0 else "right"


def room_side(world: World, room_id: str, goal: Point | None = None) -> str:
    """The side of ``room_id`` seen from the start pose: that of the first door of the
    shortest route to it (``goal``: the point the route heads for), or 'here'."""
    path = door_path(world, room_id, goal)
    if path is None:
        raise ValueError(f"the {room_id} cannot be reached from the start")
    if not path.doors:
        return "here"
    return side_of(start_pose(world), path.doors[0].center)


# --- what a whole description picks out ------------------------------------------------

FIGURE_KINDS = ("support", "furniture", "viewer", "region")


def figure_holds(
    meaning: dict[str, Any], figure: Furniture, world: World, frame: str | None = None
) -> bool:
    """One chunk's statement about the target furniture holds with ``figure`` in its place.

    ``meaning`` is a corpus ``gold.meaning`` entry; projective furniture relations are judged
    in ``frame``, by default the one the speaker meant, from the stored viewpoint.
    """
    kind = meaning["kind"]
    if kind == "support":
        return meaning["name"] in figure.names
    if kind == "furniture":
        ground = world.furniture_by_id(meaning["ground"])
        if ground.id == figure.id:
            return False
        readings = furniture_readings(
            meaning["relation"], figure, ground, pose_from(meaning["viewpoint"])
        )
        if meaning["relation"] not in PROJECTIVE:
            return readings["intrinsic"]
        return readings[frame or meaning["frame"]]
    if kind == "viewer":
        return viewer_holds(meaning["relation"], figure, pose_from(meaning["viewpoint"]))
    if kind == "region":
        room = world.room(meaning["room"])
        return region_holds(meaning["region"], figure, room, pose_from(meaning["viewpoint"]))
    raise ValueError(f"not a statement about the target furniture: {kind!r}")


def can_hold(f: Furniture) -> bool:
    """An item whose top can hold a small object (the world's ``has_top``; table-like
    items when the world does not say)."""
    return bool(getattr(f, "has_top", f.table_like))


def referents(
    meanings: list[dict[str, Any]], world: World, room_id: str, frame: str | None = None
) -> list[str]:
    """Every item of ``room_id`` the whole description fits (ids, in world order).

    The object lies on a table-like item (or one the description names as its support);
    an item fits when every statement about the target furniture holds for it, projective
    relations taken in ``frame`` (default: the frame meant). One id: the description's truth
    conditions pick out its furniture. Several: they fit each of them, and only a graded
    preference (nearer, more central) or looking can choose.
    """
    about = [m for m in meanings if m.get("kind") in FIGURE_KINDS]
    named = {m["name"] for m in about if m["kind"] == "support"}
    return [
        f.id
        for f in world.furniture
        if f.room == room_id
        and (f.table_like or any(n in f.names for n in named))
        and all(figure_holds(m, f, world, frame) for m in about)
    ]
