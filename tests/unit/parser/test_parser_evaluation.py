"""The chunk metrics of the parser evaluation, on hand-made cases.

No figure of the current chunker is asserted here: the lead adds thresholds once it is tuned.
"""

import json

import pytest

from services.parser import evaluation as ev
from shared.schema import Chunk

TEXT = "the fork is in the living room on the right on the table behind the couch"
#       0         1         2         3         4         5         6         7
#       0123456789012345678901234567890123456789012345678901234567890123456789012345


def C(type_, start, end, *children):
    return Chunk(type=type_, text=TEXT[start:end], start=start, end=end, children=list(children))


def D(type_, start, end, *children):
    return {
        "type": type_,
        "text": TEXT[start:end],
        "start": start,
        "end": end,
        "children": list(children),
    }


GOLD = [
    D("OBTP", 0, 14),
    D("ORMTP", 15, 30, D("ORMRP", 31, 43)),
    D("FURTP", 44, 56, D("FURRP", 57, 73)),
]


def pred(**changes):
    """The gold as ``Chunk``s, with some chunks replaced (None drops one)."""
    nodes = {"obtp": C("OBTP", 0, 14), "ormrp": C("ORMRP", 31, 43), "furrp": C("FURRP", 57, 73)}
    nodes.update(changes)
    ormtp = C("ORMTP", 15, 30, *[n for n in [nodes["ormrp"]] if n])
    furtp = C("FURTP", 44, 56, *[n for n in [nodes["furrp"]] if n])
    return [n for n in (nodes["obtp"], ormtp, furtp) if n] + nodes.get("extra", [])


def score(p):
    tp, n_pred, n_gold = ev.chunk_counts(ev.flatten(p), ev.flatten(GOLD))
    return (tp, n_pred, n_gold), ev.prf(tp, n_pred, n_gold), ev.tree_equal(p, GOLD)


def test_the_gold_spans_are_what_the_test_says():
    assert [c[2] for c in ev.texts(GOLD)] == [
        "the fork is in",
        "the living room",
        "on the right",
        "on the table",
        "behind the couch",
    ]


def test_perfect():
    counts, (p, r, f), tree = score(pred())
    assert counts == (5, 5, 5) and (p, r, f) == (1.0, 1.0, 1.0) and tree
    assert ev.classify_errors(pred(), GOLD, TEXT) == []


def test_missing_chunk():
    counts, (p, r, f), tree = score(pred(furrp=None))
    assert counts == (4, 4, 5)
    assert p == 1.0 and r == pytest.approx(0.8) and f == pytest.approx(2 * 0.8 / 1.8)
    assert not tree
    [e] = ev.classify_errors(pred(furrp=None), GOLD, TEXT)
    assert (e.kind, e.detail, e.gold) == ("missing", "FURRP", "behind the couch")


def test_wrong_type():
    p_ = pred(ormrp=C("IRMRP", 31, 43))
    counts, (p, r, f), tree = score(p_)
    assert counts == (4, 5, 5) and not tree
    assert (p, r, f) == pytest.approx((0.8, 0.8, 0.8))
    [e] = ev.classify_errors(p_, GOLD, TEXT)
    assert (e.kind, e.detail, e.pred) == ("type", "ORMRP->IRMRP", "on the right")


def test_wrong_span():
    p_ = pred(obtp=C("OBTP", 0, 11))  # "the fork is": the copula's preposition left out
    counts, (p, r, f), tree = score(p_)
    assert counts == (4, 5, 5) and f == pytest.approx(0.8) and not tree
    [e] = ev.classify_errors(p_, GOLD, TEXT)
    assert (e.kind, e.detail, e.pred) == ("boundary", "OBTP: ends early", "the fork is")
    p_ = pred(furrp=C("FURRP", 54, 73))  # "le behind the couch"
    assert ev.classify_errors(p_, GOLD, TEXT)[0].detail == "FURRP: starts early"


def test_extra_chunk():
    p_ = pred(extra=[C("IRMRP", 57, 63)])  # "behind" once more, overlapping the FURRP
    counts, (p, r, f), tree = score(p_)
    assert counts == (5, 6, 5) and p == pytest.approx(5 / 6) and r == 1.0 and not tree
    assert ev.classify_errors(p_, GOLD, TEXT) == []  # overlaps a matched gold chunk
    far = pred(extra=[C("IRMRP", 0, 3)])
    assert score(far)[0] == (5, 6, 5)


def test_spurious_chunk_over_no_gold():
    text = TEXT + " um"
    gold = [*GOLD]
    p_ = [*pred(), Chunk(type="IRMRP", text="um", start=74, end=76)]
    assert [e.kind for e in ev.classify_errors(p_, gold, text)] == ["spurious"]


def test_same_chunks_other_parents_is_a_tree_error_only():
    flat = [
        C("OBTP", 0, 14),
        C("ORMTP", 15, 30),
        C("ORMRP", 31, 43),
        C("FURTP", 44, 56, C("FURRP", 57, 73)),
    ]
    counts, (p, r, f), tree = score(flat)
    assert counts == (5, 5, 5) and f == 1.0 and not tree
    assert [e.kind for e in ev.classify_errors(flat, GOLD, TEXT)] == ["nesting"]


def test_duplicates_count_once_each():
    twice = [*pred(), C("OBTP", 0, 14)]
    assert ev.chunk_counts(ev.flatten(twice), ev.flatten(GOLD)) == (5, 6, 5)


def test_empty_cases():
    assert ev.prf(0, 0, 0) == (1.0, 1.0, 1.0)  # nothing to find, nothing found
    assert ev.prf(0, 0, 3) == (0.0, 0.0, 0.0)
    assert ev.prf(0, 2, 0) == (0.0, 0.0, 0.0)  # undefined ratios count 0
    assert ev.tree_equal([], []) and not ev.tree_equal([], GOLD)


def test_figures_are_micro_averaged():
    a = ev.RecordResult(
        id="a", text="", tp=1, n_pred=1, n_gold=1, tree_ok=True, pred=[], gold=[], errors=[]
    )
    b = ev.RecordResult(
        id="b", text="", tp=0, n_pred=1, n_gold=3, tree_ok=False, pred=[], gold=[], errors=[]
    )
    f = ev.Figures.of([a, b])
    assert (f.tp, f.predicted, f.gold) == (1, 2, 4)
    assert (f.precision, f.recall, f.tree_accuracy) == (0.5, 0.25, 0.5)
    assert f.f1 == pytest.approx(2 * 0.5 * 0.25 / 0.75)


def test_cli_writes_the_figures(tmp_path, capsys):
    out = tmp_path / "eval.json"
    assert ev.main(["--json", str(out), "--worst", "2"]) == 0
    figures = json.loads(out.read_text())
    assert set(figures) == {
        f"{s}{w}" for s in ("corpus", "paper", "noisy") for w in ("", " (withheld)")
    }
    corpus = figures["corpus"]
    assert set(corpus["by_condition"]) == {
        f"{i}/{lm}" for i in ("how", "where") for lm in ("none", "goal", "path")
    }
    assert (
        sum(v["records"] for v in corpus["by_condition"].values()) == corpus["overall"]["records"]
    )
    assert len(corpus["worst"]) == 2 and "by_noise" in figures["noisy"]
    report = capsys.readouterr().out
    assert "| set | records |" in report and "Worst 2" in report
