"""Ground an RDT chain in perceived furniture: rank candidate targets, in both frames.

Each node gives every candidate a degree in [0, 1]; a candidate's score is the product of
``0.05 + 0.95 * degree`` over the nodes (a soft AND that never zeroes out a candidate).

- FURNITURE nodes: the histogram of forces (F2) between the candidate's and the
  reference's footprints, read around the direction the relation names, times a nearness
  factor. The direction is taken in two reference frames:
  * intrinsic: the reference's own front (``front_yaw``: a couch's seating side);
  * relative: as seen by the robot from the viewpoint (the pose entering the room): the
    reference's "front" is its side facing the viewer, "behind" the far side, left and
    right the viewer's left and right.
  ``side`` (next to, beside) and ``between`` do not depend on the frame.
- ROBOT nodes: the candidate's bearing from the viewpoint (a soft half-plane).
- ROOM / WALL nodes: where the candidate lies in the room's extent, seen from the entry.

The result flags ``ambiguous`` when the two frames put different items first (or the pick
holds in one frame and hardly in the other), and :meth:`Grounding.tied` names the items a
description fits about equally (a tie only looking can break).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np

from services.reasoner.force_histogram import f2_histogram, footprint_raster
from shared.geometry import Box, wrap_angle
from shared.schema import FurniturePercept, GroundingCandidate, GroundingReply, RdtNode

DIRECTION_ANGLE = {"front": 0.0, "left": math.pi / 2, "right": -math.pi / 2, "back": math.pi}
# "to your left" points into the visual field: ahead on the left more than square left
ROBOT_ANGLE = {"front": 0.0, "left": math.radians(75), "right": -math.radians(75), "back": math.pi}
FRAMES = ("intrinsic", "relative")
FRAME_FREE = ("side", "between", "head", "foot", "far_end", "near_end")
GENERIC_TARGET = "table"
UNSEEN_REFERENCE = 0.25  # degree of a relation whose reference has not been perceived
ADJACENT_WEIGHT, ADJACENT_M = 0.75, 0.6  # "next to": any close side, below its ends
ROBOT_NEAR_M = 8.0  # distance scale of the preference for near items in ROBOT relations
FRAME_RATIO = 2.0  # the best item's scores in the two frames differ this much: ambiguous
TIE_SHARE = 0.85  # an item scoring at least this share of the best one ties with it
WALL_NEAR_M, WALL_FALLOFF_M = 0.6, 0.3  # "against the wall": within reach of it, then less
PIXEL_M = 0.05
N_DIRECTIONS = 72


@dataclass(frozen=True)
class RefPose:
    x_m: float
    y_m: float
    yaw_rad: float


@dataclass(frozen=True)
class Candidate:
    id: str
    score: float  # in the frame the ranking used
    scores: dict[str, float]  # per frame
    reasons: tuple[str, ...]
    named: bool  # answers to the target's name (not only a table-like fallback)
    approx: float = 0.0  # the potential() score at its centre, to compare with unseen places


@dataclass(frozen=True)
class Grounding:
    """Candidates best first in each frame, and whether the frames disagree."""

    by_frame: dict[str, list[Candidate]]
    ambiguous: bool
    frame_sensitive: bool  # some node's direction depends on the frame
    references_seen: bool  # every furniture reference has been perceived
    probe_scores: list[float] = field(default_factory=list)  # potential() at the probes

    def ranked(self, frame: str) -> list[Candidate]:
        return self.by_frame[frame]

    def tied(self, frame: str = "intrinsic") -> list[str]:
        """The best item and every item scoring within ``TIE_SHARE`` of it in ``frame``.

        More than one id: the description fits them about equally, and only looking can
        tell which holds the object.
        """
        lst = self.by_frame.get(frame, [])
        if not lst:
            return []
        return [c.id for c in lst if c.score >= TIE_SHARE * lst[0].score]


def box_of(f: FurniturePercept) -> Box:
    return Box.from_center(f.center_x_m, f.center_y_m, f.size_x_m, f.size_y_m)


def matches(f: FurniturePercept, name: str) -> bool:
    """Whether perceived furniture answers to ``name`` ('table' = any table-like item)."""
    name = name.lower()
    if name == GENERIC_TARGET and f.table_like:
        return True
    return name == f.category.lower() or name in (n.lower() for n in f.names)


@lru_cache(maxsize=4096)
def _histogram(a: Box, b: Box) -> np.ndarray:
    xmin, ymin = min(a.xmin, b.xmin) - 0.1, min(a.ymin, b.ymin) - 0.1
    xmax, ymax = max(a.xmax, b.xmax) + 0.1, max(a.ymax, b.ymax) + 0.1
    shape = (int(math.ceil((ymax - ymin) / PIXEL_M)), int(math.ceil((xmax - xmin) / PIXEL_M)))
    ra = footprint_raster([(a.xmin, a.ymin, a.xmax, a.ymax)], (xmin, ymin), shape, PIXEL_M)
    rb = footprint_raster([(b.xmin, b.ymin, b.xmax, b.ymax)], (xmin, ymin), shape, PIXEL_M)
    if (ra & rb).any():
        return np.zeros(N_DIRECTIONS + 1)
    return f2_histogram(ra, rb, N_DIRECTIONS)


def hof_degree(argument: Box, referent: Box, direction_rad: float) -> float:
    """Degree to which ``argument`` lies in world direction ``direction_rad`` of ``referent``:
    mu = sum_{|t_k - d| < pi/2} F2(t_k) cos^2(t_k - d) / sum_k F2(t_k)."""
    h = _histogram(argument, referent)[:-1]
    total = float(h.sum())
    if not math.isfinite(total) or total <= 0.0:
        return 0.0
    theta = 2.0 * math.pi * np.arange(len(h)) / len(h)
    diff = np.abs((theta - direction_rad + math.pi) % (2 * math.pi) - math.pi)
    weight = np.where(diff < math.pi / 2, np.cos(diff) ** 2, 0.0)
    return float((h * weight).sum() / total)


def box_gap(a: Box, b: Box) -> float:
    """The smallest distance between two boxes (0 when they touch or overlap)."""
    dx = max(b.xmin - a.xmax, 0.0, a.xmin - b.xmax)
    dy = max(b.ymin - a.ymax, 0.0, a.ymin - b.ymax)
    return math.hypot(dx, dy)


def nearness(a: Box, b: Box, scale_m: float = 1.2) -> float:
    ax, ay = a.center
    gap = max(b.distance(ax, ay) - math.hypot(a.xmax - a.xmin, a.ymax - a.ymin) / 2, 0.0)
    return math.exp(-gap / scale_m)


def frame_front(ref: FurniturePercept, frame: str, viewer: RefPose) -> float:
    """World direction of the reference's 'front' in ``frame``."""
    if frame == "intrinsic":
        return ref.front_yaw_rad
    return math.atan2(viewer.y_m - ref.center_y_m, viewer.x_m - ref.center_x_m)


