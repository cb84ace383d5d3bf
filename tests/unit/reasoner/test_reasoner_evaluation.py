"""Grounding with perfect perception over the whole template corpus: gold chunks, the
parser's chunks, and the noisy variants through the parser (issue: every unambiguous
description's gold furniture ranks first; every frame-ambiguous one is flagged where the
other frame points to another item)."""

import pytest

from scenarios.corpus.records import read_jsonl
from services.experiment.grounding_eval import CORPUS, FRAME, NOISY, SEVERAL, UNAMBIGUOUS, evaluate
from services.parser.vocabulary import Names
from services.reasoner.translator import Translator
from shared.world import load_world

RECORDS = read_jsonl(CORPUS)


@pytest.fixture(
    scope="module",
    params=[(CORPUS, False), (CORPUS, True)],
    ids=["gold-chunks", "parsed"],
)
def outcomes(request):
    world = load_world()
    tr, names = Translator(world), Names.from_world(world)
    path, parsed = request.param
    return [evaluate(world, r, tr, names, parsed=parsed) for r in read_jsonl(path)]


def test_noisy_speech_still_reaches_the_room_and_mostly_the_item():
    """The noisy variants (typos at any letter, missing spaces, misheard words) through the
    parser: the room right for at least nine in ten, the gold first or tied for most."""
    world = load_world()
    tr, names = Translator(world), Names.from_world(world)
    got = [evaluate(world, r, tr, names, parsed=True) for r in read_jsonl(NOISY)]
    assert sum(o.room_ok for o in got) >= 0.9 * len(got)
    assert sum(o.tied_ok for o in got) >= 0.8 * len(got)


def of(outcomes, kind):
    sel = [o for o in outcomes if o.kind == kind]
    assert sel, f"the corpus has no {kind} description"
    return sel


def test_rooms_are_always_right(outcomes):
    assert all(o.room_ok for o in outcomes)


def test_every_unambiguous_gold_ranks_first_without_a_tie(outcomes):
    sel = of(outcomes, UNAMBIGUOUS)
    assert [o.id for o in sel if not o.both_ok] == []
    assert [o.id for o in sel if o.tie_called] == []


def test_where_a_description_fits_several_items_the_gold_is_first_or_tied(outcomes):
    sel = of(outcomes, SEVERAL)
    assert [o.id for o in sel if not o.tied_ok] == []
    # first means strictly first: an exact tie ("along the back wall", two nightstands
    # there) is no win, whatever order the ranking happens to list the tied items in
    assert sum(o.both_ok for o in sel) >= 0.75 * len(sel)
    # a miss is always a tie the reasoner calls, never a confident wrong answer
    assert all(o.tie_called for o in sel if not o.both_ok)


def test_misleading_frame_ambiguity_is_always_flagged_and_resolved(outcomes):
    amb = of(outcomes, FRAME)
    misled = [o for o in amb if o.misleading]
    assert misled and all(o.flagged for o in misled)
    assert all(o.intrinsic_ok or o.relative_ok for o in amb)
    assert all(o.both_ok for o in amb if o.flagged)
    # unflagged ones are those where both frames pick the gold
    assert all(o.intrinsic_ok and o.relative_ok for o in amb if not o.flagged)
    # the flag is not raised everywhere: descriptions without a frame question stay unflagged
    assert not any(o.flagged for o in outcomes if o.kind != FRAME)


def test_the_classes_follow_the_corpus_truth():
    kinds = {r["id"]: r["gold"] for r in RECORDS}
    beside_bed = kinds["mug-where-path-older-robot"]  # two nightstands beside the bed
    assert beside_bed["referents"] == ["nightstand_north", "nightstand_south"]
    fig1_like = kinds["fork-where-path-older-robot"]
    assert fig1_like["frame_ambiguous"] and fig1_like["other_frame_referents"]
