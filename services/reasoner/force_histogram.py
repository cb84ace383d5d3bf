"""Histogram of forces between two crisp raster objects (Matsakis & Wendling, PAMI 21(7), 1999).

For a direction theta the force F_r(theta) is the sum, over every line of direction theta, of
the forces between the segments (chords) of the argument A and the referent B on that line:
two segments of lengths x (A) and z (B) separated by a gap y, with A ahead of B along theta,
attract with ``phi_r(x, y, z) = integral of 1 / d**r`` over all point pairs, i.e.

* r = 0 (constant forces):       phi_0 = x * z            (any objects, overlap allowed: each
  pixel is a unit interval, so a pixel of both A and B adds 1/2 to both directions)
* r = 2 (gravitational forces):  phi_2 = ln((x + y)(y + z) / (y (x + y + z)))  (disjoint only)
* other r > 0:  (y**(2-r) - (x+y)**(2-r) - (y+z)**(2-r) + (x+y+z)**(2-r)) / ((1-r)(2-r))

F_r(theta) is large when "A is in direction theta of B".  This module reproduces the reference
C code (Matsakis' raster code v2.01 as wrapped by HoFpy) exactly, discretisation included:

* Rasters: 2-D arrays, row 0 = top = north, column 0 = west; non-zero = inside.
* Index k of the result is theta_k = 2 pi k / N, counter-clockwise from east (k = 0 east,
  N/4 north, N/2 west, 3N/4 south); the result has N + 1 values, the last repeating index 0.
* Lines are the reference's Bresenham chains anchored at the bottom-left pixel with slope
  int((W + 200) tan theta) / (W + 200), so results are not exactly mirror or translation
  invariant (differences up to ~2-3 % of the maximum).  Each pixel is a unit interval along its
  line; for oblique lines lengths are counted in pixels of the dominant axis and the sum is
  multiplied by cos(theta)**(r - 1) (|theta| <= 45 deg, else sin), as the reference does.
* No normalisation: F0 is in px**3 (times pixel_m**3 for m**3), F2 in px (times pixel_m).
  F2 is +inf for touching objects (gap 0) and undefined for overlapping ones (ValueError).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from functools import lru_cache

import numpy as np

from shared.errors import OutOfBounds

MAX_RASTER_PX = 1_200 * 1_200  # 60 m x 60 m at 5 cm: two items of any home fit
DIRECTIONS: dict[str, float] = {
    "right": 0.0,
    "above": math.pi / 2,
    "left": math.pi,
    "below": 3 * math.pi / 2,
}


@lru_cache(maxsize=64)
def _passes(n: int, width: int, height: int) -> tuple:
    """Line families of the reference, one per scan: (axis, sign, bin, offsets, weight).

    ``axis`` 'x': lines y - sign*offsets[x] = const, travelled towards +x (|theta| <= 45 deg);
    'y': lines x - sign*offsets[y] = const, travelled towards +y.  ``bin`` is the histogram
    index of the travel direction.  offsets are the Bresenham ordinates floor(t*small/big + 1/2)
    of the reference's chain from (0, 0) to (W + 200, int((W + 200) tan angle)).
    """

    def bres(m: int, big: int, small: int) -> np.ndarray:
        return (2 * small * np.arange(m) + big) // (2 * big)

    step, x2 = 2 * math.pi / n, width + 200
    out = [("x", 1, 0, np.zeros(width, np.int64), 1.0)]
    angle, k = step, 1  # the angle is accumulated like the C code (it decides int(...))
    while angle < math.pi / 4 + 0.0001:
        off, c = bres(width, x2, int(x2 * math.tan(angle))), math.cos(angle)
        out += [("x", 1, k, off, c), ("x", -1, n - k, off, c)]
        angle, k = angle + step, k + 1
    while angle < math.pi / 2 - 0.0001:
        off, s = bres(height, int(x2 * math.tan(angle)), x2), math.sin(angle)
        out += [("y", 1, k, off, s), ("y", -1, n // 2 - k, off, s)]
        angle, k = angle + step, k + 1
    out.append(("y", 1, n // 4, np.zeros(height, np.int64), 1.0))
    return tuple(out)


def _shear(padded: np.ndarray, off: np.ndarray) -> np.ndarray:
    """Gather padded[y, x] into rows = lines y - off[x] = c, columns = x.

    ``padded`` has one extra all-zero last row, read for pixels outside the crop.
    """
    h = padded.shape[0] - 1
    rows = np.arange(-int(off.max()), h - int(off.min()))[:, None] + off[None, :]
    rows = np.where((rows >= 0) & (rows < h), rows, h)
    return padded[rows, np.arange(padded.shape[1])]


def _runs(g: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Run-length segments of each row of a 0/1 array: (row, start, stop-exclusive)."""
    d = np.diff(np.pad(g.astype(np.int8), ((0, 0), (1, 1))), axis=1)
    rows, start = np.nonzero(d == 1)
    return rows, start, np.nonzero(d == -1)[1]


