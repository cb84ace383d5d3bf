"""Sub-task 2 of a static description, the active search: look where a better candidate
could still be, until none could (grounding asked of the reasoner, through ``ground_fn``).

Mixed into :class:`services.planner.behaviour.FetchBehaviour`.
"""

from __future__ import annotations

import math
from collections.abc import Generator

import numpy as np

from shared.grounding import GENERIC_TARGET, TIE_SHARE, UNNAMED_TARGET, Grounding
from shared.schema import Pose
from shared.world import Room

Command = tuple[float, float]
MAX_LOOKOUTS = 8
MIN_GAIN = 0.5  # turn toward unseen places only when they promise this much
PROMISE_MARGIN = 1.0 / TIE_SHARE  # an unseen place must promise to beat the best seen, not tie it
MIN_PROMISING_CELLS = 3  # fewer unseen promising cells than this cannot hide a table


class Search:
    """Grounding and the search for the best candidate (needs the behaviour's state)."""

    def _grounded(self, room: Room, target: str, entry: Pose, current: Pose | None) -> Grounding:
        key = (self.map_version, current, len(self.memory.objects))
        if self._grounding is None or self._grounding[0] != key:
            g = self.ground_fn(
                target,
                self.chain.nodes,
                list(self.memory.furniture.values()),
                entry,
                room.id,
                current,
                self.coverage.pts if self.coverage is not None else None,
                list(self.memory.objects.values()),
            )
            self._grounding = (key, g)
        return self._grounding[1]

    def _promise(self, g: Grounding, tried: set[str], room: Room) -> tuple[bool, np.ndarray]:
        """(sure, weight): sure when nothing still unseen could hold a better candidate than
        the best one seen; weight = how promising each unseen cell still is (0 = not)."""
        assert self.coverage is not None
        unseen = ~self.coverage.seen
        if self.mode == "verified" and self._holder_of_object(room) not in (None, *tried):
            return True, np.zeros(len(unseen))
        left = [c for c in g.ranked("intrinsic") if c.id not in tried]
        if not g.references_seen:  # look for the reference itself, anywhere unseen
            return False, unseen.astype(float)
        if self.chain.target not in (GENERIC_TARGET, UNNAMED_TARGET) and not any(
            c.named for c in left
        ):
            return False, unseen.astype(float)  # nothing of the kind named seen yet: look on
        bar = max((c.approx for c in left), default=0.0)
        hope = np.asarray(g.probe_scores, float) if g.probe_scores else np.ones(len(unseen))
        weight = np.where(unseen & (hope > PROMISE_MARGIN * bar + 1e-3), hope, 0.0)
        if np.count_nonzero(weight) < MIN_PROMISING_CELLS:  # too small to hide a table
            weight[:] = 0.0
        sure = bool(left) and left[0].named and not weight.any()
        return sure, weight

    def _find(
        self, room: Room, target: str, entry: Pose, current: Pose | None, tried: set[str]
    ) -> Generator[Command, None, Grounding | None]:
        """Active search: look where a better candidate could still be, until none could
        (the best place is then known), turning toward or going to the most promising
        unseen places."""

        def sure() -> bool:
            return self._promise(self._grounded(room, target, entry, current), tried, room)[0]

        scans, visited = 0, []
        for _ in range(3 * MAX_LOOKOUTS):
            g = self._grounded(room, target, entry, current)
            done, weight = self._promise(g, tried, room)
            if done or not weight.any():
                break
            heading, gain = self.coverage.best_heading(*self.pose[:2], weight)
            if gain >= MIN_GAIN and scans < 2:  # a look around, then move on
                scans += 1
                self._set(behaviour="scan", detail="turning toward what is not yet seen")
                yield from self._sweep(heading, room, until=sure)
                continue
            scans = 0
            if not (yield from self._look_out(weight, visited, room, until=sure)):
                break
        g = self._grounded(room, target, entry, current)
        left = [c for c in g.ranked("intrinsic") if c.id not in tried]
        return g if left else None

    def _look_out(
        self, weight: np.ndarray, visited: list[tuple[float, float]], room: Room, until=None
    ) -> Generator[Command, None, bool]:
        """Go to the lookout showing the most ``weight`` not seen yet, and look where that
        weight is; none near a lookout gone to or tried before (``visited`` collects them:
        a lookout that showed nothing shows nothing the second time). False when there is
        none."""
        spot = self.coverage.best_lookout(
            *self.pose[:2],
            lambda x, y: (
                self.grid.free(x, y)
                and not any(math.hypot(x - fx, y - fy) < 0.5 for fx, fy in visited)
            ),
            weight,
        )
        if spot is None:
            return False
        visited.append(spot)
        self._set(behaviour="look_out", detail=f"to ({spot[0]:.1f}, {spot[1]:.1f})")
        if (yield from self._goto(spot, tolerance_m=0.3, until=until)):
            heading, gain = self.coverage.best_heading(*self.pose[:2], weight)
            if gain > 0 and not (until is not None and until()):
                yield from self._sweep(heading, room, until=until)
        return True

    def _explore(self, room: Room) -> Generator[Command, None, bool]:
        """Verified mode, every candidate and every top seen tried in vain: look at what of
        the room is still unseen, promising or not, as a person looks round the whole room
        before saying it is not there (a side table behind an armchair). True when it
        showed furniture not known before."""
        assert self.coverage is not None
        known, visited = set(self.memory.furniture), []

        def found() -> bool:
            return bool(set(self.memory.furniture) - known)

        for _ in range(MAX_LOOKOUTS):
            weight = (~self.coverage.seen).astype(float)
            if found() or not weight.any():
                break
            heading, gain = self.coverage.best_heading(*self.pose[:2], weight)
            if gain >= MIN_GAIN:
                self._set(behaviour="scan", detail="looking round the rest of the room")
                yield from self._sweep(heading, room)
            if found() or not (yield from self._look_out(weight, visited, room)):
                break
        return found()
