"""The one msgpack codec: ``encode(msg)`` and ``decode(payload, Type, key=...)``.

``decode`` validates everything it returns: the payload must be msgpack, within the type's
``MAX_BYTES``, carry the expected ``schema`` name, and every field must be present with the
declared type (nested dataclasses and lists included) and, for a number, inside its field's
bound (finite, and within :mod:`shared.bounds`' limit for its unit). Any violation raises
:class:`DecodeError`, naming the key and the field.

Parsing and type checks are msgspec's (C code that builds the schema's dataclasses straight
from msgpack: a few microseconds per message, where walking the type hints in Python took
tens); the bounds are checked by one function per dataclass, generated from its fields
(:mod:`shared.bounds_check`). On the wire a message is a msgpack map of its fields plus
``schema``, its wire name and version.
"""

from __future__ import annotations

import functools
import re
from typing import Any, TypeVar

import msgspec

from shared import bounds
from shared.bounds_check import checker
from shared.errors import DecodeError
from shared.schema import BY_SCHEMA, Instruction, Message

T = TypeVar("T", bound=Message)

_ENCODER = msgspec.msgpack.Encoder()
_SCHEMA_KEY = _ENCODER.encode("schema")


class _Envelope(msgspec.Struct):
    """What every message has: its schema name (the other fields are skipped unread)."""

    schema: Any = None


_ENVELOPE = msgspec.msgpack.Decoder(_Envelope)


def to_dict(msg: Any) -> dict[str, Any]:
    """A message as plain data (the same dict that goes on the wire)."""
    out = msgspec.to_builtins(msg, builtin_types=(bytes, bytearray))
    if isinstance(msg, Message):
        out["schema"] = msg.SCHEMA
    return out


def encode(msg: Message) -> bytes:
    """The message's fields as a msgpack map, with ``schema`` as its last entry."""
    body = _ENCODER.encode(msg)
    head = body[0]
    if 0x80 <= head <= 0x8F:  # fixmap: up to 15 entries
        n, rest = head & 0x0F, body[1:]
    elif head == 0xDE:  # map 16
        n, rest = int.from_bytes(body[1:3], "big"), body[3:]
    else:  # map 32: no message has that many fields
        n, rest = int.from_bytes(body[1:5], "big"), body[5:]
    n += 1
    if n <= 15:
        header = bytes((0x80 | n,))
    elif n <= 0xFFFF:
        header = b"\xde" + n.to_bytes(2, "big")
    else:
        header = b"\xdf" + n.to_bytes(4, "big")
    return b"".join((header, rest, _SCHEMA_KEY, _schema_value(type(msg))))


@functools.cache
def _schema_value(cls: type[Message]) -> bytes:
    return _ENCODER.encode(cls.SCHEMA)


@functools.cache
def _decoder(cls: type) -> msgspec.msgpack.Decoder:
    return msgspec.msgpack.Decoder(cls)


# msgspec's wording of a type (``int | null``) in this codec's words
_TYPE_WORDS = {
    "int": "an integer",
    "float": "a number",
    "str": "str",
    "bool": "bool",
    "bytes": "bytes",
    "array": "a list",
    "object": "a map",
    "null": "nothing",
}
_GOT_WORDS = {"array": "list", "object": "dict", "null": "NoneType"}
_EXPECTED = re.compile(r"Expected `([^`]*)`, got `([^`]*)`")
_MISSING = re.compile(r"Object missing required field `([^`]*)`")
_AT = re.compile(r" - at `\$([^`]*)`$")


def _words(expected: str) -> str:
    options = [o.strip() for o in expected.split("|")]
    real = [o for o in options if o != "null"] or options
    return " or ".join(_TYPE_WORDS.get(o, o) for o in real)


def _path(at: str) -> str:
    return at[1:] if at.startswith(".") else at


def _validation_error(exc: msgspec.ValidationError, key: str) -> DecodeError:
    """msgspec's error as this codec's: the field's path (``chunks[0].start``) and why."""
    text = str(exc)
    at = _AT.search(text)
    path = _path(at.group(1)) if at else ""
    text = text[: at.start()] if at else text
    missing = _MISSING.match(text)
    if missing:
        path = f"{path}.{missing.group(1)}" if path else missing.group(1)
        reason = "missing"
    else:
        expected = _EXPECTED.match(text)
        if expected:
            got = expected.group(2)
            reason = f"expected {_words(expected.group(1))}, got {_GOT_WORDS.get(got, got)}"
        else:
            reason = text
    return DecodeError(key, path, reason)


