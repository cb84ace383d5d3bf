"""``python -m bench`` (make bench): speed figures, as ratios taken in one run.

- lock-step speed-up over real time of the Figure 1 fork trial through the real mesh
  (router + six service processes), and of the same trial in one process without Zenoh;
- parse latency per description (median, p99): in process, and through the parser
  service over Zenoh (``bench/bench_latency.py``);
- the 149-trial verified corpus through the mesh and in one process
  (``bench/bench_corpus.py``): every process's CPU seconds per trial (router, each service,
  the runner), the mesh / in-process ratios of wall and CPU time with one robot and with
  the default robots (``--robots auto``), records identical on the two buses, the
  recorder's memory and threads after each of three runs on one mesh, the latency of each
  hop of the lock-step loop beside a plain round trip through the router, and trials per
  second and CPU per trial with 1, 2, 4, 8 and 16 robots; then the mesh's speed targets
  (``bench/figures.py``), each PASS or FAIL beside its figure (printed, not asserted);
- the codec's microseconds to decode (every check included) and to encode each message of a
  real trial, beside msgpack-python's bare parse of the same bytes (``bench/bench_codec.py``);
- time per pair of the histogram of forces at 5 cm per pixel;
- the recorder process under many trials: samples per second, CPU per sample, and its
  memory, threads and file descriptors batch after batch (``bench/bench_recorder.py``).

The text goes to standard output and to ``results/bench/bench.txt``; every figure, with the
machine's CPU count and the date, to ``results/bench/bench.json``. Benchmarks print figures;
they assert nothing. ``--quick`` skips the corpus runs.
"""

from __future__ import annotations

import argparse
import contextlib
import io
import json
import math
import os
import platform
import sys
import time
from pathlib import Path

from bench import bench_codec, bench_corpus, bench_force_histogram, bench_latency, bench_recorder
from bench.corpus_text import corpus_lines

OUT = Path("results/bench")


class Tee(io.TextIOBase):
    """Writes to several text streams at once (the terminal and the text file)."""

    def __init__(self, *streams: io.TextIOBase) -> None:
        self.streams = streams

    def write(self, text: str) -> int:
        for s in self.streams:
            s.write(text)
            s.flush()
        return len(text)


def _finite(value: object) -> object:
    """``value`` with every NaN or infinity replaced by None (strict JSON)."""
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, dict):
        return {k: _finite(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_finite(v) for v in value]
    return value


def run(args: argparse.Namespace) -> dict:
    figures: dict = {
        "date": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
        "cpu_count": os.cpu_count(),
        "machine": platform.machine(),
        "python": platform.python_version(),
        "quick": args.quick,
    }
    print(f"make bench, {figures['date']}, {figures['cpu_count']} CPUs")
    print("\n== lock-step trial speed ==")
    figures["fork_trial"] = bench_latency.bench_fork_trial(args.repeat)
    print("\n== parse latency ==")
    figures["parse"] = bench_latency.bench_parse()
    if not args.quick:
        print("\n== the verified corpus through the mesh ==")
        t0 = time.perf_counter()
        corpus = bench_corpus.corpus_figures(args.scale_trials, args.trials)
        corpus["bench_wall_s"] = time.perf_counter() - t0
        figures["corpus"] = corpus
        print("\n".join(corpus_lines(corpus)))
    print("\n== the codec: microseconds per message of a real trial ==")
    figures["codec"] = bench_codec.main([])
    print("\n== histogram of forces, 5 cm per pixel, 200 x 200 raster ==")
    figures["force_histogram_ms"] = bench_force_histogram.main([])
    print("\n== the recorder under load (30 synthetic trials, 3 batches) ==")
    figures["recorder_load"] = bench_recorder.main([])
    return figures


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(
        prog="python -m bench",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("--repeat", type=int, default=5)
    p.add_argument("--quick", action="store_true", help="skip the corpus runs")
    p.add_argument(
        "--scale-trials",
        type=int,
        default=bench_corpus.SCALE_TRIALS,
        help="the first N corpus trials of the sniffed run and of the scale runs",
    )
    p.add_argument(
        "--trials", type=int, default=0, help="only the first N corpus trials (default: all)"
    )
    p.add_argument("--out", type=Path, default=OUT, help="folder of bench.txt and bench.json")
    args = p.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    with (
        open(args.out / "bench.txt", "w", encoding="utf-8") as text,
        contextlib.redirect_stdout(Tee(sys.stdout, text)),
    ):
        figures = run(args)
        figures["wall_s"] = time.perf_counter() - t0
        print(f"\nmake bench: {figures['wall_s']:.0f} s; figures in {args.out / 'bench.json'}")
    (args.out / "bench.json").write_text(
        json.dumps(_finite(figures), indent=1, allow_nan=False) + "\n", encoding="utf-8"
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
