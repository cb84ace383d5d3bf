"""A msgpack codec for the ``zenoh`` command-line tool (zenoh-cli), through the project's one
codec (:mod:`shared.codec`).

zenoh-cli loads codecs from the entry point groups ``zenoh_cli.codecs.decoders`` and
``zenoh_cli.codecs.encoders`` (pyproject.toml registers both under the name ``msgpack``):

- ``zenoh subscribe -k 'fetch/**' --decoder msgpack`` prints each message as one line of
  JSON, decoded and validated as the services decode it (``png`` bytes are shown by size);
  a payload that is not a valid message becomes ``{"undecodable": "<why>"}``, and a
  plain-text instruction is shown as the instruction the parser reads from it;
- ``zenoh put --encoder msgpack -k fetch/robot1/instruction -v '{"text": "...",
  "scenario": "mug"}'`` publishes a typed message from JSON: its type is the ``schema``
  field when given, else the stream's type in ``deploy/graph.yaml``; ``robot`` defaults to
  the key's robot and ``trial`` to "".
"""

from __future__ import annotations

import json
from typing import Any

from shared import keys
from shared.codec import decode_any, decode_instruction, encode, from_dict, to_dict
from shared.errors import DecodeError, FetchError
from shared.graph import TYPES, load_graph
from shared.schema import BY_SCHEMA, Message


def _plain(value: Any) -> Any:
    if isinstance(value, bytes):
        return f"<{len(value)} bytes>"
    return str(value)


def readable(key_expr: str, payload: bytes) -> str:
    """One line of JSON for a sample of ``key_expr`` (never raises on a bad payload)."""
    try:
        robot, stream = keys.parse(key_expr)
    except ValueError:
        robot, stream = "", ""
    try:
        if stream == keys.INSTRUCTION:  # a person's plain text is an instruction too
            msg: Message = decode_instruction(payload, robot, key_expr)
        else:
            msg = decode_any(payload, key_expr)
    except DecodeError as exc:
        return json.dumps({"undecodable": str(exc), "size_bytes": len(payload)})
    return json.dumps(to_dict(msg), default=_plain, ensure_ascii=False)


def decode_to_text(key: Any, value: bytes) -> str:
    """zenoh-cli's decoder signature: (key expression, payload bytes) -> text."""
    return readable(str(key), bytes(value))


def _stream_type(stream: str) -> type[Message] | None:
    for node in load_graph().nodes:
        name = node.outputs.get(stream) or node.inputs.get(stream)
        if name in TYPES:
            return TYPES[name]
    return None


def message_from_json(key_expr: str, text: str) -> bytes:
    """The msgpack payload of a message written as JSON for ``key_expr``; raises
    :class:`ValueError` (a :class:`DecodeError` names the field) when it is not one."""
    try:
        robot, stream = keys.parse(key_expr)
    except ValueError as exc:
        raise ValueError(f"{key_expr!r} is not a key of the mesh ({exc})") from None
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        raise ValueError(f"the value is not JSON ({exc})") from None
    if not isinstance(data, dict):
        raise ValueError("the value must be a JSON object of the message's fields")
    schema = data.pop("schema", None)
    cls = BY_SCHEMA.get(schema) if schema else _stream_type(stream)
    if cls is None:
        known = ", ".join(sorted(BY_SCHEMA))
        raise ValueError(f"no message type for {stream!r}: give a 'schema' ({known})")
    data.setdefault("robot", robot)
    data.setdefault("trial", "")
    return encode(from_dict(cls, data, key_expr))


def encode_from_text(key: Any, value: str) -> bytes:
    """zenoh-cli's encoder signature: (key expression, value text) -> payload bytes. A value
    that is not a message stops the command with one line naming the field."""
    try:
        return message_from_json(str(key), value)
    except (ValueError, FetchError) as exc:
        raise SystemExit(f"zenoh --encoder msgpack: {exc}") from None
