"""The one msgpack codec: ``encode(msg)`` and ``decode(payload, Type, key=...)``.

``decode`` validates everything it returns: the payload must be msgpack, within the type's
``MAX_BYTES``, carry the expected ``schema`` name, and every field must be present with the
declared type (nested dataclasses and lists included) and, for a number, inside its field's
bound (finite, and within :mod:`shared.bounds`' limit for its unit). Any violation raises
:class:`DecodeError`, naming the key and the field.
"""

from __future__ import annotations

import dataclasses
import functools
import math
import types
import typing
from enum import Enum
from typing import Any, TypeVar

import msgpack

from shared import bounds
from shared.errors import DecodeError
from shared.schema import BY_SCHEMA, Instruction, Message

T = TypeVar("T", bound=Message)


def _to_plain(value: Any) -> Any:
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return {f.name: _to_plain(getattr(value, f.name)) for f in dataclasses.fields(value)}
    if isinstance(value, Enum):
        return value.value
    if isinstance(value, list | tuple):
        return [_to_plain(v) for v in value]
    return value


def to_dict(msg: Any) -> dict[str, Any]:
    """A message as plain data (the same dict that goes on the wire)."""
    out = _to_plain(msg)
    if isinstance(msg, Message):
        out["schema"] = msg.SCHEMA
    return out


def encode(msg: Message) -> bytes:
    return msgpack.packb(to_dict(msg), use_bin_type=True)


@functools.cache
def _hints(cls: type) -> dict[str, Any]:
    return typing.get_type_hints(cls)


def _convert(value: Any, tp: Any, key: str, path: str) -> Any:
    origin = typing.get_origin(tp)
    if origin in (typing.Union, types.UnionType):
        options = typing.get_args(tp)
        if value is None and type(None) in options:
            return None
        real = [opt for opt in options if opt is not type(None)]
        if len(real) == 1:  # an optional field: its own error names the nested field
            return _convert(value, real[0], key, path)
        errors = []
        for opt in options:
            if opt is type(None):
                continue
            try:
                return _convert(value, opt, key, path)
            except DecodeError as exc:
                errors.append(exc.reason)
        raise DecodeError(key, path, "; ".join(errors) or "no matching type")
    if origin is list:
        (item_tp,) = typing.get_args(tp)
        if not isinstance(value, list):
            raise DecodeError(key, path, f"expected a list, got {type(value).__name__}")
        return [_convert(v, item_tp, key, f"{path}[{i}]") for i, v in enumerate(value)]
    if dataclasses.is_dataclass(tp):
        if not isinstance(value, dict):
            raise DecodeError(key, path, f"expected a map, got {type(value).__name__}")
        return _build(tp, value, key, path)
    if tp is float:
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise DecodeError(key, path, f"expected a number, got {type(value).__name__}")
        if not math.isfinite(value):
            raise DecodeError(key, path, "number is not finite")
        why = bounds.check_number(path, value)
        if why:
            raise DecodeError(key, path, why)
        return float(value)
    if tp is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise DecodeError(key, path, f"expected an integer, got {type(value).__name__}")
        why = bounds.check_number(path, value)
        if why:
            raise DecodeError(key, path, why)
        return value
    if tp in (str, bool, bytes):
        if not isinstance(value, tp):
            raise DecodeError(key, path, f"expected {tp.__name__}, got {type(value).__name__}")
        return value
    raise DecodeError(key, path, f"unsupported field type {tp!r}")


def _build(cls: type, data: dict[str, Any], key: str, prefix: str = "") -> Any:
    kwargs = {}
    hints = _hints(cls)
    for f in dataclasses.fields(cls):
        path = f"{prefix}.{f.name}" if prefix else f.name
        if f.name not in data:
            if f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING:
                raise DecodeError(key, path, "missing")
            continue
        kwargs[f.name] = _convert(data[f.name], hints[f.name], key, path)
    return cls(**kwargs)


def from_dict(cls: type, data: dict[str, Any], where: str = "") -> Any:
    """A dataclass (a message or a part of one) from plain data, validated as ``decode``
    validates (a JSON file's chunk tree, say); :class:`DecodeError` names the field."""
    if not isinstance(data, dict):
        raise DecodeError(where, "", f"expected a map, got {type(data).__name__}")
    return _build(cls, data, where)


def decode(payload: bytes, cls: type[T], key: str = "") -> T:
    """Decode and validate ``payload`` as a ``cls`` message, or raise :class:`DecodeError`."""
    data = _unpack(payload, cls, key)
    if not isinstance(data, dict):
        raise DecodeError(key, "", f"expected a map, got {type(data).__name__}")
    schema = data.get("schema")
    if schema != cls.SCHEMA:
        raise DecodeError(key, "schema", f"expected '{cls.SCHEMA}', got {schema!r}")
    msg = _build(cls, data, key)
    field, why = bounds.message_problem(msg)
    if why:
        raise DecodeError(key, field, why)
    return msg


def _unpack(payload: bytes, cls: type[Message], key: str) -> Any:
    if len(payload) > cls.MAX_BYTES:
        raise DecodeError(key, "", f"payload of {len(payload)} bytes exceeds {cls.MAX_BYTES}")
    try:
        return msgpack.unpackb(payload, raw=False, strict_map_key=True)
    except Exception as exc:  # msgpack raises several unrelated types
        raise DecodeError(key, "", f"not msgpack ({type(exc).__name__}: {exc})") from None


def decode_instruction(payload: bytes, robot: str, key: str = "") -> Instruction:
    """An instruction as a msgpack map, or as plain UTF-8 text typed by a person."""
    try:
        data = _unpack(payload, Instruction, key)
    except DecodeError as exc:
        if "exceeds" in exc.reason:
            raise
        data = None
    if isinstance(data, dict):
        return decode(payload, Instruction, key)
    try:
        text = payload.decode("utf-8")
    except UnicodeDecodeError:
        raise DecodeError(key, "", "neither a msgpack instruction nor UTF-8 text") from None
    if not text.strip() or any(ord(c) < 32 and c not in "\t\n\r" for c in text):
        raise DecodeError(key, "text", "plain text instruction is empty or has control bytes")
    return Instruction(robot=robot, trial="", text=text)


def decode_any(payload: bytes, key: str = "") -> Message:
    """Decode and validate a message of whichever type its ``schema`` field names (a tool
    that reads every key, such as the ``zenoh`` CLI's msgpack decoder), or raise
    :class:`DecodeError`."""
    largest = max(t.MAX_BYTES for t in BY_SCHEMA.values())
    if len(payload) > largest:
        raise DecodeError(key, "", f"payload of {len(payload)} bytes exceeds {largest}")
    try:
        data = msgpack.unpackb(payload, raw=False, strict_map_key=True)
    except Exception as exc:  # msgpack raises several unrelated types
        raise DecodeError(key, "", f"not msgpack ({type(exc).__name__}: {exc})") from None
    schema = data.get("schema") if isinstance(data, dict) else None
    cls = BY_SCHEMA.get(schema) if isinstance(schema, str) else None
    if cls is None:
        raise DecodeError(key, "schema", f"not a message schema of this project: {schema!r}")
    return decode(payload, cls, key)
