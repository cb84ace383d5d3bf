"""The world model: rooms, doors, walls, furniture, scenarios, and its YAML loader.

``load_world(path)`` reads a ``fetch-world/1`` file (see ``scenarios/two_room_home.yaml``)
and rejects a broken one with :class:`WorldFileError`, which names the file, the entry and
the field.
"""

from __future__ import annotations

import math
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from shared.errors import (
    UnknownDoor,
    UnknownFurniture,
    UnknownRoom,
    UnknownScenario,
    WorldFileError,
)
from shared.geometry import Box, Point, point_in_polygon
from shared.schema import Pose

FORMAT = "fetch-world/1"
# where a robot stands after walking into a room: this far past the door's wall, facing in
ENTRY_DEPTH_M = 0.9
DEFAULT_WORLD = Path(__file__).resolve().parent.parent / "scenarios" / "two_room_home.yaml"


@dataclass(frozen=True)
class SensorSpec:
    model: str
    height_m: float
    horizontal_fov_deg: float
    vertical_fov_deg: float
    min_range_m: float
    max_range_m: float
    furniture_recognition_range_m: float
    small_object_recognition_range_m: float


@dataclass(frozen=True)
class RobotSpec:
    model: str
    radius_m: float
    start_x_m: float
    start_y_m: float
    start_yaw_rad: float
    max_linear_speed_mps: float
    max_angular_speed_radps: float
    sensor: SensorSpec


@dataclass(frozen=True)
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


@dataclass(frozen=True)
class Door:
    """A gap in a north-south wall at ``wall_x_m`` between ``y_from_m`` and ``y_to_m``."""

    id: str
    between: tuple[str, str]
    wall_x_m: float
    y_from_m: float
    y_to_m: float

    @property
    def center(self) -> Point:
        return (self.wall_x_m, (self.y_from_m + self.y_to_m) / 2)

    @property
    def width_m(self) -> float:
        return self.y_to_m - self.y_from_m


@dataclass(frozen=True)
class Furniture:
    id: str
    room: str
    category: str
    names: tuple[str, ...]
    center_m: Point
    size_m: Point
    front_yaw_rad: float
    height_m: float
    table_like: bool

    @property
    def box(self) -> Box:
        return Box.from_center(*self.center_m, *self.size_m)


@dataclass(frozen=True)
class Placement:
    """A small object on a furniture top at ``center + offset_m``."""

    object: str
    on: str
    offset_m: Point
    object_height_m: float
    names: tuple[str, ...] = ()


@dataclass(frozen=True)
class Scenario:
    id: str
    target: Placement


@dataclass(frozen=True)
class World:
    name: str
    robot: RobotSpec
    rooms: tuple[Room, ...]
    doors: tuple[Door, ...]
    walls: tuple[tuple[Point, Point], ...]
    furniture: tuple[Furniture, ...]
    scenarios: tuple[Scenario, ...]
    distractors: tuple[Placement, ...]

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

    def furniture_by_id(self, fid: str) -> Furniture:
        for f in self.furniture:
            if f.id == fid:
                return f
        raise UnknownFurniture(fid, [f.id for f in self.furniture])

    def scenario(self, sid: str) -> Scenario:
        for s in self.scenarios:
            if s.id == sid:
                return s
        raise UnknownScenario(sid, [s.id for s in self.scenarios])

    def door_of(self, room_id: str) -> Door:
        """The door leading into ``room_id`` (the first one, for a room with several)."""
        self.room(room_id)
        for d in self.doors:
            if room_id in d.between:
                return d
        raise UnknownDoor(f"door of {room_id}", [d.id for d in self.doors])

    def entry_pose(self, room_id: str) -> Pose:
        """Where a robot stands after walking into ``room_id``: ``ENTRY_DEPTH_M`` past its
        door's wall, at the door's middle, facing into the room."""
        door = self.door_of(room_id)
        rb = self.room(room_id).bounds
        inward = 1.0 if (rb.xmin + rb.xmax) / 2 > door.wall_x_m else -1.0
        return Pose(
            x_m=door.wall_x_m + inward * ENTRY_DEPTH_M,
            y_m=door.center[1],
            yaw_rad=0.0 if inward > 0 else math.pi,
        )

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


