"""Microseconds to encode and to decode (with every check) each message of a real trial.

The messages are those the in-memory bus carried in the Figure 1 fork trial, the largest of
each stream (a percept with the most furniture in view, say). The codec is
:mod:`shared.codec` (msgspec); for comparison, ``msgpack`` (msgpack-python, the library the
codec used before) only parsing the same bytes into plain dicts and lists, no type or bound
checked: a floor a hand-written decoder would start from.

Usage: python -m bench.bench_codec [--repeat 2000]
"""

from __future__ import annotations

import argparse
import timeit

import msgpack

from services.experiment.__main__ import DEFAULT_TEXT
from services.experiment.inprocess import InMemoryMesh
from services.experiment.watch import TrialRequest
from shared import codec, keys
from shared.schema import BY_SCHEMA
from shared.worlds import Worlds

STREAMS = (keys.ODOM, keys.PERCEPTS, keys.CMD_VEL, keys.CHUNKS, keys.RDT, keys.TRIAL_RECORD)


def trial_samples() -> dict[str, bytes]:
    """The largest payload of each stream in one fork trial on the in-memory bus."""
    mesh = InMemoryMesh(Worlds())
    largest: dict[str, bytes] = {}

    def tap(key_expr: str, payload: bytes) -> None:
        stream = keys.parse(key_expr)[1]
        if len(payload) > len(largest.get(stream, b"")):
            largest[stream] = payload

    mesh.bus.tap(tap)
    try:
        mesh.run(TrialRequest(id="fork", scenario="fork", text=DEFAULT_TEXT, trial="bench-codec"))
    finally:
        mesh.close()
    return largest


def _us(fn, repeat: int, *args) -> float:
    """Microseconds per call of ``fn(*args)``: the best of five rounds of ``repeat / 5``
    calls (a round another process interrupted says nothing of the codec)."""
    number = max(1, repeat // 5)
    return min(timeit.repeat(lambda: fn(*args), number=number, repeat=5)) / number * 1e6


def main(argv: list[str] | None = None) -> dict[str, dict[str, float]]:
    """Prints and returns, by stream, bytes and microseconds (decode, encode, plain parse)."""
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--repeat", type=int, default=2000)
    args = parser.parse_args(argv)
    samples = trial_samples()
    out: dict[str, dict[str, float]] = {}
    for stream in STREAMS:
        payload = samples.get(stream)
        if payload is None:
            continue
        cls = BY_SCHEMA[msgpack.unpackb(payload)["schema"]]
        msg = codec.decode(payload, cls, stream)
        row = {
            "bytes": len(payload),
            "decode_us": _us(codec.decode, args.repeat, payload, cls, stream),
            "encode_us": _us(codec.encode, args.repeat, msg),
            "plain_msgpack_us": _us(msgpack.unpackb, args.repeat, payload),
        }
        out[stream] = row
        print(
            f"{stream:13s} {row['bytes']:6.0f} B: decode {row['decode_us']:6.1f} us, encode "
            f"{row['encode_us']:5.1f} us (msgpack-python, parse only: "
            f"{row['plain_msgpack_us']:5.1f} us)"
        )
    return out


if __name__ == "__main__":
    main()