def node_viewer(node: RdtNode, furniture, viewer: RefPose) -> RefPose:
    """Where a node's relative frame is seen from: the item it names as the viewpoint ("from
    the dresser") once perceived, else the robot's viewpoint."""
    if node.viewer_object:
        for f in furniture:
            if matches(f, node.viewer_object):
                return RefPose(f.center_x_m, f.center_y_m, 0.0)
    return viewer


def frames_conflict(ref: FurniturePercept, viewer: RefPose) -> bool:
    """The reference's intrinsic front faces away from the viewer (frames disagree)."""
    return (
        abs(
            wrap_angle(frame_front(ref, "intrinsic", viewer) - frame_front(ref, "relative", viewer))
        )
        > math.pi / 2
    )


def furniture_degree(
    c: FurniturePercept,
    node: RdtNode,
    memory: dict[str, FurniturePercept],
    frame: str,
    viewer: RefPose,
) -> tuple[float, str]:
    refs = [f for f in memory.values() if matches(f, node.reference_object) and f.id != c.id]
    if not refs:
        return UNSEEN_REFERENCE, f"no {node.reference_object} seen yet"
    if node.viewer_object and not any(matches(f, node.viewer_object) for f in memory.values()):
        return UNSEEN_REFERENCE, f"no {node.viewer_object} seen yet (the viewpoint)"
    cb = box_of(c)
    best, why = 0.0, ""
    if node.direction == "between":
        second = node.second_reference_object or node.reference_object
        others = [f for f in memory.values() if matches(f, second) and f.id != c.id]
        for r1 in refs:
            for r2 in others:
                if r1.id == r2.id:
                    continue
                b1, b2 = box_of(r1), box_of(r2)
                (x1, y1), (x2, y2) = b1.center, b2.center
                d12 = math.atan2(y2 - y1, x2 - x1)
                deg = min(hof_degree(cb, b1, d12), hof_degree(cb, b2, d12 + math.pi))
                length = max(math.hypot(x2 - x1, y2 - y1), 1e-6)
                cx, cy = cb.center
                off = abs((x2 - x1) * (cy - y1) - (y2 - y1) * (cx - x1)) / length
                deg *= math.exp(-((off / (0.35 * length)) ** 2))
                if deg > best:
                    best, why = deg, f"between {r1.id} and {r2.id}"
        return best, why or "no pair of references seen"
    for r in refs:
        rb = box_of(r)
        if node.direction in ("head", "foot", "far_end", "near_end"):
            if node.direction in ("far_end", "near_end"):
                yaw = viewed_end_yaw(r, node.direction == "far_end", viewer)
            else:
                yaw = r.front_yaw_rad + (math.pi if node.direction == "head" else 0.0)
            deg = end_degree(cb, rb, yaw)
            if deg > best:
                best, why = deg, f"by the {node.direction.replace('_', ' ')} of {r.id}"
            continue
        # "next to" / "beside" name the item's own ends whatever the viewpoint
        front = r.front_yaw_rad if node.direction == "side" else frame_front(r, frame, viewer)
        if node.direction == "side":  # at either end, or at least close by on any side
            deg = max(
                max(hof_degree(cb, rb, front + a) for a in (math.pi / 2, -math.pi / 2)),
                ADJACENT_WEIGHT * math.exp(-box_gap(cb, rb) / ADJACENT_M),
            )
        else:
            angle = DIRECTION_ANGLE.get(node.direction, 0.0)
            if frame == "relative" and node.direction in ("left", "right"):
                angle = -angle  # facing the reference, the viewer's left is its right
            deg = hof_degree(cb, rb, front + angle)
        deg *= nearness(cb, rb)
        if deg > best:
            tag = "" if node.direction in FRAME_FREE else f", {frame} frame"
            best, why = deg, f"{node.direction} of {r.id}{tag}"
    return best, why


