"""The committed corpora of the hand-written homes (scenarios/corpus/homes/): each record is
true in its home, and the files are exactly the generator's output."""

from pathlib import Path

import pytest

from scenarios.corpus import generate
from scenarios.corpus import truth as T
from scenarios.corpus.records import read_jsonl
from shared.world import load_world
from tests.unit.corpus.corpus_checks import record_problems

ROOT = Path(__file__).resolve().parents[3]
CORPORA = sorted((ROOT / "scenarios" / "corpus" / "homes").glob("*.jsonl"))
HOMES = ROOT / "scenarios" / "homes"


def test_every_hand_written_home_has_its_corpus():
    homes = {p.stem for p in generate.world_files(HOMES)}
    assert homes and homes == {p.stem for p in CORPORA}


@pytest.mark.parametrize("path", CORPORA, ids=lambda p: p.stem)
def test_every_record_of_a_home_is_true_there(path):
    world = load_world(HOMES / f"{path.stem}.yaml")
    grid = T.corpus_grid(world)
    records = read_jsonl(path)
    assert len(records) >= 50
    problems = {r["id"]: record_problems(r, world, grid) for r in records}
    assert {k: v for k, v in problems.items() if v} == {}


def test_a_committed_home_corpus_is_the_generators_output(tmp_path):
    path = CORPORA[0]
    out = tmp_path / "out.jsonl"
    world = HOMES / f"{path.stem}.yaml"
    assert generate.main(["--world", str(world), "--out", str(out), "--quiet"]) == 0
    assert out.read_bytes() == path.read_bytes()
