"""Every record of the template corpus and of the paper's examples is right and true.

For each record: the gold furniture exists, stands in the gold room and holds the
scenario's object; the spans cut the text (and the withheld text) exactly and nest as the
chunker nests; the withheld text names the object no more; every relation it states holds
in the stated frame; every how route is walkable from the start pose on the walls plus all
furniture (inflated by the robot radius) and ends in the gold room facing the gold furniture.
"""

from collections import Counter

import pytest

from scenarios.corpus import truth as T
from scenarios.corpus.records import CORPUS, PAPER, preorder, read_jsonl
from shared.world import load_world
from tests.unit.corpus.corpus_checks import contains_name, record_problems

WORLD = load_world()
GRID = T.corpus_grid(WORLD)
RECORDS = read_jsonl(CORPUS)
PAPER_RECORDS = read_jsonl(PAPER)


@pytest.mark.parametrize("record", RECORDS + PAPER_RECORDS, ids=lambda r: r["id"])
def test_record_is_right_and_true(record):
    assert record_problems(record, WORLD, GRID) == []


def test_every_condition_is_present_about_149_unique():
    texts = [r["text"] for r in RECORDS]
    assert len(set(texts)) == len(texts) and len({r["id"] for r in RECORDS}) == len(RECORDS)
    assert 140 <= len(RECORDS) <= 160
    covered = {tuple(r["id"].split("-")[1:5]) for r in RECORDS}
    covered |= {tuple(d.split("-")[1:5]) for r in RECORDS for d in r.get("duplicates", [])}
    assert covered == {
        (i, lm, a, ad)
        for i in ("how", "where")
        for lm in ("none", "goal", "path")
        for a in ("older", "younger")
        for ad in ("robot", "human")
    }
    per_scenario = Counter(r["scenario"] for r in RECORDS)
    assert set(per_scenario) == {s.id for s in WORLD.scenarios}
    assert min(per_scenario.values()) >= 20


def test_age_groups_use_their_words():
    """Older adults say "door" and "take" more (over twice as often); younger "walk straight"."""

    def count(age, *ws):
        return sum(sum(contains_name(r["text"], w) for w in ws) for r in RECORDS if r["age"] == age)

    assert count("older", "door", "take") >= 2 * count("younger", "door", "take")
    assert count("younger", "walk straight") > 2 * count("older", "walk straight")


def test_addressees_differ_in_length_and_perspective():
    mean = {
        ad: sum(len(r["text"].split()) for r in RECORDS if r["addressee"] == ad)
        / sum(r["addressee"] == ad for r in RECORDS)
        for ad in ("robot", "human")
    }
    assert mean["human"] > 1.2 * mean["robot"]
    for r in RECORDS:  # "on your right", "in front of you": the addressee's own view
        yours = contains_name(r["text"], "your") or contains_name(r["text"], "of you")
        assert yours == (r["addressee"] == "human"), r["id"]


def test_phrasings_vary_across_records():
    """Not one sentence with slots swapped: many distinct move and goal phrasings."""
    moves = {
        c["text"].lower()
        for r in RECORDS
        if r["instruction"] == "how"
        for c in r["gold"]["chunks"]
        if c["type"] in ("ORMRP", "IRMRP")
    }
    obtps = {
        c["text"].lower().replace(r["text"][slice(*r["gold"]["object_span"])].lower(), "_")
        for r in RECORDS
        for c in preorder(r["gold"]["chunks"])
        if c["type"] == "OBTP"
    }
    assert len(moves) >= 25 and len(obtps) >= 8
    structures = {tuple(c["type"] for c in preorder(r["gold"]["chunks"])) for r in RECORDS}
    assert len(structures) >= 20


def test_frame_ambiguous_cases_in_several_scenarios():
    amb = [r for r in RECORDS if r["gold"]["frame_ambiguous"]]
    assert all(r["landmark"] == "path" for r in amb)
    assert len({r["scenario"] for r in amb}) >= 4
    assert {r["gold"]["frame"] for r in amb} == {"intrinsic", "relative"}
    # the paper's own case: "in front of the couch" from the robot's side of the couch
    fork = [
        r
        for r in amb
        if r["scenario"] == "fork"
        and r["gold"]["frame"] == "relative"
        and "in front of the" in r["text"]
        and r["instruction"] == "where"
    ]
    assert fork and all("coffee_table" in r["gold"]["note"] for r in fork)


def test_the_paper_examples_are_in_the_corpus():
    texts = {r["text"] for r in RECORDS}
    assert (
        "the fork is in the living room on the right on the table to the right side "
        "behind the couch" in texts
    )
    for lm in ("", " on the table", " on the table next to the couch"):
        assert (
            "Take a right through the door. Go forward and turn right and you'll find "
            f"the glasses case{lm}."
        ) in texts
    assert (
        "Walk straight and take a right. Go forward and turn right and you'll find the "
        "glasses case."
    ) in texts
