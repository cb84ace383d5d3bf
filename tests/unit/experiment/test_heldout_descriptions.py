"""Natural descriptions written by people who saw only a home's world file and picture
(``scenarios/examples/``), fetched in one process with the services' own logic.

The bar is what a user needs, the same for every set and every home: at least 80% of
fetches in paper mode (object withheld) and 90% in verified mode (object named). A set the
system does not reach yet is marked as such (a strict xfail that names the shortfall), so a
change that brings it over the bar says so. How each set was made and used:
``scenarios/examples/README.md``.

The fetches are independent and each runs on a fresh in-memory mesh, so a set's fetches are
spread over one worker process per CPU (started fresh, not forked from the test process).
"""

from __future__ import annotations

import itertools
import json
import multiprocessing
import os
from collections.abc import Iterator
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import pytest

from services.experiment.inprocess import run_local
from shared.worlds import Worlds

REPO = Path(__file__).resolve().parents[3]
EXAMPLES = REPO / "scenarios" / "examples"
HOMES = ":".join(
    str(REPO / "scenarios" / "homes" / d)
    for d in (
        "",
        "generated",
        "heldout",
        "heldout/generated",
        "heldout/generated3",
        "heldout/generated4",
        "heldout/generated5",
        "heldout/generated6",
        "heldout/generated8",
        "heldout/generated9",
        "heldout/generated10",
        "heldout/generated11",
        "heldout/generated12",
        "heldout/generated13",
        "heldout/generated14",
        "heldout/generated15",
        "heldout/generated16",
        "heldout/generated17",
        "heldout/generated18",
        "heldout/generated19",
        "heldout/generated20",
        "heldout/generated21",
    )
)
WORLDS = Worlds(homes=HOMES)
BAR = {"paper": 0.80, "verified": 0.90}
SETS = sorted(p.relative_to(EXAMPLES).as_posix() for p in EXAMPLES.rglob("*.jsonl"))
SHORT = {  # (set, mode): the shortfall, as measured (scenarios/examples/README.md)
    ("homes/generated_test3.jsonl", "paper"): "held out, first run 23/45 (51%); now 34/45",
    ("homes/generated_test16.jsonl", "paper"): (
        "held out, first run 89/126 (71%); a development set since, now 99/126"
    ),
    ("homes/generated_test17.jsonl", "paper"): (
        "held out, first run 82/114 (72%); a development set since, now 90/114"
    ),
}


@pytest.fixture(scope="module")
def pool() -> Iterator[ProcessPoolExecutor]:
    context = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(max_workers=os.cpu_count() or 1, mp_context=context) as workers:
        yield workers


def fetch(r: dict, mode: str) -> str:
    """One description fetched in its home: ``""`` when it succeeds, else why not."""
    world = WORLDS.get(r.get("world", ""))
    asked = world.scenario(r["scenario"]).target.object if mode == "verified" else ""
    trial = run_local(world, r["scenario"], r["text"], mode, max_sim_s=200.0, asked=asked)
    return "" if trial.success else f"{r['id']}: {trial.status} ({trial.message})"


def records(name: str) -> list[dict]:
    return [json.loads(line) for line in (EXAMPLES / name).read_text().splitlines() if line]


def cases():
    for name in SETS:
        for mode in BAR:
            why = SHORT.get((name, mode))
            marks = [pytest.mark.xfail(strict=True, reason=why)] if why else []
            yield pytest.param(name, mode, marks=marks, id=f"{name}-{mode}")


@pytest.mark.parametrize("name,mode", list(cases()))
def test_natural_descriptions_are_fetched(name, mode, pool):
    recs = records(name)
    assert len({r["id"] for r in recs}) == len(recs)
    failed = [why for why in pool.map(fetch, recs, itertools.repeat(mode), chunksize=2) if why]
    share = 1.0 - len(failed) / len(recs)
    assert share >= BAR[mode], f"{share:.0%} < {BAR[mode]:.0%}\n" + "\n".join(failed)
