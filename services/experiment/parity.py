"""What two runs of the same trials must agree on, whatever bus or robots they ran on.

A trial record minus what differs between buses and runs by nature: the wall time, the
recording's path and the robot that ran it. The mesh and the in-memory bus, and one robot
or several in flight, give equal records so compared (the parity tests, ``make bench``,
``make eval-homes``).
"""

from __future__ import annotations

NOT_COMPARED = ("wall_duration_s", "recording", "robot")


def comparable(record: dict) -> dict:
    """``record`` without the fields that differ between buses and runs."""
    return {k: v for k, v in record.items() if k not in NOT_COMPARED}


def identical(records: list[dict], reference: list[dict]) -> int:
    """How many of ``records`` equal, so compared, the reference record of the same id."""
    ref = {r["id"]: comparable(r) for r in reference}
    return sum(comparable(r) == ref.get(r["id"]) for r in records)
