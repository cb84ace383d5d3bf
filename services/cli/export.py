"""``fetch-robot export REC.rrd``: a recording's messages as JSON lines, for jq, pandas or any
tool that reads JSON. Each line is one sample in arrival order::

    {"seq": 12, "wall_time_s": 1765882800.1, "key": "fetch/robot1/odom", "message": {...}}

``message`` is the message decoded and validated by the project's codec (as the ``zenoh``
CLI's msgpack decoder shows it); a sample that is not a valid message (or was cut when
recorded) has ``{"undecodable": "<why>"}`` there instead.
"""

from __future__ import annotations

import json
import sys
from collections.abc import Sequence
from pathlib import Path

from services.cli.checks import CliError
from services.cli.zenoh_codec import readable
from services.recorder.raw_samples import read_raw_samples
from services.recorder.replay import select_streams


def export(recording: Path, out: Path | None, streams: Sequence[str] | None = None) -> int:
    """Write the samples of ``recording`` to ``out`` (standard output when None); returns
    how many were written."""
    try:
        samples = select_streams(read_raw_samples(recording), streams)
    except Exception as exc:  # rerun raises several types for a file that is no recording
        raise CliError(
            f"cannot read the recording {recording} ({type(exc).__name__}): give an .rrd file"
            " the recorder wrote"
        ) from None
    if out is not None:
        out.parent.mkdir(parents=True, exist_ok=True)
    sink = sys.stdout if out is None else open(out, "w", encoding="utf-8")  # noqa: SIM115
    try:
        for s in samples:
            if s.complete:
                message = json.loads(readable(s.key, s.payload))
            else:
                message = {"undecodable": "payload cut when recorded", "size_bytes": s.size_bytes}
            line = {"seq": s.seq, "wall_time_s": s.wall_s, "key": s.key, "message": message}
            sink.write(json.dumps(line, ensure_ascii=False) + "\n")
    finally:
        if out is not None:
            sink.close()
    return len(samples)