def viewed_end_yaw(ref: FurniturePercept, far: bool, viewer: RefPose) -> float:
    """World direction of the end of ``ref``'s long axis farther from (``far``) or nearer to
    the viewer: "at the far end of the couch"."""
    base = 0.0 if ref.size_x_m >= ref.size_y_m else math.pi / 2
    ends = []
    for yaw in (base, base + math.pi):
        half = (ref.size_x_m if base == 0.0 else ref.size_y_m) / 2
        ex = ref.center_x_m + math.cos(yaw) * half
        ey = ref.center_y_m + math.sin(yaw) * half
        ends.append((math.hypot(ex - viewer.x_m, ey - viewer.y_m), yaw))
    return (max if far else min)(ends)[1]


def end_degree(c: Box, ref: Box, end_yaw: float, scale_m: float = 0.5) -> float:
    """How close ``c`` is to the end of ``ref`` facing ``end_yaw`` (a bed's head or foot):
    exp(-d / scale) with d the gap between ``c`` and a strip along that end, as deep as a
    third of the item and reaching 0.7 m beyond it on each side and outward."""
    ux, uy = math.cos(end_yaw), math.sin(end_yaw)
    cx, cy = ref.center
    hx, hy = (ref.xmax - ref.xmin) / 2, (ref.ymax - ref.ymin) / 2
    if abs(ux) >= abs(uy):  # the end is an east or west face
        x_end = cx + math.copysign(hx, ux)
        depth = 2 * hx / 3
        strip = Box(
            min(x_end, x_end - math.copysign(depth, ux)) - (0.7 if ux < 0 else 0.0),
            ref.ymin - 0.7,
            max(x_end, x_end - math.copysign(depth, ux)) + (0.7 if ux > 0 else 0.0),
            ref.ymax + 0.7,
        )
    else:
        y_end = cy + math.copysign(hy, uy)
        depth = 2 * hy / 3
        strip = Box(
            ref.xmin - 0.7,
            min(y_end, y_end - math.copysign(depth, uy)) - (0.7 if uy < 0 else 0.0),
            ref.xmax + 0.7,
            max(y_end, y_end - math.copysign(depth, uy)) + (0.7 if uy > 0 else 0.0),
        )
    gx = max(strip.xmin - c.xmax, 0.0, c.xmin - strip.xmax)
    gy = max(strip.ymin - c.ymax, 0.0, c.ymin - strip.ymax)
    inside = (
        c.xmin >= strip.xmin
        and c.xmax <= strip.xmax
        and c.ymin >= strip.ymin
        and c.ymax <= strip.ymax
    )
    d = math.hypot(gx, gy)
    return 1.0 if inside else math.exp(-d / scale_m) * (0.8 if d == 0.0 else 1.0)


