"""Noisy variants of the template corpus, in the style of typed and transcribed speech.

``python -m scenarios.corpus.perturb`` reads ``fetch_corpus.jsonl`` and writes
``fetch_corpus_noisy.jsonl``: one variant per record (id suffix ``-noisy``, ``source_id`` the
clean record), the same schema, and ``noise`` listing what was done. Deterministic: each
record's noise comes from ``random.Random`` seeded with the seed and the record id.

The noise (each with its own probability; every record gets at least one kind; the words
it draws on are in ``noise_words.yaml``):

- **speech recognition**: a word heard as another that sounds the same or nearly so
  ("to" -> "too"/"two", "right" -> "write", "couch" -> "coach"), and short words dropped
  ("go down hall", "take right");
- **typing**: typos at any position of any word of three letters or more, the first letter
  included (a neighbouring key, a letter dropped, doubled, two letters swapped, a letter
  inserted), one or two per record in about half of them; a missing space between two
  words ("thetable");
- **speech**: contractions ("you will" -> "you'll", "the fork is" -> "the fork's"),
  repeated words and false starts ("the, the table", "go- go forward"), fillers ("um",
  "uh", "you know", "I think", "like");
- **transcript form**: dropped punctuation, lower case, and a few in ALL CAPS.

The gold follows the text: every edit moves the spans after it. Noise inserted between two
words of a chunk lies inside its span ("on the, the table", "on um the table"); noise
inserted where a chunk begins or ends lies outside it, be it a filler ("um, the fork is in")
or the abandoned first copy of a false start ("go- go forward": the move is "go forward").
A word dropped, respelt or misheard inside a chunk changes the chunk's text and length; no
edit joins or splits words across a chunk's edge. The withheld text is the noisy text with
the (noisy) object phrase replaced by "the target".
"""

from __future__ import annotations

import argparse
import random
import re
import sys
from copy import deepcopy
from pathlib import Path
from typing import Any

from scenarios.corpus.records import (
    CORPUS,
    NOISY,
    preorder,
    read_jsonl,
    read_word_file,
    write_jsonl,
)

SEED = "fetch-noise/2"
WORDS_FILE = Path(__file__).resolve().parent / "noise_words.yaml"


def load_words(path: Path = WORDS_FILE) -> dict[str, Any]:
    return read_word_file(path, "fetch-corpus-noise/1")


WORDS = load_words()
FILLERS: list[str] = WORDS["fillers"]
REPEATABLE = set(WORDS["repeatable"])
CONTRACTIONS: list[tuple[str, str]] = [tuple(c) for c in WORDS["contractions"]]
HOMOPHONES: dict[str, list[str]] = {str(k): v for k, v in WORDS["homophones"].items()}
DROPPABLE = set(WORDS["droppable"])
KEYBOARD_NEIGHBOURS: dict[str, str] = WORDS["keyboard_neighbours"]
TYPO_KINDS = ("neighbour", "drop", "double", "swap", "insert")
_WORD = re.compile(r"[A-Za-z]+(?:'[A-Za-z]+)?")


class Spans:
    """A text and the spans into it (chunks and the object phrase), kept right under edits."""

    def __init__(self, text: str, spans: list[list[int]]) -> None:
        self.text = text
        self.spans = spans  # each [start, end], edited in place

    def edit(self, pos: int, length: int, new: str) -> None:
        """Replace ``text[pos:pos + length]`` by ``new``.

        An insertion where a span starts or ends lands outside it; one strictly inside
        lands inside. An edit must not straddle a span's edge.
        """
        delta = len(new) - length
        for sp in self.spans:
            s, e = sp
            if pos + length <= s:
                sp[:] = [s + delta, e + delta]
            elif pos >= e:
                continue
            elif s <= pos and pos + length <= e:
                sp[1] = e + delta
            else:
                raise ValueError(f"edit {pos}:{pos + length} straddles span {s}:{e}")
        self.text = self.text[:pos] + new + self.text[pos + length :]

    def inside_any(self, pos: int, length: int) -> bool:
        return any(s <= pos and pos + length <= e for s, e in self.spans)

    def straddles(self, pos: int, length: int) -> bool:
        return any(pos < s < pos + length or pos < e < pos + length for s, e in self.spans)


def _words(text: str) -> list[re.Match[str]]:
    return list(_WORD.finditer(text))


