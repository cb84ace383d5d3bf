"""The noisy corpus: deterministic, committed as generated, and its gold follows the noise."""

import re

import pytest

from scenarios.corpus import perturb
from scenarios.corpus.records import CORPUS, NOISY, preorder, read_jsonl
from tests.unit.corpus.corpus_checks import span_problems

CLEAN = {r["id"]: r for r in read_jsonl(CORPUS)}
NOISY_RECORDS = read_jsonl(NOISY)


def test_committed_file_equals_the_generators_output(tmp_path):
    out = tmp_path / "noisy.jsonl"
    assert perturb.main(["--corpus", str(CORPUS), "--out", str(out), "--quiet"]) == 0
    assert out.read_bytes() == NOISY.read_bytes()


def test_perturbation_is_deterministic_and_leaves_its_input_alone():
    clean = read_jsonl(CORPUS)
    assert perturb.perturb(clean) == perturb.perturb(clean)
    assert clean == read_jsonl(CORPUS)
    assert perturb.perturb(clean[:5], seed="other") != perturb.perturb(clean[:5])


@pytest.mark.parametrize("record", NOISY_RECORDS, ids=lambda r: r["id"])
def test_noisy_gold_spans_cut_the_text_exactly(record):
    g = record["gold"]
    assert span_problems(record["text"], g["chunks"], "text") == []
    assert span_problems(record["withheld"], g["withheld_chunks"], "withheld") == []
    # the withheld text is the noisy text with the noisy object phrase replaced, exactly
    # (a name search would trip on misheard furniture: "computer desk" -> "computer disk")
    s0, e0 = g["object_span"]
    phrase = record["text"][s0:e0]
    target = (
        "THE TARGET"
        if phrase.isupper()
        else ("The target" if phrase[:1].isupper() else "the target")
    )
    assert record["withheld"] == record["text"][:s0] + target + record["text"][e0:]
    assert "target" not in phrase.lower()
    src = CLEAN[record["source_id"]]
    shape = [(c["type"], len(c["children"])) for c in preorder(src["gold"]["chunks"])]
    assert [(c["type"], len(c["children"])) for c in preorder(g["chunks"])] == shape
    assert [(c["type"], len(c["children"])) for c in preorder(g["withheld_chunks"])] == shape
    assert [m["phrase"] for m in g["meaning"]] == [c["text"] for c in preorder(g["chunks"])]
    s, e = g["object_span"]
    obtp = next(c for c in preorder(g["chunks"]) if c["type"] == "OBTP")
    assert obtp["start"] <= s < e <= obtp["end"]
    assert record["text"] != src["text"] and record["noise"]
    for k in ("scenario", "instruction", "landmark", "age", "addressee"):
        assert record[k] == src[k]


def test_every_kind_of_noise_occurs():
    kinds = {}
    for r in NOISY_RECORDS:
        for n in r["noise"]:
            kinds.setdefault(n.split(":")[0], []).append((r, n))
    assert {
        "contraction",
        "typo",
        "misheard",
        "dropped word",
        "missing space",
        "repetition",
        "filler",
        "punctuation dropped",
        "lower case",
        "all caps",
    } <= set(kinds)
    with_typo = {r["id"] for r, _ in kinds["typo"]}
    assert 0 < len(with_typo) < 0.8 * len(NOISY_RECORDS)  # not in every record
    fillers = {n.split(": ")[1] for _, n in kinds["filler"]}
    assert {"um", "uh", "you know", "I think", "like"} <= fillers
    for _, n in kinds["misheard"]:
        heard, said = re.fullmatch(r"misheard: (\S+) -> (.+)", n).groups()
        assert said.lower() in perturb.HOMOPHONES[heard.lower()], n


def test_typos_fall_anywhere_in_a_word_the_first_letter_too():
    typos = [
        re.fullmatch(r"typo: (\w+) -> (\w+)", n).groups()
        for r in NOISY_RECORDS
        for n in r["noise"]
        if n.startswith("typo")
    ]
    assert all(one_edit(good, bad) for good, bad in typos), typos
    assert any(good[0] != bad[0] for good, bad in typos)  # the first letter is not spared
    assert any(len(good) <= 4 for good, _ in typos)  # nor are short words


def test_the_typo_kinds_and_their_determinism():
    import random

    word = "forward"
    seen = {}
    for k in range(400):
        bad = perturb.typo(word, random.Random(k))
        assert one_edit(word, bad), bad
        seen.setdefault(len(bad) - len(word), set()).add(bad)
    assert seen[-1] and seen[1] and seen[0]  # letters dropped, added (doubled), replaced
    assert "orward" in seen[-1]  # the first letter deleted
    assert "ofrward" in seen[0] or any(b[0] != "f" for b in seen[0])
    assert [perturb.typo(word, random.Random(7)) for _ in range(3)] == [
        perturb.typo(word, random.Random(7)) for _ in range(3)
    ]


def one_edit(a, b):
    if len(a) == len(b):
        d = [i for i in range(len(a)) if a[i] != b[i]]
        return len(d) == 1 or (
            len(d) == 2 and d[1] == d[0] + 1 and a[d[0]] == b[d[1]] and a[d[1]] == b[d[0]]
        )
    if abs(len(a) - len(b)) != 1:
        return False
    short, long_ = sorted((a, b), key=len)
    return any(long_[:i] + long_[i + 1 :] == short for i in range(len(long_)))


def test_edits_move_spans_as_the_conventions_say():
    sp = perturb.Spans("go on the table now", [[0, 2], [3, 15]])
    sp.edit(6, 0, "um ")  # a filler between two words of a chunk: inside
    assert sp.spans == [[0, 2], [3, 18]] and sp.text[3:18] == "on um the table"
    sp.edit(3, 0, "uh ")  # a filler where a chunk begins: outside, the chunk moves
    assert sp.spans == [[0, 2], [6, 21]] and sp.text[6:21] == "on um the table"
    sp.edit(2, 0, " like")  # where a chunk ends: outside
    assert sp.spans == [[0, 2], [11, 26]]
    sp.edit(0, 0, "go- ")  # the first copy of a false start, where the chunk begins: outside
    assert sp.text[sp.spans[0][0] : sp.spans[0][1]] == "go" and sp.text.startswith("go- go")
    sp.edit(sp.spans[1][0] + 10, 5, "tabel")  # a misspelling inside a chunk
    assert sp.text[sp.spans[1][0] : sp.spans[1][1]] == "on um the tabel"
    with pytest.raises(ValueError):
        sp.edit(sp.spans[1][0] - 2, 4, "x")  # across a chunk's edge