def robot_degree(c: FurniturePercept, direction: str, pose: RefPose) -> float:
    """'To your left', 'in front of you': max(0, cos(bearing - direction))^0.7, times a
    mild preference for what is near (exp(-d / 8 m)): of two items ahead, the nearer one."""
    if direction == "middle":
        return 1.0
    dx, dy = c.center_x_m - pose.x_m, c.center_y_m - pose.y_m
    diff = wrap_angle(math.atan2(dy, dx) - pose.yaw_rad - ROBOT_ANGLE.get(direction, 0.0))
    return max(0.0, math.cos(diff)) ** 0.7 * math.exp(-math.hypot(dx, dy) / ROBOT_NEAR_M)


def room_degree(c: FurniturePercept, node: RdtNode, pose: RefPose, room: Box, wall: bool) -> float:
    """Where the candidate lies in the room, in the frame of the entry pose."""
    fwd = (math.cos(pose.yaw_rad), math.sin(pose.yaw_rad))
    left = (-fwd[1], fwd[0])

    def fraction(axis: tuple[float, float]) -> float:
        vals = [(x - pose.x_m) * axis[0] + (y - pose.y_m) * axis[1] for x, y in room.corners()]
        v = (c.center_x_m - pose.x_m) * axis[0] + (c.center_y_m - pose.y_m) * axis[1]
        return (v - min(vals)) / max(max(vals) - min(vals), 1e-6)

    def half(axis: tuple[float, float]) -> float:
        return abs(axis[0]) * c.size_x_m / 2 + abs(axis[1]) * c.size_y_m / 2

    extent = (_extent(room, fwd), _extent(room, left))
    return float(
        region_degree(
            node.direction, fraction(fwd), fraction(left), wall, extent, (half(fwd), half(left))
        )
    )


def _extent(room: Box, axis: tuple[float, float]) -> float:
    vals = [x * axis[0] + y * axis[1] for x, y in room.corners()]
    return max(vals) - min(vals)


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


