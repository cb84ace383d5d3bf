"""``python -m services.experiment.homes_eval`` (``make eval-homes``): whole fetches in many
homes, on the in-memory bus and through the real mesh, in paper and verified mode.

For every world file of ``--homes`` (folders joined with ``:``), the template corpus of that
home is generated (``scenarios.corpus.generate --homes``, into ``OUT/corpora``; ``--corpus-dir``
uses description files already written instead) and fetched in that home; ``--limit N``
takes about N descriptions per home, evenly spread. Per bus and mode,
``OUT/<bus>/<mode>/trials.jsonl`` holds the records; ``OUT/report.md`` has success, SPL,
path length and spin per home and overall, every failure with its reason, and whether the
two buses gave identical records; ``OUT/success_per_home.png`` plots success per home.
"""

from __future__ import annotations

import argparse
import json
import math
import subprocess
import sys
from collections import defaultdict
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from services.experiment.parity import comparable  # noqa: E402
from services.experiment.shortest import shortest_to_view_m  # noqa: E402
from shared.worlds import Worlds  # noqa: E402

REPO = Path(__file__).resolve().parents[2]
DEFAULT_HOMES = "scenarios/homes:scenarios/homes/generated"
MODES = ("paper", "verified")


def gather(homes: str, corpus_dir: Path, out: Path, limit: int) -> tuple[Path, list[str]]:
    """One JSONL of every home's descriptions (``world`` set); the homes included."""
    worlds = Worlds(homes=homes)
    lines, names = [], []
    for wid in worlds.ids():
        f = corpus_dir / f"{wid}.jsonl"
        if wid == worlds.default or not f.exists():
            continue
        rows = [json.loads(x) for x in f.read_text(encoding="utf-8").splitlines() if x.strip()]
        if limit:
            rows = rows[:: max(1, math.ceil(len(rows) / limit))]
        for r in rows:
            r["world"], r["id"] = wid, f"{wid}/{r['id']}"
            lines.append(json.dumps(r))
        names.append(wid)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return out, names


def generate_corpora(homes: str, out: Path) -> Path:
    """The template corpus of every home of ``homes``, one file each, in ``out``."""
    for folder in homes.split(":"):
        cmd = [sys.executable, "-m", "scenarios.corpus.generate", "--homes", folder]
        done = subprocess.run([*cmd, "--out", str(out)], cwd=REPO, text=True, capture_output=True)
        print(done.stdout.strip())
        if done.returncode != 0:
            raise SystemExit(f"corpus generation failed for {folder}:\n{done.stderr[-3000:]}")
    return out


def run_bus(corpus: Path, homes: str, out: Path, in_process: bool, robots: int) -> None:
    cmd = [sys.executable, "-m", "services.experiment", "--corpus", str(corpus)]
    cmd += ["--homes", homes, "--mode", "both", "--out", str(out), "--no-progress"]
    cmd += ["--in-process"] if in_process else ["--robots", str(robots)]
    done = subprocess.run(cmd, cwd=REPO, text=True, capture_output=True)
    print(done.stdout.strip())
    if done.returncode not in (0, 1):
        raise SystemExit(f"{' '.join(cmd)} failed:\n{done.stderr[-3000:]}")


def load(path: Path) -> list[dict]:
    return [json.loads(x) for x in path.read_text(encoding="utf-8").splitlines() if x.strip()]


def spl(rows: list[dict], shortest: dict) -> float:
    vals = []
    for r in rows:
        best = shortest[(r["world"], r["scenario"])]
        ok = r["success"] and math.isfinite(best)
        vals.append(best / max(r["path_length_m"], best) if ok else 0.0)
    return sum(vals) / len(vals) if vals else 0.0


def summary(rows: list[dict], shortest: dict) -> str:
    ok = [r for r in rows if r["success"]]
    path = sum(r["path_length_m"] for r in ok) / len(ok) if ok else float("nan")
    spin = sum(r["spin_pct"] for r in ok) / len(ok) if ok else float("nan")
    share = 100.0 * len(ok) / len(rows) if rows else 0.0
    return (
        f"{len(ok)}/{len(rows)} | {share:.1f} | {spl(rows, shortest):.3f} | {path:.2f} | {spin:.1f}"
    )


