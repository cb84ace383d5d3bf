"""Ground an RDT chain in perceived furniture: rank candidate targets, in both frames.

Each node gives every candidate a degree in [0, 1] (:mod:`relations`: the histogram of
forces for furniture relations, bearings for ROBOT nodes, the room's extent for ROOM and
WALL nodes; :mod:`sizes` and :mod:`among` for SIZE and AMONG nodes, which compare the
candidates of the target's kind); a candidate's score is the product of
``0.05 + 0.95 * degree`` over the nodes (a soft AND that never zeroes out a candidate), in
the intrinsic and in the relative frame.
Places not yet seen are rated by :func:`potential.potential`.

The result flags ``ambiguous`` when the two frames put different items first (or the pick
holds in one frame and hardly in the other), and :meth:`Grounding.tied` names the items a
description fits about equally (a tie only looking can break). The result types, the visiting
order and the wire form are the shared contract, :mod:`shared.grounding`.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Mapping

import numpy as np

from services.reasoner.among import among_degree
from services.reasoner.places import Anchor, end_degree
from services.reasoner.potential import potential
from services.reasoner.relations import (
    FRAME_FREE,
    FRAME_RATIO,
    furniture_degree,
    node_viewer,
    robot_degree,
    room_degree,
)
from services.reasoner.room_walls import shared_wall_degree
from services.reasoner.sizes import size_degree
from services.reasoner.telling import telling_degree
from shared.errors import GroundingRefused
from shared.geometry import Box
from shared.grounding import FRAMES, UNNAMED_TARGET, Candidate, Grounding, matches
from shared.schema import FurniturePercept, ObjectPercept, Pose, RdtNode, TellingCue

OTHER_KIND_FIT = 0.5  # an item that answers to the name said but is of another kind


def ground(
    target: str,
    nodes: list[RdtNode],
    furniture: list[FurniturePercept],
    entry: Pose,
    room: Box,
    current: Pose | None = None,
    in_room: Callable[[FurniturePercept], bool] = lambda f: True,
    probes: np.ndarray | None = None,
    rooms: Mapping[str, Box] | None = None,
    sensor_height_m: float = math.inf,
    deadline: float | None = None,
    telling: list[TellingCue] | None = None,
    objects: list[ObjectPercept] | None = None,
    ends: list[Anchor] | None = None,
    room_view: Pose | None = None,
) -> Grounding:
    """Rank candidates for ``target`` among ``furniture`` in both frames; with ``probes``
    (N x 2 points), also how promising each of those places is (:func:`potential`).
    ``rooms``: every room's outline by id, for a side named by another room (``room_walls``).
    A support the words do not name (:data:`UNNAMED_TARGET`) is any item with a top the
    sensor, at ``sensor_height_m``, looks down on (not the top of a tall bookcase).
    ``deadline`` (``time.monotonic()`` seconds): past it, :class:`GroundingRefused` is
    raised between candidates rather than a late answer given. ``telling``: what the words
    say lies on the target (or not), judged from the small ``objects`` seen
    (:mod:`telling`). ``ends``: the points the words say the target stands near, or away
    from (another item's end, "at the end of the sofa, the end by the door"; a door, "the
    nightstand nearest the kitchen door"): a candidate, and an unseen place, is rated by
    where it stands from them (:func:`places.end_degree`). ``room_view``: the viewpoint of
    the room's own regions ("the far corner"), when it is not ``entry``
    (:meth:`shared.world_model.World.doorway_view`)."""
    rooms = rooms or {}
    memory = {f.id: f for f in furniture}
    nodes = [n for n in nodes if n.reference != "NONE"]
    named = [f for f in furniture if matches(f, target) and in_room(f)]
    if target == UNNAMED_TARGET:
        named = [f for f in named if f.table_like or f.height_m < sensor_height_m]
    cands = named or [f for f in furniture if f.table_like and in_room(f)]
    # "the side table" where a side table and an end table also called a side table are
    # seen: the item of that very kind fits better than one that only answers to the name
    of_kind = any(f.category.lower() == target.lower() for f in named)
    refs = {n.reference_object for n in nodes if n.reference == "FURNITURE"}
    refs |= {n.viewer_object for n in nodes if n.reference == "FURNITURE" and n.viewer_object}
    # a reference of the target's own kind ("next to the other counter") is seen once two
    # items of that kind are: one may be the target, the other its reference
    refs_seen = all(
        sum(matches(f, r) for f in furniture) >= (2 if r == target else 1) for r in refs
    )
    sensitive = any(
        n.reference == "FURNITURE" and n.direction not in FRAME_FREE and not n.frame for n in nodes
    )
    scored: dict[str, list[Candidate]] = {fr: [] for fr in FRAMES}
    for c in cands:
        if deadline is not None and time.monotonic() > deadline:
            done = len(scored[FRAMES[0]])
            raise GroundingRefused(
                f"grounding deadline passed after {done} of {len(cands)} candidates"
            )
        # what tells the target apart whatever the frame: another item's end, what lies on it
        near_end = float(end_degree(np.array([[c.center_x_m, c.center_y_m]]), ends or [])[0])
        told = [(telling_degree(c, cue, objects or []), cue.phrase) for cue in telling or ()]
        per_frame: dict[str, tuple[float, list[str]]] = {}
        for frame in FRAMES:
            score, reasons = 1.0, []
            for node in nodes:
                if node.reference == "FURNITURE":
                    view = node_viewer(node, furniture, entry)
                    deg, why = furniture_degree(c, node, memory, node.frame or frame, view)
                elif node.reference == "ROBOT":  # after a dynamic description's moves: now
                    view = current or entry
                    deg = robot_degree(c, node.direction, view, node.slight)
                    why = f"{node.direction} of the robot" + ("" if current else " at the entry")
                elif node.reference == "SIZE":
                    deg = size_degree(c, node.direction, cands, node.height_m)
                    why = f"the {node.direction} one"
                elif node.reference == "AMONG":
                    deg = among_degree(c, node.direction, cands, room_view or entry, room)
                    why = f"the {node.direction} one of its kind"
                elif node.reference == "WALL" and node.direction == "shared":
                    deg = shared_wall_degree(c, node, room, rooms)
                    why = f"on the {node.reference_object} side"
                elif node.reference in ("ROOM", "WALL"):
                    deg = room_degree(c, node, room_view or entry, room, node.reference == "WALL")
                    why = f"{node.direction} of the room" + (
                        " wall" if node.reference == "WALL" else ""
                    )
                else:
                    continue
                if node.negated:
                    deg, why = 1.0 - deg, f"not {why}"
                score *= 0.05 + 0.95 * deg
                reasons.append(f"{why}: {deg:.2f}")
            robot_nodes = any(n.reference == "ROBOT" for n in nodes)
            if current is not None and not robot_nodes:  # "...and you'll find it": ahead
                deg = robot_degree(c, "front", current)
                dist = math.hypot(c.center_x_m - current.x_m, c.center_y_m - current.y_m)
                score *= (0.05 + 0.95 * deg) * math.exp(-dist / 4.0)
                reasons.append(f"ahead after the last move: {deg:.2f}")
            if ends:
                score *= 0.05 + 0.95 * near_end
                reasons.append(
                    f"where {', '.join(sorted({a.name for a in ends}))} said: {near_end:.2f}"
                )
            for deg, phrase in told:
                score *= 0.05 + 0.95 * deg
                reasons.append(f"'{phrase}': {deg:.2f}")
            if not named:
                score *= 0.3
                reasons.append(f"not a {target}")
            elif of_kind and c.category.lower() != target.lower():
                score *= OTHER_KIND_FIT
                reasons.append(f"a {c.category}, also called {target}")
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
                rooms,
                room_view,
            )[0]
        )
        approx *= 1.0 if named else 0.3
        approx *= (0.05 + 0.95 * near_end) if ends else 1.0
        for frame in FRAMES:
            scored[frame].append(
                Candidate(
                    id=c.id,
                    score=per_frame[frame][0],
                    scores=scores,
                    reasons=tuple(per_frame[frame][1]),
                    named=bool(named),
                    approx=approx,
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
        else (
            potential(target, nodes, furniture, entry, room, current, probes, rooms, room_view)
            * (0.05 + 0.95 * end_degree(np.asarray(probes, float), ends or []))
        ).tolist()
    )
    return Grounding(
        by_frame=scored,
        ambiguous=ambiguous,
        frame_sensitive=sensitive,
        references_seen=refs_seen,
        probe_scores=probe_scores,
    )