def ground(
    target: str,
    nodes: list[RdtNode],
    furniture: list[FurniturePercept],
    entry: RefPose,
    room: Box,
    current: RefPose | None = None,
    in_room: Callable[[FurniturePercept], bool] = lambda f: True,
    probes: np.ndarray | None = None,
) -> Grounding:
    """Rank candidates for ``target`` among ``furniture`` in both frames; with ``probes``
    (N x 2 points), also how promising each of those places is (:func:`potential`)."""
    memory = {f.id: f for f in furniture}
    nodes = [n for n in nodes if n.reference != "NONE"]
    named = [f for f in furniture if matches(f, target) and in_room(f)]
    cands = named or [f for f in furniture if f.table_like and in_room(f)]
    refs = {n.reference_object for n in nodes if n.reference == "FURNITURE"}
    refs |= {n.viewer_object for n in nodes if n.reference == "FURNITURE" and n.viewer_object}
    refs_seen = all(any(matches(f, r) for f in furniture) for r in refs)
    sensitive = any(
        n.reference == "FURNITURE" and n.direction not in FRAME_FREE and not n.frame for n in nodes
    )
    scored: dict[str, list[Candidate]] = {fr: [] for fr in FRAMES}
    for c in cands:
        per_frame: dict[str, tuple[float, list[str]]] = {}
        for frame in FRAMES:
            score, reasons = 1.0, []
            for node in nodes:
                if node.reference == "FURNITURE":
                    view = node_viewer(node, furniture, entry)
                    deg, why = furniture_degree(c, node, memory, node.frame or frame, view)
                elif node.reference == "ROBOT":  # after a dynamic description's moves: now
                    view = current or entry
                    deg = robot_degree(c, node.direction, view)
                    why = f"{node.direction} of the robot" + ("" if current else " at the entry")
                elif node.reference in ("ROOM", "WALL"):
                    deg = room_degree(c, node, entry, room, node.reference == "WALL")
                    why = f"{node.direction} of the room" + (
                        " wall" if node.reference == "WALL" else ""
                    )
                else:
                    continue
                score *= 0.05 + 0.95 * deg
                reasons.append(f"{why}: {deg:.2f}")
            robot_nodes = any(n.reference == "ROBOT" for n in nodes)
            if current is not None and not robot_nodes:  # "...and you'll find it": ahead
                deg = robot_degree(c, "front", current)
                dist = math.hypot(c.center_x_m - current.x_m, c.center_y_m - current.y_m)
                score *= (0.05 + 0.95 * deg) * math.exp(-dist / 4.0)
                reasons.append(f"ahead after the last move: {deg:.2f}")
            if not named:
                score *= 0.3
                reasons.append(f"not a {target}")
            per_frame[frame] = (score, reasons)
        scores = {fr: s for fr, (s, _) in per_frame.items()}
        approx = float(
            potential(
                target,
                nodes,
                furniture,
                entry,
                room,
                current,
                np.array([[c.center_x_m, c.center_y_m]]),
            )[0]
        )
        approx *= 1.0 if named else 0.3
        for frame in FRAMES:
            scored[frame].append(
                Candidate(
                    c.id,
                    per_frame[frame][0],
                    scores,
                    tuple(per_frame[frame][1]),
                    bool(named),
                    approx,
                )
            )
    for frame in FRAMES:
        scored[frame].sort(key=lambda x: -x.score)
    tops = {fr: lst[0].id for fr, lst in scored.items() if lst}
    # the frames pick different items, or the pick holds in one frame and not the other
    lopsided = any(
        max(c.scores.values()) > FRAME_RATIO * min(c.scores.values()) + 1e-9
        for c in (lst[0] for lst in scored.values() if lst)
    )
    ambiguous = sensitive and (len(set(tops.values())) > 1 or lopsided)
    probe_scores = (
        []
        if probes is None or not len(probes)
        else potential(target, nodes, furniture, entry, room, current, probes).tolist()
    )
    return Grounding(scored, ambiguous, sensitive, refs_seen, probe_scores)


