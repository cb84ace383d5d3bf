"""Reading a ``fetch-world/1`` file into a :class:`~shared.world.World`.

``load_world(path)`` reads the file (format in ``scenarios/homes/README.md``), fills what a
furniture entry leaves out from its kind, derives the walls when the file gives none, and
runs the sanity checks of :mod:`shared.world_check`. Anything broken or insane raises
:class:`~shared.errors.WorldFileError` naming the file, the entry and the field.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from shared.data_file import read_yaml
from shared.errors import WorldFileError
from shared.furniture_kinds import FurnitureKind, merge_kinds, read_kinds
from shared.geometry import Point
from shared.world_check import check_world, derive_walls
from shared.world_model import (
    DEFAULT_WORLD,
    FORMAT,
    Door,
    Furniture,
    Placement,
    RobotSpec,
    Room,
    Scenario,
    SensorSpec,
    World,
)

# the two forms of a door: a gap in a north-south wall (x) or in an east-west wall (y)
_DOOR_FIELDS = {"x": ("wall_x_m", "y_from_m", "y_to_m"), "y": ("wall_y_m", "x_from_m", "x_to_m")}


class _Reader:
    """Typed field access that names the file, the entry and the field on failure."""

    def __init__(self, file: Path, entry: str, data: Any) -> None:
        self.file, self.entry = file, entry
        if not isinstance(data, dict):
            self.fail("", f"expected a mapping, got {type(data).__name__}")
        self.data = data

    def fail(self, field: str, reason: str):
        raise WorldFileError(self.file, self.entry, field, reason)

    def has(self, field: str) -> bool:
        return field in self.data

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

    def num(self, field: str, positive: bool = False, default: Any = ...) -> float:
        v = self.get(field, default)
        if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v):
            self.fail(field, f"expected a number, got {v!r}")
        if positive and v <= 0:
            self.fail(field, f"expected a positive number, got {v!r}")
        return float(v)

    def bool(self, field: str, default: Any = ...) -> bool:
        v = self.get(field, default)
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
            or not all(
                isinstance(c, int | float) and not isinstance(c, bool) and math.isfinite(c)
                for c in v
            )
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


def _robot(top: _Reader) -> RobotSpec:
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
    return RobotSpec(
        model=rb.str("model"),
        radius_m=rb.num("radius_m", True),
        start_x_m=start.num("x_m"),
        start_y_m=start.num("y_m"),
        start_yaw_rad=start.num("yaw_rad"),
        max_linear_speed_mps=rb.num("max_linear_speed_mps", True),
        max_angular_speed_radps=rb.num("max_angular_speed_radps", True),
        sensor=sensor,
    )


def _room(r: _Reader) -> Room:
    poly = r.get("polygon_m")
    if not isinstance(poly, list) or len(poly) < 3:
        r.fail("polygon_m", "expected a list of at least 3 [x, y] points")
    pts = tuple(r.point("polygon_m", p) for p in poly)
    area = sum(p[0] * q[1] - q[0] * p[1] for p, q in zip(pts, pts[1:] + pts[:1], strict=True))
    if abs(area) < 1e-9:
        r.fail("polygon_m", "the polygon encloses no area")
    return Room(id=r.str("id"), names=r.names("names"), polygon_m=pts)


def _door(r: _Reader, room_ids: set[str]) -> Door:
    between = r.names("between")
    if len(between) != 2 or not set(between) <= room_ids or between[0] == between[1]:
        r.fail("between", f"expected two different known room ids, got {list(between)!r}")
    forms = [axis for axis, (wall, _, _) in _DOOR_FIELDS.items() if r.has(wall)]
    if len(forms) != 1:
        r.fail(
            "wall_x_m",
            "expected either wall_x_m with y_from_m, y_to_m (a gap in a north-south wall) "
            "or wall_y_m with x_from_m, x_to_m (a gap in an east-west wall)",
        )
    axis = forms[0]
    wall, lo_f, hi_f = _DOOR_FIELDS[axis]
    other = _DOOR_FIELDS["y" if axis == "x" else "x"]
    for f in other:
        if r.has(f):
            r.fail(f, f"does not go with {wall} (the span of a door at {wall} is {lo_f}, {hi_f})")
    lo, hi = r.num(lo_f), r.num(hi_f)
    if hi <= lo:
        r.fail(hi_f, f"must exceed {lo_f} ({lo})")
    return Door(
        id=r.str("id"),
        between=(between[0], between[1]),
        axis=axis,
        wall_m=r.num(wall),
        span_m=(lo, hi),
    )


def _furniture(r: _Reader, room_ids: set[str], kinds: dict[str, FurnitureKind]) -> Furniture:
    room = r.str("room")
    if room not in room_ids:
        r.fail("room", f"unknown room {room!r}")
    category = r.str("category")
    kind = kinds.get(category)
    if kind is None:
        r.fail("category", f"unknown furniture kind {category!r} (add it to the file's kinds:)")
    size = r.point("size_m")
    if min(size) <= 0:
        r.fail("size_m", f"extents must be positive, got {list(size)}")
    return Furniture(
        id=r.str("id"),
        room=room,
        category=category,
        names=r.names("names"),
        center_m=r.point("center_m"),
        size_m=size,
        front_yaw_rad=r.num("front_yaw_rad"),
        height_m=r.num("height_m", True, default=kind.height_m),
        table_like=r.bool("table_like", default=kind.table_like),
        has_top=r.bool("has_top", default=kind.has_top),
        sides=kind.sides,
    )


def _placement(r: _Reader, furniture_ids: set[str], names: bool) -> Placement:
    on = r.str("on")
    if on not in furniture_ids:
        r.fail("on", f"unknown furniture {on!r}")
    return Placement(
        object=r.str("object"),
        on=on,
        offset_m=r.point("offset_m"),
        object_height_m=r.num("object_height_m", positive=True),
        names=r.names("names") if names else (),
    )


def _walls(path: Path, top: _Reader) -> list[tuple[Point, Point]]:
    walls = []
    for entry, item in top.items("walls"):
        if not isinstance(item, list) or len(item) != 2:
            raise WorldFileError(path, entry, "", f"expected [[x0, y0], [x1, y1]], got {item!r}")
        r = _Reader(path, entry, {"from": item[0], "to": item[1]})
        walls.append((r.point("from"), r.point("to")))
    return walls


def _unique(path: Path, section: str, ids: list[str]) -> None:
    seen = set()
    for i, x in enumerate(ids):
        if x in seen:
            raise WorldFileError(path, f"{section}[{i}]", "id", f"duplicate id {x!r}")
        seen.add(x)


def load_world(path: str | Path = DEFAULT_WORLD) -> World:
    """The world of a ``fetch-world/1`` file, checked for sanity (see the module doc)."""
    path = Path(path)
    raw = read_yaml(path, lambda reason: WorldFileError(path, "(file)", "", reason))
    top = _Reader(path, "(top)", raw)
    if top.get("format", None) != FORMAT:
        top.fail("format", f"expected {FORMAT!r}, got {top.get('format', None)!r}")
    kinds = merge_kinds(read_kinds(), path, top.get("kinds", None))
    robot = _robot(top)

    rooms = [_room(_Reader(path, e, it)) for e, it in top.items("rooms")]
    _unique(path, "rooms", [r.id for r in rooms])
    room_ids = {r.id for r in rooms}
    doors = [_door(_Reader(path, e, it), room_ids) for e, it in top.items("doors")]
    _unique(path, "doors", [d.id for d in doors])
    walls = _walls(path, top) if top.has("walls") else derive_walls(rooms, doors)

    furniture = [
        _furniture(_Reader(path, e, it), room_ids, kinds) for e, it in top.items("furniture")
    ]
    _unique(path, "furniture", [f.id for f in furniture])
    fids = {f.id for f in furniture}
    scenarios = [
        Scenario(id=(r := _Reader(path, e, it)).str("id"), target=_placement(r, fids, names=True))
        for e, it in top.items("scenarios")
    ]
    _unique(path, "scenarios", [s.id for s in scenarios])
    distractors = (
        [_placement(_Reader(path, e, it), fids, names=False) for e, it in top.items("distractors")]
        if top.has("distractors")
        else []
    )
    world = World(
        name=top.str("name"),
        robot=robot,
        rooms=tuple(rooms),
        doors=tuple(doors),
        walls=tuple(walls),
        furniture=tuple(furniture),
        scenarios=tuple(scenarios),
        distractors=tuple(distractors),
        kinds=tuple(kinds.values()),
    )
    check_world(path, world)
    return world
