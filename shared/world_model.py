"""The world model: robot, rooms, doors, walls, furniture, scenarios (import it from
:mod:`shared.world`, which also holds the loader)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

from shared.errors import UnknownDoor, UnknownFurniture, UnknownKind, UnknownRoom, UnknownScenario
from shared.furniture_kinds import FurnitureKind
from shared.geometry import Box, Point, point_in_polygon
from shared.schema import Pose

FORMAT = "fetch-world/1"
# where a robot stands after walking into a room: this far past the door's wall, facing in
ENTRY_DEPTH_M = 0.9
# a pose this near an entry pose is one a robot reached by walking in (planners stop within
# a quarter metre of it)
ENTRY_NEAR_M = 0.5
DEFAULT_WORLD = Path(__file__).resolve().parent.parent / "scenarios" / "two_room_home.yaml"
# how far off a door's wall a point is tested to tell which room lies on which side
SIDE_PROBE_M = 0.05


@dataclass(frozen=True, kw_only=True)
class SensorSpec:
    model: str
    height_m: float
    horizontal_fov_deg: float
    vertical_fov_deg: float
    min_range_m: float
    max_range_m: float
    furniture_recognition_range_m: float
    small_object_recognition_range_m: float


@dataclass(frozen=True, kw_only=True)
class RobotSpec:
    model: str
    radius_m: float
    start_x_m: float
    start_y_m: float
    start_yaw_rad: float
    max_linear_speed_mps: float
    max_angular_speed_radps: float
    sensor: SensorSpec


@dataclass(frozen=True, kw_only=True)
class Room:
    id: str
    names: tuple[str, ...]
    polygon_m: tuple[Point, ...]

    def contains(self, x: float, y: float) -> bool:
        return point_in_polygon(x, y, list(self.polygon_m))

    @property
    def bounds(self) -> Box:
        xs = [p[0] for p in self.polygon_m]
        ys = [p[1] for p in self.polygon_m]
        return Box(min(xs), min(ys), max(xs), max(ys))


@dataclass(frozen=True, kw_only=True)
class Door:
    """A gap in a wall joining the two spaces ``between``.

    ``axis`` "x": the wall runs north-south at x = ``wall_m`` and the gap spans y in
    ``span_m``; ``axis`` "y": the wall runs east-west at y = ``wall_m``, the gap spans x.
    """

    id: str
    between: tuple[str, str]
    axis: str  # "x" or "y"
    wall_m: float
    span_m: tuple[float, float]  # (lo, hi) along the wall

    def _point(self, along: float) -> Point:
        return (self.wall_m, along) if self.axis == "x" else (along, self.wall_m)

    @property
    def a(self) -> Point:
        return self._point(self.span_m[0])

    @property
    def b(self) -> Point:
        return self._point(self.span_m[1])

    @property
    def center(self) -> Point:
        return self._point((self.span_m[0] + self.span_m[1]) / 2)

    @property
    def width_m(self) -> float:
        return self.span_m[1] - self.span_m[0]

    def other(self, room_id: str) -> str:
        """The room on the other side of the door from ``room_id``."""
        if room_id not in self.between:
            raise UnknownRoom(room_id, self.between)
        return self.between[1] if room_id == self.between[0] else self.between[0]

    # the legacy form (a gap in a north-south wall); kept for code written against it
    def _legacy(self, name: str) -> None:
        if self.axis != "x":
            raise AttributeError(
                f"door {self.id!r} is in an east-west wall: it has no {name} (use wall_m, span_m)"
            )

    @property
    def wall_x_m(self) -> float:
        self._legacy("wall_x_m")
        return self.wall_m

    @property
    def y_from_m(self) -> float:
        self._legacy("y_from_m")
        return self.span_m[0]

    @property
    def y_to_m(self) -> float:
        self._legacy("y_to_m")
        return self.span_m[1]


@dataclass(frozen=True, kw_only=True)
class Furniture:
    id: str
    room: str
    category: str  # its kind (an entry of the kinds file or of the world file's kinds)
    names: tuple[str, ...]
    center_m: Point
    size_m: Point  # [extent along x, extent along y]
    front_yaw_rad: float
    height_m: float
    table_like: bool
    has_top: bool = False  # its top can hold a small object
    # whose left and right its sides are: "own" (its front's), "facing" (of someone facing
    # its front: a bed's left side as seen from its foot); from its kind
    sides: str = "own"

    @property
    def box(self) -> Box:
        return Box.from_center(*self.center_m, *self.size_m)


@dataclass(frozen=True, kw_only=True)
class Placement:
    """A small object on a furniture top at ``center + offset_m``."""

    object: str
    on: str
    offset_m: Point
    object_height_m: float
    names: tuple[str, ...] = ()


@dataclass(frozen=True, kw_only=True)
class Scenario:
    id: str
    target: Placement


@dataclass(frozen=True, kw_only=True)
class World:
    name: str
    robot: RobotSpec
    rooms: tuple[Room, ...]
    doors: tuple[Door, ...]
    walls: tuple[tuple[Point, Point], ...]
    furniture: tuple[Furniture, ...]
    scenarios: tuple[Scenario, ...]
    distractors: tuple[Placement, ...]
    kinds: tuple[FurnitureKind, ...] = ()

    # --- rooms ----------------------------------------------------------------------------
    def room(self, room_id: str) -> Room:
        for r in self.rooms:
            if r.id == room_id:
                return r
        raise UnknownRoom(room_id, [r.id for r in self.rooms])

    def room_at(self, x: float, y: float) -> Room | None:
        for room in self.rooms:
            if room.contains(x, y):
                return room
        return None

    def start_room(self) -> Room:
        """The room the robot starts in (a loaded world always has one)."""
        r = self.robot
        room = self.room_at(r.start_x_m, r.start_y_m)
        if room is None:
            raise UnknownRoom(f"room at the start ({r.start_x_m}, {r.start_y_m})", ())
        return room

    # --- doors ----------------------------------------------------------------------------
    def door(self, door_id: str) -> Door:
        for d in self.doors:
            if d.id == door_id:
                return d
        raise UnknownDoor(door_id, [d.id for d in self.doors])

    def doors_of(self, room_id: str) -> tuple[Door, ...]:
        """Every door of ``room_id``, in file order (empty for a room without one)."""
        self.room(room_id)
        return tuple(d for d in self.doors if room_id in d.between)

    def door_of(self, room_id: str) -> Door:
        """The door leading into ``room_id`` (the first one, for a room with several)."""
        doors = self.doors_of(room_id)
        if not doors:
            raise UnknownDoor(f"door of {room_id}", [d.id for d in self.doors])
        return doors[0]

    def door_between(self, a: str, b: str) -> Door | None:
        """The first door joining rooms ``a`` and ``b``, or None when they share none."""
        self.room(a), self.room(b)
        for d in self.doors:
            if set(d.between) == {a, b}:
                return d
        return None

    def inward_yaw(self, door: Door, room_id: str) -> float:
        """The heading that crosses ``door`` into ``room_id`` (east 0, north pi/2)."""
        room = self.room(room_id)
        if room_id not in door.between:
            raise UnknownDoor(door.id, [d.id for d in self.doors_of(room_id)])
        cx, cy = door.center
        if door.axis == "x":
            return 0.0 if room.contains(door.wall_m + SIDE_PROBE_M, cy) else math.pi
        return math.pi / 2 if room.contains(cx, door.wall_m + SIDE_PROBE_M) else -math.pi / 2

    def entry_pose(self, room_id: str, door_id: str | None = None) -> Pose:
        """Where a robot stands after walking into ``room_id`` through ``door_id`` (default:
        the room's first door): ``ENTRY_DEPTH_M`` past the door's wall, at the door's
        middle, facing into the room."""
        if door_id is None:
            door = self.door_of(room_id)
        else:
            door = self.door(door_id)
            if room_id not in door.between:
                raise UnknownDoor(door_id, [d.id for d in self.doors_of(room_id)])
        yaw = self.inward_yaw(door, room_id)
        cx, cy = door.center
        return Pose(
            x_m=cx + ENTRY_DEPTH_M * round(math.cos(yaw)),
            y_m=cy + ENTRY_DEPTH_M * round(math.sin(yaw)),
            yaw_rad=yaw,
        )

    def doorway_view(self, room_id: str, pose: Pose) -> Pose:
        """The viewpoint that a room's own regions are said from: "the far corner", "the
        back wall", "on the left as you come in". It is ``pose`` after walking in, when
        ``pose`` stands at one of the room's entry poses (within ``ENTRY_NEAR_M``). A robot
        that started inside stands anywhere, facing anywhere; the viewpoint is then the
        entry pose of the room's door nearest to it. A room without a door keeps ``pose``."""
        entries = [self.entry_pose(room_id, d.id) for d in self.doors_of(room_id)]
        if not entries:
            return pose
        nearest = min(entries, key=lambda e: math.hypot(e.x_m - pose.x_m, e.y_m - pose.y_m))
        if math.hypot(nearest.x_m - pose.x_m, nearest.y_m - pose.y_m) <= ENTRY_NEAR_M:
            return pose
        return nearest

    # --- furniture, kinds, scenarios ---------------------------------------------------------
    def furniture_by_id(self, fid: str) -> Furniture:
        for f in self.furniture:
            if f.id == fid:
                return f
        raise UnknownFurniture(fid, [f.id for f in self.furniture])

    def kind(self, category: str) -> FurnitureKind:
        """The kind ``category`` as this world knows it (the kinds file plus its own)."""
        for k in self.kinds:
            if k.name == category:
                return k
        raise UnknownKind(category, [k.name for k in self.kinds])

    def scenario(self, sid: str) -> Scenario:
        for s in self.scenarios:
            if s.id == sid:
                return s
        raise UnknownScenario(sid, [s.id for s in self.scenarios])

    def object_position(self, placement: Placement) -> tuple[float, float, float]:
        """(x, y, z of the object's top) of a placed object, metres."""
        f = self.furniture_by_id(placement.on)
        return (
            f.center_m[0] + placement.offset_m[0],
            f.center_m[1] + placement.offset_m[1],
            f.height_m + placement.object_height_m,
        )

    def objects_in(self, scenario_id: str) -> list[Placement]:
        """The target object of the scenario first, then the distractors."""
        return [self.scenario(scenario_id).target, *self.distractors]
