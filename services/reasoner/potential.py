"""The promise of places not yet seen: how well an item imagined at a point would fit a
description, so that the robot knows where a better candidate could still be.

The same node factors as :mod:`relations` for a real candidate, but on centroid directions
(cheap, vectorised over many points) and the better of the two frames.
"""

from __future__ import annotations

import math

import numpy as np

from services.reasoner.relations import (
    ADJACENT_M,
    ADJACENT_WEIGHT,
    DIRECTION_ANGLE,
    ROBOT_ANGLE,
    ROBOT_NEAR_M,
    UNSEEN_REFERENCE,
    _extent,
    frame_front,
    node_viewer,
    region_degree,
    viewed_end_yaw,
)
from shared.geometry import Box
from shared.grounding import FRAMES, box_of, matches
from shared.schema import FurniturePercept, Pose, RdtNode

HYPOTHETICAL_HALF_M = 0.25  # a small table-like item imagined at a probe point


def _bearing_degree(px, py, cx, cy, direction_rad):
    diff = np.abs(
        (np.arctan2(py - cy, px - cx) - direction_rad + math.pi) % (2 * math.pi) - math.pi
    )
    return np.where(diff < math.pi / 2, np.cos(diff) ** 2, 0.0)


def _gap(px, py, box: Box):
    dx = np.maximum(np.maximum(box.xmin - px, 0.0), px - box.xmax)
    dy = np.maximum(np.maximum(box.ymin - py, 0.0), py - box.ymax)
    return np.maximum(np.hypot(dx, dy) - HYPOTHETICAL_HALF_M, 0.0)


def _furniture_potential(px, py, node: RdtNode, furniture: list[FurniturePercept], viewer: Pose):
    refs = [f for f in furniture if matches(f, node.reference_object)]
    if not refs:
        return np.full(px.shape, UNSEEN_REFERENCE)
    best = np.zeros(px.shape)
    if node.direction == "between":
        second = [
            f
            for f in furniture
            if matches(f, node.second_reference_object or node.reference_object)
        ]
        for r1 in refs:
            for r2 in second:
                if r1.id == r2.id:
                    continue
                (x1, y1), (x2, y2) = (r1.center_x_m, r1.center_y_m), (r2.center_x_m, r2.center_y_m)
                length = max(math.hypot(x2 - x1, y2 - y1), 1e-6)
                t = ((px - x1) * (x2 - x1) + (py - y1) * (y2 - y1)) / length**2
                off = np.abs((x2 - x1) * (py - y1) - (y2 - y1) * (px - x1)) / length
                deg = np.clip(1.0 - np.abs(t - 0.5) / 0.5, 0, 1) ** 0.5 * np.exp(
                    -((off / (0.35 * length)) ** 2)
                )
                best = np.maximum(best, deg)
        return best
    for r in refs:
        rb = box_of(r)
        near = np.exp(-_gap(px, py, rb) / 1.2)
        if node.direction in ("head", "foot", "far_end", "near_end"):
            if node.direction in ("far_end", "near_end"):
                end = viewed_end_yaw(r, node.direction == "far_end", viewer)
            else:
                end = r.front_yaw_rad + (math.pi if node.direction == "head" else 0.0)
            ex = r.center_x_m + math.cos(end) * (r.size_x_m / 2)
            ey = r.center_y_m + math.sin(end) * (r.size_y_m / 2)
            reach = math.hypot(r.size_x_m, r.size_y_m) / 2
            d = np.maximum(np.hypot(px - ex, py - ey) - reach, 0.0)
            best = np.maximum(best, np.exp(-d / 0.5))
            continue
        if node.direction == "side":
            best = np.maximum(best, ADJACENT_WEIGHT * np.exp(-_gap(px, py, rb) / ADJACENT_M))
            fronts = [r.front_yaw_rad + math.pi / 2, r.front_yaw_rad - math.pi / 2]
        else:
            angle = DIRECTION_ANGLE.get(node.direction, 0.0)
            fronts = [
                frame_front(r, fr, viewer)
                + (-angle if fr == "relative" and node.direction in ("left", "right") else angle)
                for fr in ((node.frame,) if node.frame else FRAMES)
            ]
        for phi in fronts:
            best = np.maximum(best, _bearing_degree(px, py, r.center_x_m, r.center_y_m, phi) * near)
    return best


def potential(
    target: str,
    nodes: list[RdtNode],
    furniture: list[FurniturePercept],
    entry: Pose,
    room: Box,
    current: Pose | None,
    points: np.ndarray,
) -> np.ndarray:
    """The score a small table-like item would get at each of ``points`` (N x 2), with the
    same node factors as a real candidate but centroid directions (cheap, vectorised) and
    the better of the two frames: how promising each place not yet seen still is."""
    px, py = points[:, 0].astype(float), points[:, 1].astype(float)
    nodes = [n for n in nodes if n.reference != "NONE"]
    score = np.ones(len(points))
    fwd = (math.cos(entry.yaw_rad), math.sin(entry.yaw_rad))
    left = (-fwd[1], fwd[0])

    def fraction(axis):
        vals = [(x - entry.x_m) * axis[0] + (y - entry.y_m) * axis[1] for x, y in room.corners()]
        v = (px - entry.x_m) * axis[0] + (py - entry.y_m) * axis[1]
        return (v - min(vals)) / max(max(vals) - min(vals), 1e-6)

    for node in nodes:
        if node.reference == "FURNITURE":
            deg = _furniture_potential(px, py, node, furniture, node_viewer(node, furniture, entry))
        elif node.reference == "ROBOT":
            view = current or entry
            if node.direction == "middle":
                deg = np.ones(len(points))
            else:
                diff = np.abs(
                    (
                        np.arctan2(py - view.y_m, px - view.x_m)
                        - view.yaw_rad
                        - ROBOT_ANGLE.get(node.direction, 0.0)
                        + math.pi
                    )
                    % (2 * math.pi)
                    - math.pi
                )
                deg = np.maximum(np.cos(diff), 0.0) ** 0.7 * np.exp(
                    -np.hypot(px - view.x_m, py - view.y_m) / ROBOT_NEAR_M
                )
        elif node.reference in ("ROOM", "WALL"):
            deg = region_degree(
                node.direction,
                fraction(fwd),
                fraction(left),
                node.reference == "WALL",
                (_extent(room, fwd), _extent(room, left)),
                (HYPOTHETICAL_HALF_M, HYPOTHETICAL_HALF_M),
            )
        else:
            continue
        score *= 0.05 + 0.95 * deg
    if current is not None and not any(n.reference == "ROBOT" for n in nodes):
        diff = np.abs(
            (np.arctan2(py - current.y_m, px - current.x_m) - current.yaw_rad + math.pi)
            % (2 * math.pi)
            - math.pi
        )
        ahead = np.maximum(np.cos(diff), 0.0) ** 0.7
        score *= (0.05 + 0.95 * ahead) * np.exp(-np.hypot(px - current.x_m, py - current.y_m) / 4.0)
    return score