def report(out: Path, homes: str, names: list[str], buses: list[str]) -> str:
    worlds = Worlds(homes=homes)
    md = ["# Whole fetches in many homes", ""]
    plot: dict[str, dict[str, float]] = {}
    for bus in buses:
        for mode in MODES:
            rows = load(out / bus / mode / "trials.jsonl")
            shortest = {
                (r["world"], r["scenario"]): shortest_to_view_m(
                    worlds.get(r["world"]), r["scenario"]
                )
                for r in rows
            }
            by_home = defaultdict(list)
            for r in rows:
                by_home[r["world"]].append(r)
            md += [f"## {bus}, {mode} mode", ""]
            md += ["| home | succeeded | success % | SPL | path m (successes) | spin % |"]
            md += ["|---|---|---|---|---|---|"]
            for home in names:
                md.append(f"| {home} | {summary(by_home[home], shortest)} |")
                ok = by_home[home]
                plot.setdefault(f"{bus} {mode}", {})[home] = (
                    100.0 * sum(r["success"] for r in ok) / len(ok) if ok else 0.0
                )
            md.append(f"| **all** | {summary(rows, shortest)} |")
            md += ["", "Failures:", ""]
            md += [
                f"- `{r['world']}` {r['id']}: {r['status']}: {r['message']}"
                for r in rows
                if not r["success"]
            ] or ["- none"]
            md.append("")
    if len(buses) == 2:
        for mode in MODES:
            a, b = (
                {r["id"]: comparable(r) for r in load(p)}
                for p in (out / bus / mode / "trials.jsonl" for bus in buses)
            )
            differ = sorted(i for i in a if a[i] != b.get(i))
            md.append(
                f"Parity, {mode} mode: {len(a) - len(differ)}/{len(a)} records identical on the "
                "two buses" + (f" (differ: {', '.join(differ[:10])})" if differ else "")
            )
    _plot(plot, names, out / "success_per_home.png")
    return "\n".join(md) + "\n"


def _plot(series: dict[str, dict[str, float]], names: list[str], path: Path) -> None:
    fig, ax = plt.subplots(figsize=(max(8, 0.45 * len(names)), 4))
    width = 0.8 / max(1, len(series))
    for i, (label, vals) in enumerate(series.items()):
        xs = [k + i * width for k in range(len(names))]
        ax.bar(xs, [vals.get(n, 0.0) for n in names], width, label=label)
    ax.set_xticks([k + 0.4 - width / 2 for k in range(len(names))], names, rotation=70, fontsize=7)
    ax.set_ylabel("success %")
    ax.set_ylim(0, 105)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def from_file(path: Path, out: Path) -> tuple[Path, list[str]]:
    """A description file whose records name their homes (``world``)."""
    rows = load(path)
    names = sorted({r["world"] for r in rows})
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text("\n".join(json.dumps(r) for r in rows) + "\n", encoding="utf-8")
    return out, names


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(
        prog="python -m services.experiment.homes_eval", description=__doc__
    )
    p.add_argument("--homes", default=DEFAULT_HOMES)
    p.add_argument(
        "--corpus-dir", type=Path, default=None, help="use these corpora (default: generate)"
    )
    p.add_argument("--out", type=Path, default=Path("results/homes"))
    p.add_argument("--limit", type=int, default=0, help="at most about this many per home")
    p.add_argument("--robots", type=int, default=2, help="robots at once through the mesh")
    p.add_argument("--no-mesh", action="store_true", help="only the in-memory bus")
    p.add_argument(
        "--descriptions", type=Path, default=None, help="one JSONL naming its homes instead"
    )
    args = p.parse_args(argv)
    target = args.out / "descriptions.jsonl"
    if args.descriptions:
        corpus, names = from_file(args.descriptions, target)
    else:
        corpora = args.corpus_dir or generate_corpora(args.homes, args.out / "corpora")
        corpus, names = gather(args.homes, corpora, target, args.limit)
    if not names:
        print(f"error: no description files for these homes in {args.corpus_dir}", file=sys.stderr)
        return 2
    buses = ["in-memory"] + ([] if args.no_mesh else ["mesh"])
    for bus in buses:
        run_bus(corpus, args.homes, args.out / bus, bus == "in-memory", args.robots)
    md = report(args.out, args.homes, names, buses)
    (args.out / "report.md").write_text(md, encoding="utf-8")
    print(md)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
