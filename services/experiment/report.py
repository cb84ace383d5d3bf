"""The experiment's report: the paper's Tables III-VII with our figures beside the paper's
robot and human figures, plus SPL, as Markdown and CSV (pure: records in, text out).

Path metrics are over successful trials, as in the paper; success rates over all trials.
"""

from __future__ import annotations

import csv
import io
import math
import statistics
from collections.abc import Callable, Iterable
from dataclasses import dataclass

from services.experiment import paper_figures as P
from shared.metrics import spl

LANDMARKS = ("goal", "none", "path")
INSTRUCTIONS = ("how", "where")


@dataclass(frozen=True, kw_only=True)
class Row:
    table: str
    row: str
    column: str
    value: float | str


def _mean_sd(values: list[float]) -> tuple[float, float, int]:
    if not values:
        return math.nan, math.nan, 0
    sd = statistics.stdev(values) if len(values) > 1 else 0.0
    return statistics.fmean(values), sd, len(values)


def _fmt(ms: tuple[float, float] | tuple[float, float, int]) -> str:
    if math.isnan(ms[0]):
        return "-"
    text = f"{ms[0]:.2f} ({ms[1]:.2f})"
    return text + (f" n={ms[2]}" if len(ms) == 3 else "")


def _pct(records: list[dict], pred: Callable[[dict], bool]) -> tuple[float, int, int]:
    sel = [r for r in records if pred(r)]
    ok = sum(bool(r["success"]) for r in sel)
    return (100.0 * ok / len(sel) if sel else math.nan), ok, len(sel)


