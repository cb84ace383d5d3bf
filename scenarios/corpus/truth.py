"""What makes a spatial description true in the world (the corpus's truth conditions).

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
reference) use the bearing of the figure centroid relative to the viewer's heading. Room
regions ("at the far end of the room") are measured in the room's box from the pose the
description takes (the entry pose for static descriptions). Room sides ("the living room
on the right") are the side of the room's door seen from the start pose.

A route description is walked by :func:`walk` on an :class:`OccupancyGrid` of the walls and
every furniture footprint, inflated by the robot radius; see :func:`steps_of` for the moves.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from typing import Any

from shared.geometry import Box, wrap_angle
from shared.occupancy import OccupancyGrid
from shared.world import ENTRY_DEPTH_M, Furniture, Room, World

MAX_PROJECTIVE_GAP_M = 1.5
NEXT_TO_GAP_M = 0.6
NEAR_GAP_M = 1.2
MAX_SIDE_DEG = 60.0
# viewer relations: bearing of the centroid relative to the heading, degrees
AHEAD_DEG = 30.0
SIDE_MIN_DEG, SIDE_MAX_DEG = 20.0, 160.0
VIEWER_RANGE_M = 6.0
# room regions
MIDDLE_RADIUS_M = 1.25
WALL_GAP_M = 0.6
CORNER_RADIUS_M = 1.8
# walking
# "through the door" ends this far past the door's wall (where the planner stands too)
FEW_STEPS_M = 1.0  # "a few steps", "a little" (the reasoner's phrase dictionary agrees)
MIN_ADVANCE_M = 0.3  # a "go forward" that cannot move this far is false
SAMPLE_M = 0.02
GOAL_RANGE_M = 3.0
GOAL_CONE_DEG = 60.0

PROJECTIVE = ("front", "behind", "left", "right")
FRAME_FREE = ("next_to", "near")
FRAMES = ("intrinsic", "relative")


@dataclass(frozen=True)
class Pose:
    x: float
    y: float
    yaw: float

    def as_list(self) -> list[float]:
        return [round(self.x, 3), round(self.y, 3), round(self.yaw, 4)]

    @classmethod
    def of(cls, v: list[float] | tuple[float, float, float]) -> Pose:
        return cls(float(v[0]), float(v[1]), float(v[2]))


def start_pose(world: World) -> Pose:
    r = world.robot
    return Pose(r.start_x_m, r.start_y_m, r.start_yaw_rad)


def entry_pose(world: World, room_id: str) -> Pose:
    """Just inside the room's door, facing into the room (the view on walking in)."""
    door = world.door_of(room_id)
    room = world.room(room_id)
    inward = 1.0 if room.bounds.center[0] > door.wall_x_m else -1.0
    return Pose(
        door.wall_x_m + inward * ENTRY_DEPTH_M, door.center[1], 0.0 if inward > 0 else math.pi
    )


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
    return math.degrees(wrap_angle(_bearing(pose.x, pose.y, px, py) - pose.yaw))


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
    mid, lo, hi = bearing_window(ground.box, viewer.x, viewer.y)
    off = wrap_angle(_bearing(viewer.x, viewer.y, *figure.center_m) - mid)
    d_fig = math.dist((viewer.x, viewer.y), figure.center_m)
    d_gnd = math.dist((viewer.x, viewer.y), ground.center_m)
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
    """Truth of the relation in each frame (equal for frame-free relations)."""
    if rel in FRAME_FREE:
        v = frame_free_holds(rel, figure, ground)
        return {"intrinsic": v, "relative": v}
    return {
        "intrinsic": intrinsic_holds(rel, figure, ground),
        "relative": relative_holds(rel, figure, ground, viewer),
    }


# --- viewer relations, room regions, room sides ----------------------------------------