# --- loading ----------------------------------------------------------------------------


class _Reader:
    """Typed field access that names the file, the entry and the field on failure."""

    def __init__(self, file: Path, entry: str, data: Any) -> None:
        self.file, self.entry = file, entry
        if not isinstance(data, dict):
            self.fail("", f"expected a mapping, got {type(data).__name__}")
        self.data = data

    def fail(self, field: str, reason: str):
        raise WorldFileError(self.file, self.entry, field, reason)

    def get(self, field: str, default: Any = ...) -> Any:
        if field not in self.data:
            if default is ...:
                self.fail(field, "missing")
            return default
        return self.data[field]

    def str(self, field: str) -> str:
        v = self.get(field)
        if not isinstance(v, str) or not v:
            self.fail(field, f"expected a non-empty string, got {v!r}")
        return v

    def num(self, field: str, positive: bool = False) -> float:
        v = self.get(field)
        if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v):
            self.fail(field, f"expected a number, got {v!r}")
        if positive and v <= 0:
            self.fail(field, f"expected a positive number, got {v!r}")
        return float(v)

    def bool(self, field: str) -> bool:
        v = self.get(field)
        if not isinstance(v, bool):
            self.fail(field, f"expected true or false, got {v!r}")
        return v

    def names(self, field: str) -> tuple[str, ...]:
        v = self.get(field)
        if not isinstance(v, list) or not v or not all(isinstance(s, str) and s for s in v):
            self.fail(field, f"expected a non-empty list of strings, got {v!r}")
        return tuple(v)

    def point(self, field: str, value: Any = ...) -> Point:
        v = self.get(field) if value is ... else value
        if (
            not isinstance(v, list)
            or len(v) != 2
            or not all(isinstance(c, int | float) and not isinstance(c, bool) for c in v)
        ):
            self.fail(field, f"expected [x, y], got {v!r}")
        return (float(v[0]), float(v[1]))

    def sub(self, field: str) -> _Reader:
        return _Reader(self.file, f"{self.entry}.{field}", self.get(field))

    def items(self, field: str) -> list[tuple[str, Any]]:
        v = self.get(field)
        if not isinstance(v, list):
            self.fail(field, f"expected a list, got {type(v).__name__}")
        return [(f"{field}[{i}]", item) for i, item in enumerate(v)]


def _placement(r: _Reader, furniture_ids: set[str], names: bool) -> Placement:
    on = r.str("on")
    if on not in furniture_ids:
        r.fail("on", f"unknown furniture {on!r}")
    h = r.num("object_height_m", positive=True)
    return Placement(
        object=r.str("object"),
        on=on,
        offset_m=r.point("offset_m"),
        object_height_m=h,
        names=r.names("names") if names else (),
    )