def candidate_order(
    g: Grounding, mode: str, pose: RefPose, positions: dict[str, tuple[float, float]]
) -> list[Candidate]:
    """The order to visit candidates in.

    Paper mode (the object is withheld, nothing can be confirmed): the intrinsic frame's
    best, as the paper's robot did; of items scoring exactly alike, the nearest. Verified
    mode: the best of each frame and every item tied with one of them (``TIE_SHARE``),
    nearest first, then the remaining candidates by score.
    """
    intrinsic = g.ranked("intrinsic")
    if not intrinsic:
        return []

    def dist(c: Candidate) -> float:
        x, y = positions.get(c.id, (pose.x_m, pose.y_m))
        return math.hypot(x - pose.x_m, y - pose.y_m)

    if mode != "verified":
        best = intrinsic[0].score
        return [min((c for c in intrinsic if c.score >= best - 1e-9), key=dist)]
    frames = [fr for fr, lst in g.by_frame.items() if lst and (fr == "intrinsic" or g.ambiguous)]
    first_ids = {cid for fr in frames for cid in g.tied(fr)}
    first_ids |= {lst[0].id for lst in g.by_frame.values() if lst}
    firsts = sorted((c for c in intrinsic if c.id in first_ids), key=dist)
    rest = sorted(
        (c for c in intrinsic if c.id not in first_ids), key=lambda c: -max(c.scores.values())
    )
    return firsts + rest


# --- the wire form of a grounding (the reasoner's queryable) ---------------------------


def to_reply(g: Grounding, robot: str, trial: str, stamp_s: float) -> GroundingReply:
    by_id: dict[str, dict[str, Candidate]] = {}
    for frame, lst in g.by_frame.items():
        for c in lst:
            by_id.setdefault(c.id, {})[frame] = c
    cands = [
        GroundingCandidate(
            id=cid,
            score_intrinsic=fr["intrinsic"].score,
            score_relative=fr["relative"].score,
            reasons_intrinsic=list(fr["intrinsic"].reasons),
            reasons_relative=list(fr["relative"].reasons),
            named=fr["intrinsic"].named,
            approx=fr["intrinsic"].approx,
        )
        for cid, fr in by_id.items()
    ]
    return GroundingReply(
        robot=robot,
        trial=trial,
        stamp_s=stamp_s,
        status="ok",
        message=_summary(g),
        candidates=cands,
        intrinsic=[c.id for c in g.by_frame["intrinsic"]],
        relative=[c.id for c in g.by_frame["relative"]],
        ambiguous=g.ambiguous,
        frame_sensitive=g.frame_sensitive,
        references_seen=g.references_seen,
        probe_scores=list(g.probe_scores),
    )


def _summary(g: Grounding) -> str:
    parts = ["frames disagree"] if g.ambiguous else []
    tied = g.tied("intrinsic")
    if len(tied) > 1:
        parts.append("fits about equally: " + ", ".join(tied))
    return "; ".join(parts)


def from_reply(reply: GroundingReply) -> Grounding:
    by_id = {c.id: c for c in reply.candidates}

    def cand(cid: str, frame: str) -> Candidate:
        c = by_id[cid]
        scores = {"intrinsic": c.score_intrinsic, "relative": c.score_relative}
        reasons = c.reasons_intrinsic if frame == "intrinsic" else c.reasons_relative
        return Candidate(cid, scores[frame], scores, tuple(reasons), c.named, c.approx)

    return Grounding(
        {
            "intrinsic": [cand(i, "intrinsic") for i in reply.intrinsic],
            "relative": [cand(i, "relative") for i in reply.relative],
        },
        reply.ambiguous,
        reply.frame_sensitive,
        reply.references_seen,
        list(reply.probe_scores),
    )


# --- the promise of places not yet seen ------------------------------------------------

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


def _furniture_potential(px, py, node: RdtNode, furniture: list[FurniturePercept], viewer: RefPose):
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
    entry: RefPose,
    room: Box,
    current: RefPose | None,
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