def _xlogx(t: np.ndarray) -> np.ndarray:
    return t * np.log(np.where(t > 0, t, 1.0))  # 0 log 0 = 0


def _phi(r: float, x: np.ndarray, y: np.ndarray, z: np.ndarray) -> np.ndarray:
    """Force between aligned segments of lengths x, z with gap y (r > 0, disjoint)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        if abs(r - 2) <= 1e-3:
            return np.log((x + y) * (y + z) / (y * (x + y + z)))
        if abs(r - 1) <= 1e-3:
            return _xlogx(y) + _xlogx(x + y + z) - _xlogx(x + y) - _xlogx(y + z)
        e = 2 - r
        return (y**e - (x + y) ** e - (y + z) ** e + (x + y + z) ** e) / ((1 - r) * e)


def _scan(g: np.ndarray, r: float) -> tuple[float, float]:
    """Forces along the rows of g (bit 0 = A, bit 1 = B): (B before A, A before B)."""
    ga, gb = (g & 1).astype(np.int32), (g >> 1).astype(np.int32)
    if abs(r) <= 1e-3:  # pixel pairs, a pixel in both A and B counts 1/2 each way
        half = 0.5 * float((ga * gb).sum())
        b_first = float((ga * (np.cumsum(gb, axis=1) - gb)).sum()) + half
        a_first = float((gb * (np.cumsum(ga, axis=1) - ga)).sum()) + half
        return b_first, a_first
    ra, sa, ea = _runs(ga)
    rb, sb, eb = _runs(gb)
    nb = np.bincount(rb, minlength=g.shape[0])
    cnt = nb[ra]  # every A segment meets every B segment of its line
    ia = np.repeat(np.arange(ra.size), cnt)
    first = np.cumsum(nb) - nb
    ib = np.repeat(first[ra], cnt) + np.arange(cnt.sum()) - np.repeat(np.cumsum(cnt) - cnt, cnt)
    sa, ea, sb, eb = sa[ia], ea[ia], sb[ib], eb[ib]
    ahead = sa >= eb  # A ahead of B along the travel direction
    gap = np.where(ahead, sa - eb, sb - ea).astype(float)
    f = _phi(r, (ea - sa).astype(float), gap, (eb - sb).astype(float))
    return float(f[ahead].sum()), float(f[~ahead].sum())


def force_histogram(
    argument: np.ndarray, referent: np.ndarray, n_directions: int, force_type: float
) -> np.ndarray:
    """F_r histogram of ``argument`` A relative to ``referent`` B (see the module docstring).

    Returns float64 values for theta_k = 2 pi k / N, k = 0..N (index N repeats index 0);
    F(theta_k) supports "A is in direction theta_k of B".  ``n_directions`` N must be a
    positive multiple of 4; ``force_type`` r must be >= 0 (0 and 2 are the usual ones) and
    r > 0 requires disjoint objects (ValueError otherwise).  Swapping A and B rotates the
    histogram by pi exactly.  Cost: N/2 sheared copies of the bounding box of A and B; F0 is
    linear in its area, F_r (r > 0) grows with (#A segments x #B segments) per line.
    """
    a, b = np.asarray(argument) != 0, np.asarray(referent) != 0
    if a.ndim != 2 or a.shape != b.shape:
        raise ValueError("argument and referent must be 2-D rasters of the same shape")
    if n_directions <= 0 or n_directions % 4:
        raise ValueError("n_directions must be a positive multiple of 4")
    if force_type < 0:
        raise ValueError("force_type must be >= 0")
    if force_type > 1e-3 and (a & b).any():
        raise ValueError("F_r with r > 0 is undefined for overlapping objects")
    n = n_directions
    if a.shape[1] < a.shape[0]:  # the reference scans the rotated image, then shifts back
        hist = force_histogram(np.rot90(a), np.rot90(b), n, force_type)[:n]
        return np.append(np.roll(hist, -(n // 4)), hist[n // 4])
    hist = np.zeros(n + 1)
    if a.any() and b.any():
        code = (a.astype(np.uint8) | (b.astype(np.uint8) << 1))[::-1]  # row 0 = bottom
        ys, xs = np.nonzero(code)
        y0, y1, x0, x1 = ys.min(), ys.max() + 1, xs.min(), xs.max() + 1
        crop = {"x": code[y0:y1, x0:x1], "y": code[y0:y1, x0:x1].T}
        crop = {k: np.pad(v, ((0, 1), (0, 0))) for k, v in crop.items()}
        span = {"x": slice(x0, x1), "y": slice(y0, y1)}
        for axis, sign, k, off, w in _passes(n, a.shape[1], a.shape[0]):
            g = _shear(crop[axis], sign * off[span[axis]])
            b_first, a_first = _scan(g, force_type)
            hist[k] += b_first * w ** (force_type - 1)
            hist[(k + n // 2) % n] += a_first * w ** (force_type - 1)
    hist[n] = hist[0]
    return hist


def f0_histogram(a: np.ndarray, b: np.ndarray, n: int = 180) -> np.ndarray:
    """Histogram of constant forces F0 of argument ``a`` relative to referent ``b``."""
    return force_histogram(a, b, n, 0.0)


def f2_histogram(a: np.ndarray, b: np.ndarray, n: int = 180) -> np.ndarray:
    """Histogram of gravitational forces F2 of argument ``a`` relative to referent ``b``."""
    return force_histogram(a, b, n, 2.0)


def _bins(hist: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Values h_k and angles theta_k for k = 0..N-1 of an (N+1)-long histogram.

    Infinite bins (F2 of touching objects) dominate: they become 1 and all others 0.
    """
    h = np.asarray(hist, dtype=float)[:-1]
    if np.isinf(h).any():
        h = np.isinf(h).astype(float)
    return h, 2 * np.pi * np.arange(h.size) / h.size


def directional_degrees(hist: np.ndarray) -> dict[str, float]:
    """Degrees in [0, 1] of 'right' (east), 'above' (north), 'left' (west), 'below' (south).

    cos^2 aggregation (Keller & Wang; Matsakis et al., IEEE SMC-B 31(4), 2001):
    ``mu_d = sum_{|theta_k - d| < pi/2} h_k cos^2(theta_k - d) / sum_k h_k`` over k = 0..N-1.
    Each bin splits its weight between the two primitive directions it lies between, so the
    four degrees sum to 1 (all 0 for an empty histogram).  In the robot's top-down maps
    'above' (north, pi/2) is also read as 'front' and 'below' as 'behind'.
    """
    h, theta = _bins(hist)
    total = h.sum()
    out = {}
    for name, d in DIRECTIONS.items():
        c = np.cos(theta - d)
        out[name] = float((h * np.where(c > 1e-12, c * c, 0.0)).sum() / total) if total else 0.0
    return out


def main_direction_rad(hist: np.ndarray) -> float:
    """Resultant direction atan2(sum h_k sin theta_k, sum h_k cos theta_k), in [0, 2 pi).

    Robust to F0's twin mirror peaks (the vector mean stays on the symmetry axis); NaN when
    the histogram is empty.
    """
    h, theta = _bins(hist)
    if not h.any():
        return float("nan")
    ang = float(np.arctan2((h * np.sin(theta)).sum(), (h * np.cos(theta)).sum())) % (2 * np.pi)
    return 0.0 if ang >= 2 * np.pi - 1e-12 else ang


def footprint_raster(
    boxes_m: Iterable[Sequence[float]],
    origin_m: Sequence[float],
    shape_px: tuple[int, int],
    pixel_m: float,
) -> np.ndarray:
    """Rasterise axis-aligned world boxes (xmin, ymin, xmax, ymax) in metres into a bool raster.

    ``origin_m`` = (x, y) is the world position of the raster's bottom-left (south-west)
    corner, so pixel (row, col) covers x in [ox + col p, ox + (col+1) p] and
    y in [oy + (rows-1-row) p, oy + (rows-row) p] (the reference's x = col p,
    y = (rows - row) p for origin (0, 0)).  A pixel is set when its centre lies in a box;
    boxes are clipped to the raster. A raster of more than ``MAX_RASTER_PX`` pixels is
    refused (:class:`~shared.errors.OutOfBounds`).
    """
    rows, cols = shape_px
    if rows * cols > MAX_RASTER_PX:  # a bound on the work of one histogram
        raise OutOfBounds(
            "furniture",
            f"a raster of {cols} x {rows} px ({cols * pixel_m:.0f} x {rows * pixel_m:.0f} m) "
            f"exceeds {MAX_RASTER_PX} px",
        )
    out = np.zeros((rows, cols), dtype=bool)
    ox, oy = origin_m
    for xmin, ymin, xmax, ymax in boxes_m:
        c0, c1 = (math.ceil((v - ox) / pixel_m - 0.5) for v in (xmin, xmax))
        r1, r0 = (rows - math.ceil((v - oy) / pixel_m - 0.5) for v in (ymin, ymax))
        out[max(r0, 0) : max(r1, 0), max(c0, 0) : max(c1, 0)] = True
    return out
