"""Natural descriptions no rule was written from (``scenarios/examples/``), fetched in one
process with the services' own logic: a regression bar on success in both modes.

The bars sit just under what the pipeline reaches, so a change that loses generality
fails here; they are not targets (see scenarios/examples/README.md for how the sets were
made and used).
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from services.experiment.inprocess import run_local
from shared.world import load_world

EXAMPLES = Path(__file__).resolve().parents[3] / "scenarios" / "examples"
WORLD = load_world()
BARS = {  # (file, mode): least share of successful fetches
    ("heldout_dev.jsonl", "paper"): 0.94,
    ("heldout_dev.jsonl", "verified"): 0.97,
    ("heldout_dev2.jsonl", "paper"): 0.9,
    ("heldout_dev2.jsonl", "verified"): 0.94,
    ("heldout_dev3.jsonl", "paper"): 0.85,
    ("heldout_dev3.jsonl", "verified"): 0.95,
    ("heldout_test.jsonl", "paper"): 0.88,
    ("heldout_test.jsonl", "verified"): 0.94,
    ("heldout_test2.jsonl", "paper"): 0.9,
    ("heldout_test2.jsonl", "verified"): 0.95,
    ("heldout_test3.jsonl", "paper"): 0.88,
    ("heldout_test3.jsonl", "verified"): 0.95,
    ("natural.jsonl", "paper"): 0.9,
    ("natural.jsonl", "verified"): 0.9,
}


def records(name: str) -> list[dict]:
    return [json.loads(line) for line in (EXAMPLES / name).read_text().splitlines() if line]


@pytest.mark.parametrize("name,mode", list(BARS), ids=[f"{n}-{m}" for n, m in BARS])
def test_natural_descriptions_are_fetched(name, mode):
    recs = records(name)
    assert len({r["id"] for r in recs}) == len(recs)
    failed = []
    for r in recs:
        trial = run_local(WORLD, r["scenario"], r["text"], mode, max_sim_s=200.0)
        if not trial.success:
            failed.append(f"{r['id']}: {trial.status} ({trial.message})")
    share = 1.0 - len(failed) / len(recs)
    assert share >= BARS[name, mode], "\n".join(failed)