def viewer_holds(rel: str, figure: Furniture, pose: Pose) -> bool:
    """ROBOT reference: the figure is ``rel`` (front/left/right) of the viewer at ``pose``."""
    if math.dist((pose.x, pose.y), figure.center_m) > VIEWER_RANGE_M:
        return False
    b = relative_bearing_deg(pose, *figure.center_m)
    if rel == "front":
        return abs(b) <= AHEAD_DEG
    if rel == "left":
        return SIDE_MIN_DEG <= b <= SIDE_MAX_DEG
    if rel == "right":
        return -SIDE_MAX_DEG <= b <= -SIDE_MIN_DEG
    raise ValueError(f"not a viewer relation: {rel!r}")


def _room_axes(room: Room, pose: Pose) -> tuple[tuple[float, float], tuple[float, float]]:
    """Unit heading and unit left of an axis-aligned view (the heading rounded to 90 deg)."""
    q = round(pose.yaw / (math.pi / 2)) * (math.pi / 2)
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
    (hx, hy), (lx, ly) = _room_axes(room, pose)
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


def room_side(world: World, room_id: str) -> str:
    """'left' or 'right': the side of the room's door seen from the start pose."""
    door = world.door_of(room_id)
    b = relative_bearing_deg(start_pose(world), *door.center)
    return "left" if b > 0 else "right"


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
        if meaning["relation"] == "foot_of":
            return intrinsic_holds("front", figure, ground)
        readings = furniture_readings(
            meaning["relation"], figure, ground, Pose.of(meaning["viewpoint"])
        )
        if meaning["relation"] not in PROJECTIVE:
            return readings["intrinsic"]
        return readings[frame or meaning["frame"]]
    if kind == "viewer":
        return viewer_holds(meaning["relation"], figure, Pose.of(meaning["viewpoint"]))
    if kind == "region":
        room = world.room(meaning["room"])
        return region_holds(meaning["region"], figure, room, Pose.of(meaning["viewpoint"]))
    raise ValueError(f"not a statement about the target furniture: {kind!r}")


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


# --- routes -----------------------------------------------------------------------------

_WORD = re.compile(r"[a-z]+")
TURN_SIDES = ("left", "right")
ENTER_WORDS = {"through", "into", "enter", "door", "doorway", "inside"}
FORWARD_WORDS = {
    "forward",
    "straight",
    "ahead",
    "down",
    "continue",
    "keep",
    "walk",
    "go",
    "head",
    "proceed",
    "move",
}
FEW_STEPS = (
    "a few steps",
    "a couple of steps",
    "a couple steps",
    "a little",
    "a bit",
    "a step or two",
)


@dataclass(frozen=True)
class Step:
    """One move: ``forward`` (until the next cue, or ``distance_m``), ``halfway`` (to the
    room's middle along the heading), ``turn`` (90 deg to ``side``), ``enter`` (through the
    door ahead, ``ENTRY_DEPTH_M`` into the room)."""

    kind: str
    side: str = ""
    distance_m: float | None = None
    to_wall: bool = False  # "go forward to the wall": what stops the robot must be a wall


def steps_of(move: str) -> list[Step]:
    """The moves one motion phrase prescribes, in order (turn first, then the translation).

    "take a right through the door" -> turn right, enter; "go forward" -> forward;
    "walk a few steps" -> forward 1 m; "go halfway into the room", "walk to the middle of
    the room" -> halfway; "go forward to the wall" -> forward, stopped by a wall;
    "turn left" -> turn left; "into the living room" -> enter.
    Raises ValueError for a phrase with no move, or with two turn directions.
    """
    low = move.lower()
    ws = _WORD.findall(low)
    sides = [s for s in TURN_SIDES if s in ws]
    if len(sides) > 1:
        raise ValueError(f"two turn directions in {move!r}")
    steps = [Step("turn", sides[0])] if sides else []
    if "halfway" in ws or "middle" in ws:  # "go halfway into the room" enters no door
        steps.append(Step("halfway"))
    elif any(w in ENTER_WORDS for w in ws):
        steps.append(Step("enter"))
    elif any(p in low for p in FEW_STEPS):
        steps.append(Step("forward", distance_m=FEW_STEPS_M))
    elif not sides and any(w in FORWARD_WORDS for w in ws):
        steps.append(Step("forward", to_wall="wall" in ws))
    if not steps:
        raise ValueError(f"no move in {move!r}")
    return steps


