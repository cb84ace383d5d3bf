"""Furniture kinds as data: what a table, a counter, a fridge is like.

The kinds file (``shared/data/furniture_kinds.yaml``) holds one entry per kind; a world
file's own ``kinds:`` section adds kinds or overrides fields of the file's (see
:func:`merge_kinds`). A furniture entry of a world file names its kind in ``category`` and
takes every property it leaves out from its kind.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from functools import lru_cache
from pathlib import Path
from typing import Any

from shared.data_file import read_yaml
from shared.errors import WorldFileError
from shared.geometry import Point

KINDS_FILE = Path(__file__).resolve().parent / "data" / "furniture_kinds.yaml"
KINDS_FORMAT = "fetch-furniture-kinds/1"
FIELDS = ("has_top", "table_like", "height_m", "size_m", "front", "against_wall", "sides")
SIDES = ("own", "facing")  # whose left and right a kind's sides are (see the kinds file)
# what every kind of the kinds file states ("sides" may be left out: "own")
STATED = tuple(f for f in FIELDS if f != "sides")
# what a kind new to a world file must state (the rest has neutral defaults)
REQUIRED_NEW = ("has_top", "table_like", "height_m")


@dataclass(frozen=True, kw_only=True)
class FurnitureKind:
    """One kind of furniture; see the kinds file's header for each field."""

    name: str
    has_top: bool
    table_like: bool
    height_m: float
    size_m: Point | None = None  # [along its width, along its depth]
    front: str = ""
    against_wall: bool = False
    sides: str = "own"


def _fields(file: Path | str, entry: str, data: Any, required: tuple[str, ...]) -> dict:
    """The checked fields of one kind entry (only those present)."""

    def fail(field: str, reason: str):
        raise WorldFileError(file, entry, field, reason)

    if not isinstance(data, dict):
        fail("", f"expected a mapping, got {type(data).__name__}")
    for key in data:
        if key not in FIELDS:
            fail(str(key), f"unknown field (known: {', '.join(FIELDS)})")
    for key in required:
        if key not in data:
            fail(key, "missing")
    out: dict[str, Any] = {}
    for key in ("has_top", "table_like", "against_wall"):
        if key in data:
            if not isinstance(data[key], bool):
                fail(key, f"expected true or false, got {data[key]!r}")
            out[key] = data[key]
    if "height_m" in data:
        h = data["height_m"]
        if (
            isinstance(h, bool)
            or not isinstance(h, int | float)
            or not (math.isfinite(h) and h > 0)
        ):
            fail("height_m", f"expected a positive number, got {h!r}")
        out["height_m"] = float(h)
    if "size_m" in data:
        s = data["size_m"]
        if (
            not isinstance(s, list)
            or len(s) != 2
            or not all(isinstance(c, int | float) and not isinstance(c, bool) and c > 0 for c in s)
        ):
            fail("size_m", f"expected [width, depth] of positive numbers, got {s!r}")
        out["size_m"] = (float(s[0]), float(s[1]))
    if "sides" in data:
        if data["sides"] not in SIDES:
            fail("sides", f"expected one of {', '.join(SIDES)}, got {data['sides']!r}")
        out["sides"] = data["sides"]
    if "front" in data:
        if not isinstance(data["front"], str):
            fail("front", f"expected text, got {data['front']!r}")
        out["front"] = data["front"]
    return out


def read_kinds(path: Path | str = KINDS_FILE) -> dict[str, FurnitureKind]:
    """The kinds of a kinds file, by name; a broken file raises :class:`WorldFileError`."""
    return dict(_read_kinds(str(Path(path).resolve())))


@lru_cache(maxsize=8)
def _read_kinds(file: str) -> dict[str, FurnitureKind]:
    path = Path(file)
    raw = read_yaml(path, lambda reason: WorldFileError(path, "(file)", "", reason))
    if not isinstance(raw, dict) or raw.get("format") != KINDS_FORMAT:
        got = raw.get("format") if isinstance(raw, dict) else None
        raise WorldFileError(path, "(top)", "format", f"expected {KINDS_FORMAT!r}, got {got!r}")
    kinds = raw.get("kinds")
    if not isinstance(kinds, dict) or not kinds:
        raise WorldFileError(path, "(top)", "kinds", "expected a mapping of kind names")
    return {
        str(name): FurnitureKind(name=str(name), **_fields(path, f"kinds.{name}", data, STATED))
        for name, data in kinds.items()
    }


def merge_kinds(
    base: dict[str, FurnitureKind], file: Path | str, section: Any
) -> dict[str, FurnitureKind]:
    """``base`` with a world file's ``kinds:`` section applied: an entry naming a known kind
    overrides the fields it gives; a new kind must give has_top, table_like and height_m."""
    if section is None:
        return dict(base)
    if not isinstance(section, dict):
        raise WorldFileError(file, "(top)", "kinds", "expected a mapping of kind names")
    out = dict(base)
    for name, data in section.items():
        name = str(name)
        entry = f"kinds.{name}"
        if name in out:
            out[name] = replace(out[name], **_fields(file, entry, data, ()))
        else:
            out[name] = FurnitureKind(name=name, **_fields(file, entry, data, REQUIRED_NEW))
    return out
