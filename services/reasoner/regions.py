"""Room regions and walls seen from the entry: the degree of "in the back", "on the left
side", "in the corner", "against the back wall" from where a footprint lies in the room
(depth and lateral fractions; walls in metres). Works on floats and NumPy arrays alike
(perceived items and :class:`relations.Probes`)."""

from __future__ import annotations

import numpy as np

WALL_NEAR_M, WALL_FALLOFF_M = 0.6, 0.3  # "against the wall": within reach of it, then less


def wall_degree(direction: str, depth, lateral, extent_m, half_m):
    """How close a footprint is to the wall(s) ``direction`` names, in metres: full within
    ``WALL_NEAR_M`` of it (against it, or close enough to reach), then falling off over
    ``WALL_FALLOFF_M``. ``depth``/``lateral`` are centroid fractions as for
    :func:`region_degree`; ``extent_m`` the room's (depth, width) and ``half_m`` the
    footprint's half-extents along them. Works on floats and NumPy arrays."""
    (d_m, w_m), (hd, hw) = extent_m, half_m
    gaps = {
        "back": (1.0 - depth) * d_m - hd,
        "front": depth * d_m - hd,
        "left": (1.0 - lateral) * w_m - hw,
        "right": lateral * w_m - hw,
    }
    gaps["side"] = np.minimum(gaps["left"], gaps["right"])
    gaps["any"] = np.minimum(np.minimum(gaps["back"], gaps["front"]), gaps["side"])
    gap = gaps.get(direction)
    if gap is None:
        return 0.5 + 0.0 * depth
    return np.exp(-np.maximum(gap - WALL_NEAR_M, 0.0) / WALL_FALLOFF_M)


def region_degree(direction: str, depth, lateral, wall: bool, extent_m=None, half_m=(0.0, 0.0)):
    """Degree of a room region from the position's depth (0 at the entry, 1 at the far
    side) and lateral fraction (0 on the right, 1 on the left), seen from the entry: a ramp
    over the far 60% of the room toward that side ("in the back", "on the left side").
    A wall ("against the back wall") with the room's ``extent_m`` known is measured in
    metres (:func:`wall_degree`). Works on floats and NumPy arrays."""
    if wall and extent_m is not None:
        return wall_degree(direction, depth, lateral, extent_m, half_m)
    t = {
        "back": depth,
        "front": 1.0 - depth,
        "left": lateral,
        "right": 1.0 - lateral,
        "side": np.maximum(lateral, 1.0 - lateral),
        "any": np.maximum(np.maximum(depth, 1.0 - depth), np.maximum(lateral, 1.0 - lateral)),
        # any corner: near a side wall and near an end wall at once
        "corner": np.minimum(np.maximum(depth, 1.0 - depth), np.maximum(lateral, 1.0 - lateral)),
    }.get(direction)
    if t is None:
        if direction == "middle":
            return np.clip(1.0 - 2.5 * np.abs(depth - 0.5) - 1.5 * np.abs(lateral - 0.5), 0, 1)
        return 0.5 + 0.0 * depth
    lo = 0.55 if wall else 0.4
    return np.clip((t - lo) / (0.95 - lo), 0.0, 1.0)