def load_world(path: str | Path = DEFAULT_WORLD) -> World:
    path = Path(path)
    try:
        raw = yaml.safe_load(path.read_text(encoding="utf-8"))
    except OSError as exc:
        raise WorldFileError(path, "(file)", "", f"cannot read: {exc}") from None
    except yaml.YAMLError as exc:
        raise WorldFileError(path, "(file)", "", f"not valid YAML: {exc}") from None
    top = _Reader(path, "(top)", raw)
    if top.get("format") != FORMAT:
        top.fail("format", f"expected {FORMAT!r}, got {top.get('format', None)!r}")

    rb = top.sub("robot")
    start, sn = rb.sub("start"), rb.sub("sensor")
    sensor = SensorSpec(
        model=sn.str("model"),
        height_m=sn.num("height_m", True),
        horizontal_fov_deg=sn.num("horizontal_fov_deg", True),
        vertical_fov_deg=sn.num("vertical_fov_deg", True),
        min_range_m=sn.num("min_range_m"),
        max_range_m=sn.num("max_range_m", True),
        furniture_recognition_range_m=sn.num("furniture_recognition_range_m", True),
        small_object_recognition_range_m=sn.num("small_object_recognition_range_m", True),
    )
    robot = RobotSpec(
        model=rb.str("model"),
        radius_m=rb.num("radius_m", True),
        start_x_m=start.num("x_m"),
        start_y_m=start.num("y_m"),
        start_yaw_rad=start.num("yaw_rad"),
        max_linear_speed_mps=rb.num("max_linear_speed_mps", True),
        max_angular_speed_radps=rb.num("max_angular_speed_radps", True),
        sensor=sensor,
    )

    rooms = []
    for entry, item in top.items("rooms"):
        r = _Reader(path, entry, item)
        poly = r.get("polygon_m")
        if not isinstance(poly, list) or len(poly) < 3:
            r.fail("polygon_m", "expected a list of at least 3 [x, y] points")
        rooms.append(
            Room(
                id=r.str("id"),
                names=r.names("names"),
                polygon_m=tuple(r.point("polygon_m", p) for p in poly),
            )
        )
    room_ids = {r.id for r in rooms}
    _unique(path, "rooms", [r.id for r in rooms])

    doors = []
    for entry, item in top.items("doors"):
        r = _Reader(path, entry, item)
        between = r.names("between")
        if len(between) != 2 or not set(between) <= room_ids:
            r.fail("between", f"expected two known room ids, got {list(between)!r}")
        y0, y1 = r.num("y_from_m"), r.num("y_to_m")
        if y1 <= y0:
            r.fail("y_to_m", f"must exceed y_from_m ({y0})")
        doors.append(
            Door(
                id=r.str("id"),
                between=(between[0], between[1]),
                wall_x_m=r.num("wall_x_m"),
                y_from_m=y0,
                y_to_m=y1,
            )
        )

    walls = []
    for entry, item in top.items("walls"):
        if not isinstance(item, list) or len(item) != 2:
            raise WorldFileError(path, entry, "", f"expected [[x0, y0], [x1, y1]], got {item!r}")
        r = _Reader(path, entry, {"from": item[0], "to": item[1]})
        walls.append((r.point("from"), r.point("to")))

    furniture = []
    for entry, item in top.items("furniture"):
        r = _Reader(path, entry, item)
        room = r.str("room")
        if room not in room_ids:
            r.fail("room", f"unknown room {room!r}")
        size = r.point("size_m")
        if min(size) <= 0:
            r.fail("size_m", f"extents must be positive, got {list(size)}")
        furniture.append(
            Furniture(
                id=r.str("id"),
                room=room,
                category=r.str("category"),
                names=r.names("names"),
                center_m=r.point("center_m"),
                size_m=size,
                front_yaw_rad=r.num("front_yaw_rad"),
                height_m=r.num("height_m", True),
                table_like=r.bool("table_like"),
            )
        )
    _unique(path, "furniture", [f.id for f in furniture])
    fids = {f.id for f in furniture}

    scenarios = []
    for entry, item in top.items("scenarios"):
        r = _Reader(path, entry, item)
        scenarios.append(Scenario(id=r.str("id"), target=_placement(r, fids, names=True)))
    _unique(path, "scenarios", [s.id for s in scenarios])
    distractors = (
        [_placement(_Reader(path, e, it), fids, names=False) for e, it in top.items("distractors")]
        if "distractors" in raw
        else []
    )

    return World(
        name=top.str("name"),
        robot=robot,
        rooms=tuple(rooms),
        doors=tuple(doors),
        walls=tuple(walls),
        furniture=tuple(furniture),
        scenarios=tuple(scenarios),
        distractors=tuple(distractors),
    )


def load_world_or_exit(path: str | Path = DEFAULT_WORLD) -> World:
    """For command-line entries: the world, or the loader's error on stderr and exit 2."""
    try:
        return load_world(path)
    except WorldFileError as exc:
        print(f"error: {exc}", file=sys.stderr)
        raise SystemExit(2) from None


def _unique(path: Path, section: str, ids: list[str]) -> None:
    seen = set()
    for i, x in enumerate(ids):
        if x in seen:
            raise WorldFileError(path, f"{section}[{i}]", "id", f"duplicate id {x!r}")
        seen.add(x)
