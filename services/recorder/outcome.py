"""What the recorder's logic asks its wiring to do after a sample or a tick."""

from __future__ import annotations

from dataclasses import dataclass, field

from shared.schema import RecordingSaved


@dataclass(frozen=True, kw_only=True)
class Problem:
    """An error the wiring reports as an ``ErrorEvent`` on ``fetch/<robot>/error/recorder``."""

    robot: str
    key: str
    error: str
    detail: str
    trial: str = ""


@dataclass(frozen=True, kw_only=True)
class Outcome:
    problems: list[Problem] = field(default_factory=list)
    saved: list[RecordingSaved] = field(default_factory=list)

    def problem(self, robot: str, key: str, error: str, detail: str, trial: str = "") -> None:
        """Add a problem to report."""
        self.problems.append(Problem(robot=robot, key=key, error=error, detail=detail, trial=trial))
