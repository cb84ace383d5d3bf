"""One bounds check per dataclass of the schema, generated from its fields.

``checker(cls)(msg)`` is None when every number of ``msg`` (nested dataclasses and lists
included) lies inside the bound :func:`shared.bounds.bound_of` gives its field, else
``(path, why)`` of the first that does not (``furniture[2].center_x_m``). A NaN or an
infinity is outside every bound. The function is written out for each class once (plain
comparisons, no type inspection per message): the codec runs it on every message it
decodes, so it must cost little next to the parse itself.
"""

from __future__ import annotations

import dataclasses
import functools
import types
import typing
from collections.abc import Callable
from typing import Any

from shared.bounds import Bound, bound_of

Problem = tuple[str, str] | None
Check = Callable[[Any], Problem]


def _optional(tp: Any) -> Any:
    """The type inside ``X | None``, else ``tp`` itself."""
    if typing.get_origin(tp) in (typing.Union, types.UnionType):
        real = [a for a in typing.get_args(tp) if a is not type(None)]
        if len(real) == 1:
            return real[0]
    return tp


def _why(bound: Bound, value: float) -> str:
    return bound.check(value)


@functools.cache
def checker(cls: type) -> Check:
    """The bounds check of dataclass ``cls`` (built on first use, then reused)."""
    hints = typing.get_type_hints(cls)
    env: dict[str, Any] = {"_why": _why, "_checker": checker}
    lines = ["def check(m):"]
    for k, f in enumerate(dataclasses.fields(cls)):
        tp = hints[f.name]
        inner = _optional(tp)
        optional = inner is not tp
        origin = typing.get_origin(inner)
        item = typing.get_args(inner)[0] if origin is list else None
        var = f"v{k}"
        body: list[str] = []
        if inner in (int, float):
            b = env[f"b{k}"] = bound_of(f.name, inner is int)
            body = [
                f"if not ({b.lo!r} <= {var} <= {b.hi!r}):",
                f"    return ({f.name!r}, _why(b{k}, {var}))",
            ]
        elif item in (int, float):
            b = env[f"b{k}"] = bound_of(f.name, item is int)
            body = [
                f"for i, x in enumerate({var}):",
                f"    if not ({b.lo!r} <= x <= {b.hi!r}):",
                f"        return (f'{f.name}[{{i}}]', _why(b{k}, x))",
            ]
        elif dataclasses.is_dataclass(inner):
            env[f"c{k}"] = inner
            body = [
                f"p = _checker(c{k})({var})",
                "if p is not None:",
                f"    return ({f.name!r} + '.' + p[0], p[1])",
            ]
        elif item is not None and dataclasses.is_dataclass(item):
            env[f"c{k}"] = item
            body = [
                f"ck = _checker(c{k})",
                f"for i, x in enumerate({var}):",
                "    p = ck(x)",
                "    if p is not None:",
                f"        return (f'{f.name}[{{i}}].' + p[0], p[1])",
            ]
        if not body:
            continue
        lines.append(f"    {var} = m.{f.name}")
        if optional:
            lines.append(f"    if {var} is not None:")
            lines.extend(f"        {line}" for line in body)
        else:
            lines.extend(f"    {line}" for line in body)
    lines.append("    return None")
    exec("\n".join(lines), env)  # noqa: S102 - code written above from the schema's fields
    return env["check"]
