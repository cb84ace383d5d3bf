"""The promise of places not yet seen: how well an item imagined at a point would fit a
description, so that the robot knows where a better candidate could still be.

Each point holds a small table-like item (:class:`relations.Probes`, ``PROBE_HALF_M``; close
to a reference, as narrow as fits beside it) scored by the same degree functions of
:mod:`relations` as a real candidate, all points at once; each node takes the better of the
two frames (or the one the words state).
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from services.reasoner.relations import (
    FRAME_FREE,
    Probes,
    ahead_factor,
    furniture_degree,
    node_viewer,
    robot_degree,
    room_degree,
    soft,
)
from services.reasoner.room_walls import shared_wall_degree
from shared.geometry import Box
from shared.grounding import FRAMES
from shared.schema import FurniturePercept, Pose, RdtNode

PROBE_HALF_M = 0.25  # a small table-like item imagined at a probe point: 0.5 m square


def potential(
    target: str,
    nodes: list[RdtNode],
    furniture: list[FurniturePercept],
    entry: Pose,
    room: Box,
    current: Pose | None,
    points: np.ndarray,
    rooms: Mapping[str, Box] | None = None,
    room_view: Pose | None = None,
) -> np.ndarray:
    """The score a small table-like item would get at each of ``points`` (N x 2), with the
    same node degrees as a real candidate and the better of the two frames per node: how
    promising each place not yet seen still is. ``room_view``: as for
    :func:`grounding.ground`."""
    pts = np.asarray(points, float).reshape(-1, 2)
    probes = Probes(x_m=pts[:, 0].copy(), y_m=pts[:, 1].copy(), half_m=PROBE_HALF_M)
    memory = {f.id: f for f in furniture}
    nodes = [n for n in nodes if n.reference != "NONE"]
    score = np.ones(len(pts))
    for node in nodes:
        if node.reference == "FURNITURE":
            view = node_viewer(node, furniture, entry)
            frames = (node.frame,) if node.frame else FRAMES
            if node.direction in FRAME_FREE:
                frames = frames[:1]
            deg = np.max(
                [furniture_degree(probes, node, memory, fr, view)[0] for fr in frames], axis=0
            )
        elif node.reference == "ROBOT":  # after a dynamic description's moves: now
            deg = robot_degree(probes, node.direction, current or entry, node.slight)
        elif node.reference == "WALL" and node.direction == "shared":
            deg = shared_wall_degree(probes, node, room, rooms or {})
        elif node.reference in ("ROOM", "WALL"):
            deg = room_degree(probes, node, room_view or entry, room, node.reference == "WALL")
        else:
            continue
        score = score * soft(1.0 - deg if node.negated else deg)
    if current is not None and not any(n.reference == "ROBOT" for n in nodes):
        score = score * ahead_factor(probes, current)
    return score
