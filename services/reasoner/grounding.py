"""Ground an RDT chain in perceived furniture: rank candidate targets, in both frames.

Each node gives every candidate a degree in [0, 1] (:mod:`relations`: the histogram of
forces for furniture relations, bearings for ROBOT nodes, the room's extent for ROOM and
WALL nodes); a candidate's score is the product of ``0.05 + 0.95 * degree`` over the nodes
(a soft AND that never zeroes out a candidate), in the intrinsic and in the relative frame.
Places not yet seen are rated by :func:`potential.potential`.

The result flags ``ambiguous`` when the two frames put different items first (or the pick
holds in one frame and hardly in the other), and :meth:`Grounding.tied` names the items a
description fits about equally (a tie only looking can break). ``candidate_order`` is the
order to visit them in; ``to_reply`` / ``from_reply`` are the wire form of the reasoner's
``ground`` queryable.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from services.reasoner.potential import potential
from services.reasoner.relations import (  # noqa: F401 - re-exported: the grounding's API
    FRAME_FREE,
    FRAME_RATIO,
    FRAMES,
    TIE_SHARE,
    RefPose,
    box_of,
    furniture_degree,
    hof_degree,
    matches,
    node_viewer,
    region_degree,
    robot_degree,
    room_degree,
)
from shared.geometry import Box
from shared.schema import FurniturePercept, GroundingCandidate, GroundingReply, RdtNode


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
