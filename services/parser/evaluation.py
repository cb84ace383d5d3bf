"""How well the chunker reproduces the gold chunk trees: ``python -m services.parser.evaluation``.

Sets (from the repository, ``scenarios/corpus/``): the template corpus, the paper's examples
and the noisy corpus, each on its texts and on its withheld texts (the object replaced by
"the target", as in the paper's robot runs). Every text is chunked with
``chunk_text(text, Names.from_world(load_world()))``.

Metrics (micro-averaged over a set; trees are flattened to (type, start, end) triples):

- chunk precision P = TP / predicted, recall R = TP / gold, F1 = 2PR / (P + R), where a
  predicted chunk is a true positive when a gold chunk has the same type and exactly the same
  character span (multiset matching). With nothing predicted and nothing gold, P = R = 1;
  otherwise an undefined ratio (nothing predicted, or nothing gold) counts 0.
- tree accuracy = share of records whose predicted tree has the same multiset of
  (type, start, end) and the same parent-child edges as the gold tree.

Errors are classified per gold chunk: ``type`` (a predicted chunk has the exact span but
another type), ``boundary`` (same type, overlapping but different span), ``missing``
(nothing overlaps); predicted chunks overlapping no gold chunk are ``spurious``; a record
whose chunks all match but whose edges differ is a ``nesting`` error.

Output: a Markdown table per set (and per how/where x landmark condition for the corpus, per
kind of noise for the noisy corpus), the most common error patterns, and the worst records
with predicted vs gold chunks; ``--json FILE`` writes the figures.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections import Counter
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from scenarios.corpus.records import CORPUS, NOISY, PAPER, read_jsonl
from services.parser.chunker import chunk_text
from services.parser.vocabulary import Names
from shared.schema import Chunk
from shared.world import load_world

Node = tuple[str, int, int]  # (type, start, end)
Edge = tuple[Node, Node]  # (parent, child)


# --- trees -----------------------------------------------------------------------------------


def _get(c: Any, key: str) -> Any:
    return c[key] if isinstance(c, dict) else getattr(c, key)


def flatten(chunks: Iterable[Any]) -> list[Node]:
    """(type, start, end) of every chunk, pre-order; chunks are dicts or ``Chunk``s."""
    out: list[Node] = []
    for c in chunks:
        out.append((_get(c, "type"), _get(c, "start"), _get(c, "end")))
        out.extend(flatten(_get(c, "children")))
    return out


def edges(chunks: Iterable[Any], parent: Node | None = None) -> list[Edge]:
    out: list[Edge] = []
    for c in chunks:
        node = (_get(c, "type"), _get(c, "start"), _get(c, "end"))
        if parent is not None:
            out.append((parent, node))
        out.extend(edges(_get(c, "children"), node))
    return out


def texts(chunks: Iterable[Any], depth: int = 0) -> list[tuple[int, str, str]]:
    out = []
    for c in chunks:
        out.append((depth, _get(c, "type"), _get(c, "text")))
        out.extend(texts(_get(c, "children"), depth + 1))
    return out


# --- metrics ---------------------------------------------------------------------------------


def chunk_counts(pred: list[Node], gold: list[Node]) -> tuple[int, int, int]:
    """(true positives, predicted, gold): exact type-and-span matches, as multisets."""
    tp = sum((Counter(pred) & Counter(gold)).values())
    return tp, len(pred), len(gold)


def prf(tp: int, n_pred: int, n_gold: int) -> tuple[float, float, float]:
    """Precision, recall, F1; an empty prediction of an empty gold is perfect."""
    p = tp / n_pred if n_pred else (1.0 if n_gold == 0 else 0.0)
    r = tp / n_gold if n_gold else (1.0 if n_pred == 0 else 0.0)
    f = 2 * p * r / (p + r) if p + r else 0.0
    return p, r, f


def tree_equal(pred: Iterable[Any], gold: Iterable[Any]) -> bool:
    """Same multiset of (type, start, end) and the same parent-child edges."""
    pred, gold = list(pred), list(gold)
    return Counter(flatten(pred)) == Counter(flatten(gold)) and Counter(edges(pred)) == Counter(
        edges(gold)
    )


def _overlap(a: Node, b: Node) -> bool:
    return a[1] < b[2] and b[1] < a[2]


@dataclass(frozen=True, kw_only=True)
class ErrorPattern:
    kind: str  # type, boundary, missing, spurious, nesting
    detail: str  # "FURTP->FURRP", "FURTP: starts late", ...
    gold: str = ""
    pred: str = ""


def classify_errors(pred: list[Any], gold: list[Any], text: str) -> list[ErrorPattern]:
    """The error patterns of one record (see the module docstring)."""
    p_nodes, g_nodes = flatten(pred), flatten(gold)
    unmatched_p = Counter(p_nodes) - Counter(g_nodes)
    unmatched_g = Counter(g_nodes) - Counter(p_nodes)
    out: list[ErrorPattern] = []
    used: Counter[Node] = Counter()
    for g in sorted(unmatched_g.elements(), key=lambda n: n[1]):
        same_span = [
            p
            for p in unmatched_p.elements()
            if (p[1], p[2]) == (g[1], g[2]) and used[p] < unmatched_p[p]
        ]
        if same_span:
            p = same_span[0]
            used[p] += 1
            gold, pred = text[g[1] : g[2]], text[p[1] : p[2]]
            out.append(ErrorPattern(kind="type", detail=f"{g[0]}->{p[0]}", gold=gold, pred=pred))
            continue
        near = [
            p
            for p in unmatched_p.elements()
            if p[0] == g[0] and _overlap(p, g) and used[p] < unmatched_p[p]
        ]
        if near:
            p = near[0]
            used[p] += 1
            how = []
            if p[1] != g[1]:
                how.append("starts early" if p[1] < g[1] else "starts late")
            if p[2] != g[2]:
                how.append("ends early" if p[2] < g[2] else "ends late")
            detail, gold, pred = f"{g[0]}: {', '.join(how)}", text[g[1] : g[2]], text[p[1] : p[2]]
            out.append(ErrorPattern(kind="boundary", detail=detail, gold=gold, pred=pred))
            continue
        over = [p for p in unmatched_p.elements() if _overlap(p, g)]
        detail = (
            f"{g[0]} (overlapped by {'/'.join(sorted({p[0] for p in over}))})" if over else g[0]
        )
        out.append(
            ErrorPattern(
                kind="missing",
                detail=detail,
                gold=text[g[1] : g[2]],
                pred=" | ".join(text[p[1] : p[2]] for p in over),
            )
        )
    for p in (unmatched_p - used).elements():
        if not any(_overlap(p, g) for g in g_nodes):
            out.append(ErrorPattern(kind="spurious", detail=p[0], gold="", pred=text[p[1] : p[2]]))
    if not unmatched_g and not unmatched_p and Counter(edges(pred)) != Counter(edges(gold)):
        out.append(ErrorPattern(kind="nesting", detail="same chunks, other parents"))
    return out


# --- evaluation ------------------------------------------------------------------------------


@dataclass(frozen=True, kw_only=True)
class RecordResult:
    id: str
    text: str
    tp: int
    n_pred: int
    n_gold: int
    tree_ok: bool
    pred: list[Chunk]
    gold: list[dict[str, Any]]
    errors: list[ErrorPattern]
    tags: dict[str, Any] = field(default_factory=dict)

    @property
    def f1(self) -> float:
        return prf(self.tp, self.n_pred, self.n_gold)[2]


@dataclass(frozen=True, kw_only=True)
class Figures:
    records: int
    gold: int
    predicted: int
    tp: int
    precision: float
    recall: float
    f1: float
    tree_accuracy: float

    @classmethod
    def of(cls, results: list[RecordResult]) -> Figures:
        tp = sum(r.tp for r in results)
        n_pred = sum(r.n_pred for r in results)
        n_gold = sum(r.n_gold for r in results)
        p, rc, f = prf(tp, n_pred, n_gold)
        acc = sum(r.tree_ok for r in results) / len(results) if results else 0.0
        return cls(
            records=len(results),
            gold=n_gold,
            predicted=n_pred,
            tp=tp,
            precision=p,
            recall=rc,
            f1=f,
            tree_accuracy=acc,
        )


def evaluate_record(record: dict[str, Any], names: Names, withheld: bool = False) -> RecordResult:
    text = record["withheld"] if withheld else record["text"]
    gold = record["gold"]["withheld_chunks" if withheld else "chunks"]
    pred = chunk_text(text, names).chunks
    tp, n_pred, n_gold = chunk_counts(flatten(pred), flatten(gold))
    tags = {k: record.get(k) for k in ("instruction", "landmark", "age", "addressee")}
    tags["noise"] = sorted({n.split(":")[0] for n in record.get("noise", [])})
    return RecordResult(
        id=record["id"],
        text=text,
        tp=tp,
        n_pred=n_pred,
        n_gold=n_gold,
        tree_ok=tree_equal(pred, gold),
        pred=pred,
        gold=gold,
        errors=classify_errors(pred, gold, text),
        tags=tags,
    )


def evaluate_set(
    records: list[dict[str, Any]], names: Names, withheld: bool = False
) -> list[RecordResult]:
    return [evaluate_record(r, names, withheld) for r in records]


def group(
    results: list[RecordResult], key: Callable[[RecordResult], Iterable[str]]
) -> dict[str, Figures]:
    groups: dict[str, list[RecordResult]] = {}
    for r in results:
        for k in key(r):
            groups.setdefault(k, []).append(r)
    return {k: Figures.of(v) for k, v in sorted(groups.items())}


def error_summary(results: list[RecordResult], top: int = 12) -> list[dict[str, Any]]:
    counts: Counter[tuple[str, str]] = Counter()
    example: dict[tuple[str, str], ErrorPattern] = {}
    for r in results:
        for e in r.errors:
            counts[(e.kind, e.detail)] += 1
            example.setdefault((e.kind, e.detail), e)
    return [
        {
            "kind": k,
            "detail": d,
            "count": n,
            "gold": example[(k, d)].gold,
            "pred": example[(k, d)].pred,
        }
        for (k, d), n in counts.most_common(top)
    ]


SETS = (("corpus", CORPUS), ("paper", PAPER), ("noisy", NOISY))


def run(worst: int = 10) -> tuple[dict[str, Any], str]:
    """All figures (for ``--json``) and the Markdown report."""
    names = Names.from_world(load_world())
    figures: dict[str, Any] = {}
    md: list[str] = [
        "# Chunker evaluation",
        "",
        "A chunk counts when its type and exact span match the gold; tree accuracy "
        "needs the same chunks and the same parents.",
        "",
        "| set | records | gold | predicted | P | R | F1 | tree acc |",
        "|---|---:|---:|---:|---:|---:|---:|---:|",
    ]
    details: list[str] = []
    for name, path in SETS:
        records = read_jsonl(path)
        for withheld in (False, True):
            label = name + (" (withheld)" if withheld else "")
            res = evaluate_set(records, names, withheld)
            f = Figures.of(res)
            entry: dict[str, Any] = {"overall": vars(f), "errors": error_summary(res)}
            md.append(_row(label, f))
            if name == "corpus":
                entry["by_condition"] = {
                    k: vars(v)
                    for k, v in group(
                        res, lambda r: [f"{r.tags['instruction']}/{r.tags['landmark']}"]
                    ).items()
                }
                entry["by_addressee"] = {
                    k: vars(v) for k, v in group(res, lambda r: [r.tags["addressee"]]).items()
                }
            if name == "noisy":
                entry["by_noise"] = {
                    k: vars(v) for k, v in group(res, lambda r: r.tags["noise"]).items()
                }
            entry["worst"] = [_worst(r) for r in _worst_of(res, worst)]
            figures[label] = entry
            details += _details(label, entry, res, worst)
    return figures, "\n".join(md + [""] + details)


def _row(label: str, f: Figures) -> str:
    return (
        f"| {label} | {f.records} | {f.gold} | {f.predicted} | {f.precision:.3f} | "
        f"{f.recall:.3f} | {f.f1:.3f} | {f.tree_accuracy:.3f} |"
    )


def _worst_of(res: list[RecordResult], n: int) -> list[RecordResult]:
    return sorted(res, key=lambda r: (r.f1, r.tree_ok, r.id))[:n]


def _worst(r: RecordResult) -> dict[str, Any]:
    return {
        "id": r.id,
        "text": r.text,
        "f1": round(r.f1, 3),
        "tree_ok": r.tree_ok,
        "pred": [list(t) for t in texts(r.pred)],
        "gold": [list(t) for t in texts(r.gold)],
    }


def _details(label: str, entry: dict[str, Any], res: list[RecordResult], worst: int) -> list[str]:
    out = [f"## {label}", ""]
    for key, title in (
        ("by_condition", "instruction/landmark"),
        ("by_addressee", "addressee"),
        ("by_noise", "records with noise"),
    ):
        if key in entry:
            out += [
                f"| {title} | records | gold | predicted | P | R | F1 | tree acc |",
                "|---|---:|---:|---:|---:|---:|---:|---:|",
            ]
            out += [_row(k, Figures(**v)) for k, v in entry[key].items()] + [""]
    out += [
        "Most common errors:",
        "",
        "| kind | pattern | count | example gold | predicted |",
        "|---|---|---:|---|---|",
    ]
    out += [
        f"| {e['kind']} | {e['detail']} | {e['count']} | {e['gold']} | {e['pred']} |"
        for e in entry["errors"]
    ]
    out += ["", f"Worst {worst}:", ""]
    for r in _worst_of(res, worst):
        out.append(f"- `{r.id}` F1 {r.f1:.2f}{'' if r.tree_ok else ', tree wrong'}: {r.text}")
        out.append("  - predicted: " + _fmt(texts(r.pred)))
        out.append("  - gold:      " + _fmt(texts(r.gold)))
    return out + [""]


def _fmt(items: list[tuple[int, str, str]]) -> str:
    return "; ".join(f'{">" * d}{t} "{x}"' for d, t, x in items) or "(none)"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(
        prog="python -m services.parser.evaluation", description=__doc__.splitlines()[0]
    )
    ap.add_argument("--json", type=Path, help="write the figures to this JSON file")
    ap.add_argument("--worst", type=int, default=10, help="worst records listed per set")
    args = ap.parse_args(argv)
    figures, report = run(args.worst)
    print(report)
    if args.json:
        args.json.write_text(json.dumps(figures, indent=2) + "\n", encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