def _case_like(model: str, new: str) -> str:
    if model.isupper() and len(model) > 1:
        return new.upper()
    if model[:1].isupper():
        return new[:1].upper() + new[1:]
    return new


def typo(word: str, rng: random.Random) -> str:
    """One typing slip anywhere in ``word``, the first letter included."""
    i = rng.randrange(len(word))
    kind = rng.choice(TYPO_KINDS)
    c = word[i]
    near = KEYBOARD_NEIGHBOURS.get(c.lower(), "e")
    if kind == "drop":
        return word[:i] + word[i + 1 :]
    if kind == "double":
        return word[:i] + c + word[i:]
    if kind == "swap":
        j = i + 1 if i + 1 < len(word) else i - 1
        a, b = sorted((i, j))
        if word[a] != word[b]:
            return word[:a] + word[b] + word[a] + word[b + 1 :]
        kind = "neighbour"
    sub = rng.choice(near)
    sub = sub.upper() if c.isupper() else sub
    if kind == "insert":
        return word[:i] + sub + word[i:]
    return word[:i] + sub + word[i + 1 :]


def perturb_record(record: dict[str, Any], seed: str = SEED) -> dict[str, Any]:
    """One noisy variant of a clean corpus record (the input is not modified)."""
    rng = random.Random(f"{seed}|{record['id']}")
    gold = deepcopy(record["gold"])
    chunks = list(preorder(gold["chunks"]))
    obj = list(gold["object_span"])
    sp = Spans(record["text"], [[c["start"], c["end"]] for c in chunks] + [obj])
    noise: list[str] = []
    while not noise:  # at least one kind of noise per record
        _apply_noise(sp, rng, noise, obj)
    # the withheld text: the noisy object phrase becomes "the target", in the text's case
    phrase = sp.text[obj[0] : obj[1]]
    target = (
        "THE TARGET"
        if phrase.isupper()
        else ("The target" if phrase[:1].isupper() else "the target")
    )
    wsp = Spans(sp.text, [list(s) for s in sp.spans])
    wsp.edit(obj[0], obj[1] - obj[0], target)
    for c, (s, e) in zip(chunks, sp.spans, strict=False):
        c.update(start=s, end=e, text=sp.text[s:e])
    wchunks = deepcopy(gold["chunks"])
    for c, (s, e) in zip(preorder(wchunks), wsp.spans, strict=False):
        c.update(start=s, end=e, text=wsp.text[s:e])
    gold["withheld_chunks"] = wchunks
    gold["object_span"] = obj
    for m, c in zip(gold["meaning"], preorder(gold["chunks"]), strict=True):
        m["phrase"] = c["text"]
    out = {k: v for k, v in record.items() if k not in ("gold", "duplicates")}
    out.update(
        id=record["id"] + "-noisy",
        text=sp.text,
        withheld=wsp.text,
        gold=gold,
        source_id=record["id"],
        noise=noise,
    )
    return out


def _contractions(sp: Spans, rng: random.Random, noise: list[str], obj: list[int]) -> None:
    for pattern, short in CONTRACTIONS:
        for m in reversed(list(re.finditer(pattern, sp.text))):
            if rng.random() < 0.7 and not sp.straddles(m.start(), m.end() - m.start()):
                sp.edit(m.start(), m.end() - m.start(), short)
                noise.append(f"contraction: {m.group(0)} -> {short}")
    m = re.match(r" is\b", sp.text[obj[1] :])
    if m and rng.random() < 0.5 and not sp.straddles(obj[1], 3):
        sp.edit(obj[1], 3, "'s")
        noise.append("contraction: <object> is -> <object>'s")


def _misheard(sp: Spans, rng: random.Random, noise: list[str]) -> None:
    """Speech recognition: homophones and near-homophones, and short words dropped."""
    heard = 0
    for w in reversed(_words(sp.text)):
        options = HOMOPHONES.get(w.group(0).lower())
        if options and heard < 2 and rng.random() < 0.045:
            new = _case_like(w.group(0), rng.choice(options))
            sp.edit(w.start(), len(w.group(0)), new)
            noise.append(f"misheard: {w.group(0)} -> {new}")
            heard += 1
    if rng.random() < 0.3:
        cands = []
        for w in _words(sp.text):
            pos, n = w.start(), len(w.group(0)) + 1  # the word and the space after it
            if (
                w.group(0).lower() in DROPPABLE
                and sp.text[pos + n - 1 : pos + n] == " "
                and not sp.straddles(pos, n)
                and not any(pos <= s and e <= pos + n for s, e in sp.spans)
            ):
                cands.append(w)
        if cands:
            w = rng.choice(cands)
            sp.edit(w.start(), len(w.group(0)) + 1, "")
            noise.append(f"dropped word: {w.group(0)}")


