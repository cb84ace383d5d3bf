"""The raw samples of a trial's ``.rrd`` recording, read for the bag export.

The recorder logs every sample it receives, undecoded, on an entity under ``/raw`` as
``rr.AnyValues`` components: ``key`` (the key expression), ``payload`` (binary) and
``arrival_seq`` (the recorder's arrival number); see the recorder's README. This module reads
those three back, in arrival order; a payload the recorder cut (``size_bytes`` larger than
what is stored) is left out.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pyarrow as pa
from rerun.chunk import RrdReader

RAW_ENTITIES = "/raw/**"


@dataclass(frozen=True, kw_only=True)
class Sample:
    seq: int
    key: str
    payload: bytes


def _columns(batch: pa.RecordBatch) -> dict[str, list[Any]]:
    """Component name -> per-row cells (each a one-element list)."""
    out = {}
    for i, f in enumerate(batch.schema):
        name = (f.metadata or {}).get(b"rerun:component", b"").decode() or f.name
        out[name.rsplit(":", 1)[-1]] = batch.column(i).to_pylist()
    return out


def _one(cell: Any) -> Any:
    return cell[0] if isinstance(cell, list) and cell else None


def read_samples(path: str | Path) -> list[Sample]:
    """Every complete raw sample of the recording at ``path``, in arrival order; ValueError
    when the file is not a Rerun recording."""
    try:
        return _read(Path(path))
    except RuntimeError as exc:  # what rerun's reader raises for a file it cannot read
        raise ValueError(f"not a Rerun recording: {exc}") from None


def _read(path: Path) -> list[Sample]:
    samples = []
    for chunk in RrdReader(path).stream().filter(content=RAW_ENTITIES):
        cols = _columns(chunk.to_record_batch())
        if not {"key", "payload", "arrival_seq"} <= set(cols):
            continue
        sizes = cols.get("size_bytes")
        for row, (key, payload, seq) in enumerate(
            zip(cols["key"], cols["payload"], cols["arrival_seq"], strict=True)
        ):
            key, payload, seq = _one(key), _one(payload), _one(seq)
            if key is None or payload is None or seq is None:
                continue
            size = _one(sizes[row]) if sizes is not None else None
            if size is not None and int(size) != len(payload):
                continue
            samples.append(Sample(seq=int(seq), key=str(key), payload=bytes(payload)))
    samples.sort(key=lambda s: s.seq)
    return samples
