"""How a trial ends (pure logic, no bus): success is decided from the final snapshot.

``success = (TrialEnd.status == arrived) and the target object is in view``. The snapshot's
status is ``succeeded`` when it succeeds, ``target_not_in_view`` when the robot arrived but the
object is not in view, and otherwise the TrialEnd status unchanged. A TrialEnd that already
claims ``succeeded`` or ``target_not_in_view`` is judged like ``arrived``: only the snapshot
decides those two outcomes.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from shared.schema import Status

ARRIVAL_STATUSES = frozenset({Status.ARRIVED, Status.SUCCEEDED, Status.TARGET_NOT_IN_VIEW})


@dataclass(frozen=True, kw_only=True)
class Verdict:
    success: bool
    status: str
    message: str


def judge(
    end_status: str,
    end_message: str,
    target_object: str,
    target_on: str,
    chosen_furniture: str,
    objects_in_view: Sequence[str],
) -> Verdict:
    """The outcome of a trial that ended with ``end_status`` (see the module docstring)."""
    in_view = bool(target_object) and target_object in objects_in_view
    if end_status in ARRIVAL_STATUSES:
        if in_view:
            return Verdict(
                success=True,
                status=Status.SUCCEEDED,
                message=f"{target_object} in view on {target_on}",
            )
        where = f" at {chosen_furniture}" if chosen_furniture else ""
        return Verdict(
            success=False,
            status=Status.TARGET_NOT_IN_VIEW,
            message=f"arrived{where} but the {target_object} is not in view",
        )
    seen = "in view" if in_view else "not in view"
    detail = f": {end_message}" if end_message else ""
    return Verdict(
        success=False,
        status=end_status,
        message=f"trial ended with status {end_status}{detail} (the {target_object} is {seen})",
    )
