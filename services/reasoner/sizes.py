"""How well an item's footprint answers a size or shape word ("the little table", "the long
narrow table"), among the candidates of its kind: a SIZE node's degree in [0, 1].

Two parts, multiplied: against the candidates seen (``small``: the smallest top area scores
1, a top twice as large 0.5; ``large`` the other way round; ``long``: the longest side
against the longest of them; ``narrow``: how elongated, long side over short side, against
the most elongated), and against what the word means for furniture on its own (a small top
is at most :data:`SMALL_M2`, a large one at least :data:`LARGE_M2`, a long one
:data:`LONG_M` long, a narrow one :data:`NARROW_RATIO` times as long as it is deep), so that
the only table seen is not "the long narrow table" while others are still unseen. A
height the body gives ("about waist high") is judged against the item's own height.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from shared.schema import FurniturePercept

SMALL_M2 = 0.3
LARGE_M2 = 1.0
LONG_M = 1.4
NARROW_RATIO = 2.5
HEIGHT_SCALE_M = 0.15  # "about waist high": a top 15 cm off counts 1/e


def _measure(f: FurniturePercept, size: str) -> float:
    short, long = sorted((max(f.size_x_m, 1e-3), max(f.size_y_m, 1e-3)))
    if size in ("small", "large"):
        return short * long
    if size == "long":
        return long
    return long / short  # narrow


def size_degree(
    c: FurniturePercept, size: str, cands: Sequence[FurniturePercept], height_m: float = -1.0
) -> float:
    """The degree to which ``c`` is the ``size`` one (small, large, long, narrow) of ``cands``;
    ``height``: how near its top is to ``height_m`` (exp(-gap / HEIGHT_SCALE_M))."""
    if size == "height":
        return math.exp(-abs(c.height_m - height_m) / HEIGHT_SCALE_M)
    values = [_measure(f, size) for f in cands] or [_measure(c, size)]
    v = _measure(c, size)
    if size == "small":
        return min(values) / v * min(1.0, SMALL_M2 / v)
    usual = {"large": LARGE_M2, "long": LONG_M, "narrow": NARROW_RATIO}[size]
    return v / max(values) * min(1.0, v / usual)
