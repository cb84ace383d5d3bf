"""Time per pair of the histogram of forces at 5 cm per pixel (200 x 200 raster = 10 m x 10 m).

Usage: python bench/bench_force_histogram.py [--n 180] [--repeat 20]
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from services.reasoner.force_histogram import footprint_raster, force_histogram  # noqa: E402

PIXEL_M, SHAPE = 0.05, (200, 200)
# (argument boxes, referent boxes) in metres: xmin, ymin, xmax, ymax
PAIRS = {
    "mug beside laptop (small)": ([(4.0, 5.0, 4.3, 5.3)], [(4.6, 4.8, 5.4, 5.4)]),
    "bed vs dresser (room-size)": ([(0.5, 2.0, 2.5, 4.2)], [(1.0, 0.2, 2.6, 0.8)]),
    "wall-long bars (worst case)": ([(0.0, 9.0, 10.0, 10.0)], [(0.0, 0.0, 10.0, 1.0)]),
}


def main(argv: list[str] | None = None) -> dict[str, float]:
    """Prints and returns the milliseconds per pair, by ``"<pair> F0|F2"``."""
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--n", type=int, default=180, help="number of directions")
    parser.add_argument("--repeat", type=int, default=20)
    args = parser.parse_args(argv)
    out: dict[str, float] = {}
    for name, (boxes_a, boxes_b) in PAIRS.items():
        a = footprint_raster(boxes_a, (0.0, 0.0), SHAPE, PIXEL_M)
        b = footprint_raster(boxes_b, (0.0, 0.0), SHAPE, PIXEL_M)
        for label, r in (("F0", 0.0), ("F2", 2.0)):
            force_histogram(a, b, args.n, r)  # warm the line cache
            t0 = time.perf_counter()
            for _ in range(args.repeat):
                force_histogram(a, b, args.n, r)
            ms = (time.perf_counter() - t0) / args.repeat * 1e3
            print(f"{name:30s} {label} N={args.n}: {ms:7.1f} ms per pair")
            out[f"{name} {label}"] = ms
    return out


if __name__ == "__main__":
    main()