def _checked(msg: Any, key: str) -> Any:
    """``msg`` when every number in it is inside its bound, else :class:`DecodeError`."""
    problem = checker(type(msg))(msg)
    if problem is not None:
        raise DecodeError(key, *problem)
    return msg


def from_dict(cls: type, data: dict[str, Any], where: str = "") -> Any:
    """A dataclass (a message or a part of one) from plain data, validated as ``decode``
    validates (a JSON file's chunk tree, say); :class:`DecodeError` names the field."""
    if not isinstance(data, dict):
        raise DecodeError(where, "", f"expected a map, got {type(data).__name__}")
    try:
        msg = msgspec.convert(data, cls)
    except msgspec.ValidationError as exc:
        raise _validation_error(exc, where) from None
    return _checked(msg, where)


def decode(payload: bytes, cls: type[T], key: str = "") -> T:
    """Decode and validate ``payload`` as a ``cls`` message, or raise :class:`DecodeError`."""
    schema = _schema_of(payload, cls, key)
    if schema != cls.SCHEMA:
        raise DecodeError(key, "schema", f"expected '{cls.SCHEMA}', got {schema!r}")
    try:
        msg = _decoder(cls).decode(payload)
    except msgspec.ValidationError as exc:
        raise _validation_error(exc, key) from None
    _checked(msg, key)
    field, why = bounds.message_problem(msg)
    if why:
        raise DecodeError(key, field, why)
    return msg


def _schema_of(payload: bytes, cls: type[Message], key: str) -> Any:
    """The ``schema`` entry of a payload that is a msgpack map within ``cls``'s size."""
    if len(payload) > cls.MAX_BYTES:
        raise DecodeError(key, "", f"payload of {len(payload)} bytes exceeds {cls.MAX_BYTES}")
    try:
        return _ENVELOPE.decode(payload).schema
    except msgspec.ValidationError as exc:
        expected = _EXPECTED.match(str(exc))
        if expected and expected.group(1) == "object":
            got = expected.group(2)
            raise DecodeError(key, "", f"expected a map, got {_GOT_WORDS.get(got, got)}") from None
        raise DecodeError(key, "", f"not a msgpack map ({exc})") from None
    except msgspec.DecodeError as exc:
        raise DecodeError(key, "", f"not msgpack ({exc})") from None


def decode_instruction(payload: bytes, robot: str, key: str = "") -> Instruction:
    """An instruction as a msgpack map, or as plain UTF-8 text typed by a person."""
    try:
        _schema_of(payload, Instruction, key)
    except DecodeError as exc:
        if "exceeds" in exc.reason:
            raise
    else:
        return decode(payload, Instruction, key)
    try:
        text = payload.decode("utf-8")
    except UnicodeDecodeError:
        raise DecodeError(key, "", "neither a msgpack instruction nor UTF-8 text") from None
    if not text.strip() or any(ord(c) < 32 and c not in "\t\n\r" for c in text):
        raise DecodeError(key, "text", "plain text instruction is empty or has control bytes")
    return Instruction(robot=robot, trial="", text=text)


_LARGEST = max(t.MAX_BYTES for t in BY_SCHEMA.values())


def decode_any(payload: bytes, key: str = "") -> Message:
    """Decode and validate a message of whichever type its ``schema`` field names (a tool
    that reads every key, such as the ``zenoh`` CLI's msgpack decoder), or raise
    :class:`DecodeError`."""
    if len(payload) > _LARGEST:
        raise DecodeError(key, "", f"payload of {len(payload)} bytes exceeds {_LARGEST}")
    try:
        schema = _ENVELOPE.decode(payload).schema
    except msgspec.DecodeError:  # ValidationError included: a typed decode names a wrong
        schema = None  # type before it sees trailing bytes, so ask whether it is msgpack at all
        try:
            msgspec.msgpack.decode(payload)
        except msgspec.DecodeError as exc:
            raise DecodeError(key, "", f"not msgpack ({exc})") from None
    cls = BY_SCHEMA.get(schema) if isinstance(schema, str) else None
    if cls is None:
        raise DecodeError(key, "schema", f"not a message schema of this project: {schema!r}")
    return decode(payload, cls, key)
