"""The generator's data file (``data/home_parts.yaml``) read into typed records.

Each furniture entry's height, ``has_top`` and ``table_like`` come from its kind in the
kinds file (``shared/data/furniture_kinds.yaml``). A broken file, or a furniture entry
naming no kind of the kinds file, raises :class:`shared.errors.WorldFileError` naming the
entry and the field.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache
from pathlib import Path
from typing import Any

import yaml

from shared.errors import WorldFileError
from shared.furniture_kinds import read_kinds

PARTS_FILE = Path(__file__).resolve().parent / "data" / "home_parts.yaml"
FORMAT = "fetch-home-parts/1"


@dataclass(frozen=True, kw_only=True)
class RoomType:
    kind: str
    name_sets: tuple[tuple[str, ...], ...]
    side_m: tuple[float, float]


@dataclass(frozen=True, kw_only=True)
class FurnitureSpec:
    kind: str
    names: tuple[str, ...]
    width_m: tuple[float, float]
    depth_m: tuple[float, float]
    height_m: float
    has_top: bool
    table_like: bool


@dataclass(frozen=True, kw_only=True)
class ObjectSpec:
    name: str
    names: tuple[str, ...]
    height_m: float


@dataclass(frozen=True, kw_only=True)
class Parts:
    robot: dict[str, Any]
    rooms: dict[str, RoomType]
    furniture: dict[str, FurnitureSpec]
    targets: tuple[ObjectSpec, ...]
    distractors: tuple[ObjectSpec, ...]

    def room(self, kind: str) -> RoomType:
        return self.rooms[kind]

    def item(self, kind: str) -> FurnitureSpec:
        return self.furniture[kind]


def _fail(file: Path, entry: str, field: str, reason: str) -> None:
    raise WorldFileError(file, entry, field, reason)


def _range(file: Path, entry: str, field: str, v: Any) -> tuple[float, float]:
    ok = isinstance(v, list) and len(v) == 2 and all(isinstance(x, int | float) for x in v)
    if not ok or not 0 < v[0] <= v[1]:
        _fail(file, entry, field, f"expected [min, max] with 0 < min <= max, got {v!r}")
    return (float(v[0]), float(v[1]))


def _names(file: Path, entry: str, field: str, v: Any) -> tuple[str, ...]:
    if not isinstance(v, list) or not v or not all(isinstance(s, str) and s for s in v):
        _fail(file, entry, field, f"expected a non-empty list of strings, got {v!r}")
    return tuple(v)


def _mapping(file: Path, entry: str, v: Any) -> dict:
    if not isinstance(v, dict) or not v:
        _fail(file, entry, "", f"expected a non-empty mapping, got {v!r}")
    return v


def _number(file: Path, entry: str, field: str, v: Any) -> float:
    if isinstance(v, bool) or not isinstance(v, int | float) or v <= 0:
        _fail(file, entry, field, f"expected a positive number, got {v!r}")
    return float(v)


def _objects(file: Path, raw: dict, section: str, named: bool) -> tuple[ObjectSpec, ...]:
    out = []
    for name, spec in _mapping(file, section, raw.get(section)).items():
        entry = f"{section}.{name}"
        spec = _mapping(file, entry, spec)
        names = _names(file, entry, "names", spec.get("names")) if named else (str(name),)
        out.append(
            ObjectSpec(
                name=str(name),
                names=names,
                height_m=_number(file, entry, "height_m", spec.get("height_m")),
            )
        )
    return tuple(out)


@cache
def load_parts(path: Path = PARTS_FILE) -> Parts:
    """The parts file, checked field by field."""
    file = path
    try:
        raw = yaml.safe_load(path.read_text(encoding="utf-8"))
    except (OSError, yaml.YAMLError) as exc:
        raise WorldFileError(path, "(file)", "", f"cannot read: {exc}") from None
    raw = _mapping(file, "(top)", raw)
    if raw.get("format") != FORMAT:
        _fail(file, "(top)", "format", f"expected {FORMAT!r}, got {raw.get('format')!r}")
    rooms = {}
    for kind, spec in _mapping(file, "rooms", raw.get("rooms")).items():
        entry = f"rooms.{kind}"
        spec = _mapping(file, entry, spec)
        sets = spec.get("names")
        if not isinstance(sets, list) or not sets:
            _fail(file, entry, "names", "expected a list of name lists")
        rooms[kind] = RoomType(
            kind=kind,
            name_sets=tuple(_names(file, entry, "names", s) for s in sets),
            side_m=_range(file, entry, "side_m", spec.get("side_m")),
        )
    furniture = {}
    kinds = read_kinds()
    for kind, spec in _mapping(file, "furniture", raw.get("furniture")).items():
        entry = f"furniture.{kind}"
        spec = _mapping(file, entry, spec)
        known = kinds.get(kind)
        if known is None:
            _fail(
                file, entry, "", f"not a kind of the kinds file (known: {', '.join(sorted(kinds))})"
            )
        furniture[kind] = FurnitureSpec(
            kind=kind,
            names=_names(file, entry, "names", spec.get("names")),
            width_m=_range(file, entry, "width_m", spec.get("width_m")),
            depth_m=_range(file, entry, "depth_m", spec.get("depth_m")),
            height_m=known.height_m,
            has_top=known.has_top,
            table_like=known.table_like,
        )
    robot = _mapping(file, "robot", raw.get("robot"))
    for field in ("model", "max_linear_speed_mps", "max_angular_speed_radps", "sensor"):
        if field not in robot:
            _fail(file, "robot", field, "missing")
    _number(file, "robot", "radius_m", robot.get("radius_m"))
    _mapping(file, "robot.sensor", robot["sensor"])
    return Parts(
        robot=robot,
        rooms=rooms,
        furniture=furniture,
        targets=_objects(file, raw, "targets", named=True),
        distractors=_objects(file, raw, "distractors", named=False),
    )