def build(
    records: list[dict],
    mode: str,
    shortest: dict[tuple[str, str], float],
    wall_s: float | None = None,
) -> tuple[str, list[Row]]:
    """(Markdown, CSV rows) for one run's records (one dict per trials.jsonl line)."""
    rows: list[Row] = []
    md: list[str] = []
    ok = [r for r in records if r["success"]]
    n = len(records)
    sim = sum(r["sim_duration_s"] for r in records)
    md.append(f"# Fetch experiment, {mode} mode\n")
    head = (
        f"{n} trials, {len(ok)} succeeded ({100.0 * len(ok) / max(n, 1):.1f}%); "
        f"{sim:.0f} s simulated"
    )
    if wall_s:
        head += f" in {wall_s:.1f} s of wall time ({sim / wall_s:.0f}x real time)"
    md.append(head + ".\n")

    # Table VII: success
    cols = [
        ("how", lambda r: r["instruction"] == "how"),
        ("where", lambda r: r["instruction"] == "where"),
        ("goal", lambda r: r["landmark"] == "goal"),
        ("path", lambda r: r["landmark"] == "path"),
        ("none", lambda r: r["landmark"] == "none"),
        ("overall", lambda r: True),
        ("frame-ambiguous", lambda r: bool(r.get("frame_ambiguous"))),
    ]
    md.append("## Success rate (%) (paper Table VII)\n")
    md.append("| | " + " | ".join(c for c, _ in cols) + " |")
    md.append("|---" * (len(cols) + 1) + "|")
    md.append(
        "| paper robot | "
        + " | ".join(f"{P.SUCCESS_PCT[c]:.1f}" if c in P.SUCCESS_PCT else "-" for c, _ in cols)
        + " |"
    )
    cells = []
    for c, pred in cols:
        pct, k, m = _pct(records, pred)
        cells.append("-" if not m else f"{pct:.1f} ({k}/{m})")
        rows.append(Row(table="success_pct", row="ours", column=c, value=pct))
    md.append("| ours | " + " | ".join(cells) + " |\n")

    def by(key: str, values: Iterable[str], metric: str, recs: list[dict]):
        out = {v: _mean_sd([r[metric] for r in recs if r[key] == v]) for v in values}
        out["total"] = _mean_sd([r[metric] for r in recs])
        return out

    # Table III: path length by landmark
    ours = by("landmark", LANDMARKS, "path_length_m", ok)
    md.append("## Path length (m), successful trials (paper Table III)\n")
    md.append("| landmark | human | paper robot | ours |\n|---|---|---|---|")
    for lm in (*LANDMARKS, "total"):
        md.append(
            f"| {lm} | {_fmt(P.PATH_LENGTH_M['human'][lm])} | "
            f"{_fmt(P.PATH_LENGTH_M['robot'][lm])} | {_fmt(ours[lm])} |"
        )
        rows += [
            Row(table="path_length_m", row=lm, column="mean", value=ours[lm][0]),
            Row(table="path_length_m", row=lm, column="sd", value=ours[lm][1]),
        ]
    md.append("")

    # Table IV: path length how vs where
    hw = by("instruction", INSTRUCTIONS, "path_length_m", ok)
    md.append("## Path length (m), how vs where (paper Table IV)\n")
    md.append("| instruction | paper (both groups) | ours |\n|---|---|---|")
    for i in INSTRUCTIONS:
        md.append(f"| {i} | {_fmt(P.PATH_LENGTH_HOW_WHERE_M[i])} | {_fmt(hw[i])} |")
        rows.append(Row(table="path_length_how_where_m", row=i, column="mean", value=hw[i][0]))
    md.append("")

    # Table V: spin by landmark
    spin = by("landmark", LANDMARKS, "spin_pct", ok)
    md.append("## Spin time (%), successful trials (paper Table V)\n")
    md.append("| landmark | human | paper robot | ours |\n|---|---|---|---|")
    for lm in (*LANDMARKS, "total"):
        md.append(
            f"| {lm} | {_fmt(P.SPIN_PCT['human'][lm])} | "
            f"{_fmt(P.SPIN_PCT['robot'][lm])} | {_fmt(spin[lm])} |"
        )
        rows.append(Row(table="spin_pct", row=lm, column="mean", value=spin[lm][0]))
    md.append("")

    # Table VI: stop by instruction
    stop = by("instruction", INSTRUCTIONS, "stop_pct", ok)
    md.append("## Stop time (%), successful trials (paper Table VI)\n")
    md.append("| instruction | human | paper robot | ours |\n|---|---|---|---|")
    for i in INSTRUCTIONS:
        md.append(
            f"| {i} | {_fmt(P.STOP_PCT['human'][i])} | {_fmt(P.STOP_PCT['robot'][i])} "
            f"| {_fmt(stop[i])} |"
        )
        rows.append(Row(table="stop_pct", row=i, column="mean", value=stop[i][0]))
    md.append("")

    # SPL
    md.append("## Success weighted by path length (SPL)\n")
    md.append(
        "SPL = mean of S_i l_i / max(p_i, l_i), l_i the shortest collision-free path "
        "from the start to a pose that perceives the target (computed from the world).\n"
    )
    md.append("| | " + " | ".join(c for c, _ in cols[:6]) + " |")
    md.append("|---" * 7 + "|")
    cells = []
    for c, pred in cols[:6]:
        sel = [r for r in records if pred(r)]
        value = (
            spl(
                [bool(r["success"]) for r in sel],
                [shortest[(r["world"], r["scenario"])] for r in sel],
                [r["path_length_m"] for r in sel],
            )
            if sel
            else math.nan
        )
        cells.append("-" if math.isnan(value) else f"{value:.3f}")
        rows.append(Row(table="spl", row="ours", column=c, value=value))
    md.append("| ours | " + " | ".join(cells) + " |\n")

    # failures
    fails = [r for r in records if not r["success"]]
    md.append(f"## Failures ({len(fails)})\n")
    if fails:
        md.append("| id | status | chose | message | text |\n|---|---|---|---|---|")
        for r in fails:
            md.append(
                f"| {r['id']} | {r['status']} | {r.get('target_furniture') or '-'} | "
                f"{r['message']} | {r['text']} |"
            )
    else:
        md.append("None.")
    return "\n".join(md) + "\n", rows


def to_csv(rows: list[Row]) -> str:
    buf = io.StringIO()
    w = csv.writer(buf)
    w.writerow(["table", "row", "column", "value"])
    for r in rows:
        w.writerow(
            [
                r.table,
                r.row,
                r.column,
                "" if isinstance(r.value, float) and math.isnan(r.value) else r.value,
            ]
        )
    return buf.getvalue()
