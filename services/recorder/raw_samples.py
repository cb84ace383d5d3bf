"""Raw samples in a recording: how the recorder stores them and how replay reads them back.

Every sample the recorder receives is logged, undecoded, on the one entity ``raw/samples``
(every key of the trial, in arrival order: one ``send_columns`` per batch, whatever the
number of keys) as one row of ``rr.AnyValues`` components:

=============== ========= ===========================================================
component       arrow     meaning
=============== ========= ===========================================================
``key``         utf8      the key expression, verbatim (authoritative, not the path)
``payload``     binary    the payload bytes (cut to ``RAW_MAX_BYTES`` if larger)
``size_bytes``  int64     the payload's real size (``> len(payload)``: it was cut)
``arrival_seq`` int64     recorder-global arrival number (also the ``seq`` timeline)
``wall_time_s`` float64   arrival wall time, seconds since the Unix epoch
=============== ========= ===========================================================

Chunks come back from an ``.rrd`` in no particular order (static data, other entities and
batches interleave), so :func:`read_raw_samples` sorts by ``arrival_seq``.
"""

from __future__ import annotations

import os
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pyarrow as pa
import rerun as rr
from rerun.chunk import RrdReader

RAW_ROOT = "raw"
RAW_MAX_BYTES = 16 * 1024 * 1024  # twice the largest message cap (SensorSnapshot, 8 MiB)

KEY, PAYLOAD, SIZE, SEQ, WALL = "key", "payload", "size_bytes", "arrival_seq", "wall_time_s"
TORN_FRAME_WAIT_S = 1.0  # how long a live file may take to go on with a frame half-written


@dataclass(frozen=True, kw_only=True)
class RawSample:
    seq: int
    wall_s: float
    key: str
    payload: bytes
    size_bytes: int = -1  # -1: same as len(payload)

    @property
    def complete(self) -> bool:
        """False when the stored payload was cut to ``RAW_MAX_BYTES``."""
        return self.size_bytes < 0 or self.size_bytes == len(self.payload)


RAW_ENTITY = f"{RAW_ROOT}/samples"

Row = tuple[int, float, float, str, bytes]  # seq, sim_s, wall_s, key, payload


def send_raw_batch(rec: rr.RecordingStream, rows: list[Row]) -> None:
    """Log many samples at once on ``raw/samples`` (``rr.send_columns``, one row per
    sample): rows of (seq, sim_s, wall_s, key, payload), payloads cut to ``RAW_MAX_BYTES``."""
    rr.send_columns(
        RAW_ENTITY,
        indexes=[
            rr.TimeColumn("seq", sequence=[r[0] for r in rows]),
            rr.TimeColumn("sim_time", duration=[r[1] for r in rows]),
        ],
        columns=rr.AnyValues.columns(
            **{
                KEY: [r[3] for r in rows],
                PAYLOAD: pa.array([bytes(r[4][:RAW_MAX_BYTES]) for r in rows], type=pa.binary()),
                SIZE: [len(r[4]) for r in rows],
                SEQ: [r[0] for r in rows],
                WALL: [float(r[2]) for r in rows],
            }
        ),
        recording=rec,
        strict=True,
    )


def _column(batch: pa.RecordBatch, name: str) -> list[Any] | None:
    for i, field in enumerate(batch.schema):
        component = (field.metadata or {}).get(b"rerun:component", b"").decode()
        if field.name == name or component == name:
            return batch.column(i).to_pylist()
    return None


def _first(cell: Any) -> Any:
    """Each AnyValues component is a one-element list per row."""
    return cell[0] if isinstance(cell, list) and cell else None


def read_raw_samples(path: str | Path) -> list[RawSample]:
    """Every raw sample of the first recording in ``path``, in arrival order.

    Works on a finished file and on one still being written (no footer yet; rerun warns).
    A live file read while its recorder is half-way through a frame is read again once that
    frame is whole (the file grew); a file that ends in a torn frame and does not grow within
    ``TORN_FRAME_WAIT_S`` (its recorder died mid-write and no recorder has finished it since)
    raises rerun's error.
    """
    deadline = time.monotonic() + TORN_FRAME_WAIT_S
    while True:
        size = os.path.getsize(path)
        try:
            return _read_samples(path)
        except RuntimeError:  # rerun: a frame runs past the end of the file
            while os.path.getsize(path) == size:  # until the writer adds to it
                if time.monotonic() > deadline:
                    raise
                time.sleep(0.02)


def _read_samples(path: str | Path) -> list[RawSample]:
    samples = []
    for chunk in RrdReader(path).stream().filter(content=f"/{RAW_ROOT}/**"):
        batch = chunk.to_record_batch()
        columns = [_column(batch, name) for name in (SEQ, WALL, KEY, PAYLOAD, SIZE)]
        if any(c is None for c in columns[:4]):
            continue
        seqs, walls, key_list, payloads, sizes = columns
        for row in range(batch.num_rows):
            seq, key_expr, payload = _first(seqs[row]), _first(key_list[row]), _first(payloads[row])
            if seq is None or key_expr is None or payload is None:
                continue
            size = _first(sizes[row]) if sizes is not None else None
            samples.append(
                RawSample(
                    seq=int(seq),
                    wall_s=float(_first(walls[row]) or 0.0),
                    key=key_expr,
                    payload=payload,
                    size_bytes=-1 if size is None else int(size),
                )
            )
    samples.sort(key=lambda s: s.seq)
    return samples
