"""The grounding contract shared by the planner and the reasoner: ranked candidates per
reference frame (:class:`Grounding`), the order to visit them in, and the wire form of the
reasoner's ``ground`` queryable (:func:`to_reply` / :func:`from_reply`). The reasoner
computes groundings; the planner only asks for them over the bus.

Also the two questions about a perceived item both ask: its footprint (:func:`box_of`) and
whether it answers to a name (:func:`matches`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from shared.geometry import Box
from shared.schema import FurniturePercept, GroundingCandidate, GroundingReply, Pose

FRAMES = ("intrinsic", "relative")
GENERIC_TARGET = "table"
# the target of a description that names no support ("it's on your left as you go in"): any
# item whose top can hold a small object (a table, a bed, a counter, a dresser)
UNNAMED_TARGET = "anything with a top"
TIE_SHARE = 0.85  # an item scoring at least this share of the best one ties with it


def box_of(f: FurniturePercept) -> Box:
    return Box.from_center(f.center_x_m, f.center_y_m, f.size_x_m, f.size_y_m)


def matches(f: FurniturePercept, name: str) -> bool:
    """Whether perceived furniture answers to ``name`` ('table' = any table-like item,
    :data:`UNNAMED_TARGET` any item with a top)."""
    name = name.lower()
    if name == GENERIC_TARGET and f.table_like:
        return True
    if name == UNNAMED_TARGET:
        return f.table_like or f.has_top
    return name == f.category.lower() or name in (n.lower() for n in f.names)


@dataclass(frozen=True, kw_only=True)
class Candidate:
    id: str
    score: float  # in the frame the ranking used
    scores: dict[str, float]  # per frame
    reasons: tuple[str, ...]
    named: bool  # answers to the target's name (not only a table-like fallback)
    approx: float = 0.0  # the potential() score at its centre, to compare with unseen places


@dataclass(frozen=True, kw_only=True)
class Grounding:
    """Candidates best first in each frame, and whether the frames disagree."""

    by_frame: dict[str, list[Candidate]]
    ambiguous: bool
    frame_sensitive: bool  # some node's direction depends on the frame
    references_seen: bool  # every furniture reference has been perceived
    probe_scores: list[float] = field(default_factory=list)  # potential() at the probes
    # where on each candidate's top the description puts the object (its place cues)
    places: dict[str, tuple[float, float]] = field(default_factory=dict)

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


def candidate_order(
    g: Grounding, mode: str, pose: Pose, positions: dict[str, tuple[float, float]]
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
            place_m=list(g.places[cid]) if cid in g.places else [],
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
        return Candidate(
            id=cid,
            score=scores[frame],
            scores=scores,
            reasons=tuple(reasons),
            named=c.named,
            approx=c.approx,
        )

    return Grounding(
        by_frame={
            "intrinsic": [cand(i, "intrinsic") for i in reply.intrinsic],
            "relative": [cand(i, "relative") for i in reply.relative],
        },
        ambiguous=reply.ambiguous,
        frame_sensitive=reply.frame_sensitive,
        references_seen=reply.references_seen,
        probe_scores=list(reply.probe_scores),
        places={
            c.id: (c.place_m[0], c.place_m[1]) for c in reply.candidates if len(c.place_m) == 2
        },
    )