@dataclass
class Walk:
    ok: bool
    reason: str
    poses: list[Pose] = field(default_factory=list)  # after every step
    rooms: list[str] = field(default_factory=list)  # rooms passed through, in order

    @property
    def final(self) -> Pose:
        return self.poses[-1]


def world_grid(
    world: World,
    inflation_m: float | None = None,
    resolution_m: float = 0.05,
    furniture: bool = True,
) -> OccupancyGrid:
    """Known walls plus every furniture footprint, inflated by the robot radius.

    The bounds extend past the outer walls: a wall on the grid's last row or column would
    be clipped away when the obstacles are drawn.
    """
    xs = [p[0] for r in world.rooms for p in r.polygon_m]
    ys = [p[1] for r in world.rooms for p in r.polygon_m]
    pad = 0.5
    grid = OccupancyGrid(
        Box(min(xs) - pad, min(ys) - pad, max(xs) + pad, max(ys) + pad),
        list(world.walls),
        resolution_m=resolution_m,
        inflation_m=world.robot.radius_m if inflation_m is None else inflation_m,
    )
    if furniture:
        for f in world.furniture:
            grid.add_box(f.id, f.box)
    return grid


class _Walker:
    def __init__(self, world: World, grid: OccupancyGrid) -> None:
        self.world, self.grid = world, grid
        p = start_pose(world)
        self.pose = Pose(p.x, p.y, _snap(p.yaw))
        self.rooms = [self._room()]

    def _room(self) -> str:
        r = self.world.room_at(self.pose.x, self.pose.y)
        return r.id if r else ""

    def _heading(self) -> tuple[float, float]:
        return math.cos(self.pose.yaw), math.sin(self.pose.yaw)

    def _at(self, d: float) -> tuple[float, float]:
        hx, hy = self._heading()
        return self.pose.x + hx * d, self.pose.y + hy * d

    def advance(self, d: float) -> None:
        """Move ``d`` metres ahead; raises when the footprint would hit something."""
        n = max(1, int(math.ceil(d / SAMPLE_M)))
        for k in range(1, n + 1):
            x, y = self._at(d * k / n)
            if not self.grid.free(x, y):
                raise _Blocked(
                    f"collision at ({x:.2f}, {y:.2f}) moving from "
                    f"({self.pose.x:.2f}, {self.pose.y:.2f})"
                )
        x, y = self._at(d)
        self.pose = Pose(x, y, self.pose.yaw)
        room = self._room()
        if room and room != self.rooms[-1]:
            self.rooms.append(room)

    def free_run(self, grid: OccupancyGrid | None = None) -> float:
        """How far ahead the robot can go before it would be blocked."""
        grid = grid or self.grid
        d = 0.0
        while d < 20.0:
            x, y = self._at(d + SAMPLE_M)
            if not grid.free(x, y):
                return d
            d += SAMPLE_M
        return d

    def door_ahead(self, side: str) -> float | None:
        """Distance ahead to the centre line of a door on ``side`` (None if none ahead)."""
        hx, hy = self._heading()
        best = None
        for door in self.world.doors:
            dx, dy = door.center[0] - self.pose.x, door.center[1] - self.pose.y
            along = dx * hx + dy * hy
            lateral = dx * -hy + dy * hx  # > 0: on the left
            if along < -0.05 or (lateral > 0) != (side == "left") or abs(lateral) < 0.3:
                continue
            if best is None or along < best:
                best = max(along, 0.0)
        return best

    def door_in_front(self) -> bool:
        hx, hy = self._heading()
        for door in self.world.doors:
            dx, dy = door.center[0] - self.pose.x, door.center[1] - self.pose.y
            along, lateral = dx * hx + dy * hy, dx * -hy + dy * hx
            if 0.0 < along <= 1.5 and abs(lateral) <= door.width_m / 2 - 0.2:
                return True
        return False

    def in_hallway(self) -> bool:
        return self._room() == self.rooms[0]


class _Blocked(Exception):
    pass


def _snap(yaw: float) -> float:
    """Turns are 90 deg in an axis-aligned home: keep headings exact multiples of 90 deg."""
    return wrap_angle(round(yaw / (math.pi / 2)) * (math.pi / 2))


