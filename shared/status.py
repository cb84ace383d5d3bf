"""The enumerations messages carry: trial outcomes and the behaviour model's higher tier
(re-exported by :mod:`shared.schema`, the one schema module)."""

from __future__ import annotations

from enum import StrEnum


class Status(StrEnum):
    """Trial outcomes (always paired with a human-readable message)."""

    RUNNING = "running"
    ARRIVED = "arrived"  # planner reached and faces its chosen furniture; snapshot decides
    SUCCEEDED = "succeeded"  # arrived and the target object is in the final snapshot
    TARGET_NOT_IN_VIEW = "target_not_in_view"  # arrived, but the object is not in view
    UNPARSEABLE = "unparseable"  # no chunk could be found in the description
    UNGROUNDED = "ungrounded"  # chunks found, but no room / target could be derived
    NO_TARGET_FOUND = "no_target_found"  # no matching furniture was perceived
    UNREACHABLE = "unreachable"  # no collision-free path to the goal
    COLLISION = "collision"
    TIMEOUT = "timeout"  # simulated-time budget exhausted
    ABORTED = "aborted"  # a fault or a user stop ended the trial


class Subtask(StrEnum):
    """Higher tier of the behaviour model (paper section III.E)."""

    IDLE = "idle"
    ENTER_ROOM = "enter_room"
    FOLLOW_DESCRIPTION = "follow_description"
    SEARCH_TARGET = "search_target"
    DONE = "done"