def _typed(sp: Spans, rng: random.Random, noise: list[str]) -> None:
    """Typing: typos anywhere in a word, and a missing space."""
    n = 0 if rng.random() < 0.5 else (2 if rng.random() < 0.25 else 1)
    for _ in range(n):
        cands = [w for w in _words(sp.text) if len(w.group(0)) >= 3 and w.group(0).isalpha()]
        if not cands:
            break
        w = rng.choice(cands)
        bad = typo(w.group(0), rng)
        sp.edit(w.start(), len(w.group(0)), bad)
        noise.append(f"typo: {w.group(0)} -> {bad}")
    if rng.random() < 0.2:
        cands = []
        ws = _words(sp.text)
        for a, b in zip(ws, ws[1:], strict=False):
            pos = a.end()
            if b.start() != pos + 1 or sp.text[pos] != " ":
                continue
            inside = any(s < pos and pos + 1 < e for s, e in sp.spans)
            at_edge = any(s in (pos, pos + 1) or e in (pos, pos + 1) for s, e in sp.spans)
            if inside or not at_edge:
                cands.append((a, b))
        if cands:
            a, b = rng.choice(cands)
            sp.edit(a.end(), 1, "")
            noise.append(f"missing space: {a.group(0)} {b.group(0)}")


def _apply_noise(sp: Spans, rng: random.Random, noise: list[str], obj: list[int]) -> None:
    _contractions(sp, rng, noise, obj)
    _misheard(sp, rng, noise)
    _typed(sp, rng, noise)
    # repeated words and false starts
    if rng.random() < 0.4:
        cands = [w for w in _words(sp.text) if w.group(0).lower() in REPEATABLE]
        if cands:
            w = rng.choice(cands)
            rep = w.group(0) + rng.choice([", ", "- ", " ", " - "])
            sp.edit(w.start(), 0, rep)
            noise.append(f"repetition: {rep.strip()} {w.group(0)}")
    # fillers: before a word, inside a chunk or between chunks
    for _ in range(rng.choice([0, 0, 1, 1, 2])):
        w = rng.choice(_words(sp.text))
        filler = rng.choice(FILLERS)
        sp.edit(w.start(), 0, filler + " ")
        noise.append(f"filler: {filler.strip(',')}")
    # punctuation: all dropped, or the commas only
    r = rng.random()
    if r < 0.45 or (r < 0.6 and "," in sp.text):
        marks = ".,;!?" if r < 0.45 else ","
        for m in reversed(list(re.finditer(r"\s*[" + re.escape(marks) + r"]", sp.text))):
            if not sp.inside_any(m.start(), m.end() - m.start()):
                sp.edit(m.start(), m.end() - m.start(), "")
        noise.append("punctuation dropped" if r < 0.45 else "commas dropped")
    # case: lower case for most transcripts, a few in capitals
    r = rng.random()
    if r < 0.06:
        sp.text = sp.text.upper()
        noise.append("all caps")
    elif r < 0.6:
        sp.text = sp.text.lower()
        noise.append("lower case")


def perturb(records: list[dict[str, Any]], seed: str = SEED) -> list[dict[str, Any]]:
    return [perturb_record(r, seed) for r in records]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(
        prog="python -m scenarios.corpus.perturb", description=__doc__.splitlines()[0]
    )
    ap.add_argument("--corpus", type=Path, default=CORPUS, help="clean corpus to read")
    ap.add_argument("--out", type=Path, default=NOISY, help="noisy JSONL file to write")
    ap.add_argument("--seed", default=SEED)
    ap.add_argument("--quiet", action="store_true")
    args = ap.parse_args(argv)
    records = perturb(read_jsonl(args.corpus), args.seed)
    write_jsonl(args.out, records)
    if not args.quiet:
        kinds: dict[str, int] = {}
        for r in records:
            for k in {n.split(":")[0] for n in r["noise"]}:
                kinds[k] = kinds.get(k, 0) + 1
        print(
            f"wrote {args.out}: {len(records)} noisy records; records with "
            + ", ".join(f"{k} {n}" for k, n in sorted(kinds.items())),
            file=sys.stderr,
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
