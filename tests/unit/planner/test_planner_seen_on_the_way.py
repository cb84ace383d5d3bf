"""Paper mode changes its mind on what it sees on the way: the description names the end of
the settee a little table stands at, the robot first sees only the table at the other end,
and turns to the one that fits once it comes into view (a generated home of seed 5, whose
descriptions are a development set)."""

from __future__ import annotations

from pathlib import Path

from services.experiment.inprocess import run_local
from shared.world import load_world

HOME = load_world(
    Path(__file__).resolve().parents[3]
    / "scenarios"
    / "homes"
    / "heldout"
    / "generated5"
    / "home_5_0.yaml"
)


def test_the_table_at_the_end_of_the_settee_said_is_the_one_reached():
    # the lounge's settee stands against its west wall; a little table at each end; the
    # door is in the east wall nearer the north end; the wallet is on the south table
    said = (
        "the wallet is in the lounge on the little table at the end of the settee away "
        "from the door"
    )
    trial = run_local(HOME, "wallet", said, "paper")
    assert trial.success, trial.message
    assert trial.target_furniture == "living_room_end_table_2"
