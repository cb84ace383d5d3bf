"""A trial whose instruction the parser refuses is over at once, with the parser's reason."""

from __future__ import annotations

from services.experiment.watch import TrialRequest, TrialWatch
from shared import keys
from shared.codec import encode
from shared.schema import ErrorEvent, Status


def error(trial: str) -> bytes:
    return encode(
        ErrorEvent(
            robot="robot1",
            trial=trial,
            service="parser",
            key="fetch/robot1/instruction",
            error="bad_instruction",
            detail="unknown scenario 'statue'",
        )
    )


def test_a_refusal_of_this_trial_ends_the_watch_with_its_reason():
    watch = TrialWatch(robot="robot1", trial="t1")
    watch.on_sample(keys.error_key("robot1", "parser"), error("other-trial"))
    assert not watch.done
    watch.on_sample(keys.error_key("robot1", "parser"), error("t1"))
    assert watch.done
    rec = watch.record(TrialRequest(id="statue", scenario="statue", text="x"), "home", 0.1)
    assert rec.status == Status.ABORTED and not rec.success
    assert "the parser refused the instruction" in rec.message
    assert "unknown scenario 'statue'" in rec.message