def walk(steps: list[Step], world: World, grid: OccupancyGrid | None = None) -> Walk:
    """Walk the moves from the start pose.

    ``forward``: in the start room, when the next move turns to a side with a door ahead,
    up to that door's centre line; otherwise until blocked ahead (at least
    ``MIN_ADVANCE_M``; by a wall when ``to_wall``), or exactly ``distance_m``.
    ``halfway``: to the middle of the current
    room along the heading. ``turn``: 90 deg; in the start room, a turn followed by
    ``enter`` first walks up to the door on that side ("take a right through the door").
    ``enter``: a door must be right ahead; the robot passes it and stops
    ``ENTRY_DEPTH_M`` past its wall. Any collision of the inflated footprint fails the walk.
    """
    grid = grid or world_grid(world)
    walls: OccupancyGrid | None = None  # the structure alone, built when a move needs it
    w = _Walker(world, grid)
    poses: list[Pose] = []
    try:
        for i, s in enumerate(steps):
            nxt = steps[i + 1] if i + 1 < len(steps) else None
            if s.kind == "forward":
                if s.distance_m is not None:
                    w.advance(s.distance_m)
                else:
                    d = None
                    if w.in_hallway() and nxt is not None and nxt.kind == "turn":
                        d = w.door_ahead(nxt.side)
                    if d is None:
                        d = w.free_run()
                        if s.to_wall and walls is None:
                            walls = world_grid(world, furniture=False)
                        if s.to_wall and abs(w.free_run(walls) - d) > 0.1:
                            raise _Blocked(
                                f"step {i + 1}: furniture, not a wall, stops the robot at {d:.2f} m"
                            )
                    if d < MIN_ADVANCE_M:
                        raise _Blocked(
                            f"step {i + 1} ({s.kind}): blocked at once at "
                            f"({w.pose.x:.2f}, {w.pose.y:.2f})"
                        )
                    w.advance(d)
            elif s.kind == "halfway":
                room = world.room_at(w.pose.x, w.pose.y)
                assert room is not None
                cx, cy = room.bounds.center
                hx, hy = w._heading()
                d = (cx - w.pose.x) * hx + (cy - w.pose.y) * hy
                if d < MIN_ADVANCE_M:
                    raise _Blocked(f"step {i + 1}: the room's middle is not ahead")
                w.advance(d)
            elif s.kind == "turn":
                if w.in_hallway() and nxt is not None and nxt.kind == "enter":
                    d = w.door_ahead(s.side)
                    if d is None:
                        raise _Blocked(f"step {i + 1}: no door on the {s.side} ahead")
                    if d > 0.01:
                        w.advance(d)
                turn = math.pi / 2 if s.side == "left" else -math.pi / 2
                w.pose = Pose(w.pose.x, w.pose.y, _snap(w.pose.yaw + turn))
            elif s.kind == "enter":
                if not w.door_in_front():
                    raise _Blocked(
                        f"step {i + 1}: no door right ahead at ({w.pose.x:.2f}, {w.pose.y:.2f})"
                    )
                hx, hy = w._heading()
                door = min(world.doors, key=lambda d: math.dist(d.center, (w.pose.x, w.pose.y)))
                to_wall = (door.wall_x_m - w.pose.x) / hx if abs(hx) > 0.5 else 0.0
                w.advance(to_wall + ENTRY_DEPTH_M)
            else:
                raise ValueError(f"unknown step {s.kind!r}")
            poses.append(w.pose)
    except _Blocked as exc:
        return Walk(False, str(exc), poses, w.rooms)
    return Walk(True, "ok", poses, w.rooms)


def goal_in_view(pose: Pose, furniture: Furniture) -> bool:
    """The furniture within ``GOAL_RANGE_M`` and ``GOAL_CONE_DEG`` of the heading."""
    return (
        math.dist((pose.x, pose.y), furniture.center_m) <= GOAL_RANGE_M
        and abs(relative_bearing_deg(pose, *furniture.center_m)) <= GOAL_CONE_DEG
    )
