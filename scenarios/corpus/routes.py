"""The moves of a route description, for any home, each checked by walking it.

A route takes the doors of the shortest way to the goal room (``paths.door_path``). For each
door, from where the robot is when it gets there: a door on a side is taken by walking up to
it and turning ("go down the hall and take the door on your right", or an older speaker's
"take a right through the door"); a door straight ahead is walked through ("go through the
door ahead"); a door behind or off the way first needs a turn ("turn around"). The side of a
door is always judged from the robot's pose then, never from the start. In the goal room the
moves come from the scenario (``inside``); a robot that starts in the goal room gets only
those. Every move's phrase is walked before it is kept; a phrase that would be false (a "go
forward to the wall" stopped by furniture) gives way to the next of its pool, unless the
scenario's moves were written by hand, which must be true as written.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from scenarios.corpus import truth as T
from scenarios.corpus.assembly import TemplateError
from scenarios.corpus.walk import ORDINAL_WORDS, Blocked, Step, Walker
from shared.world import Door

if TYPE_CHECKING:
    from scenarios.corpus.generator import Generator

OUTSIDE_MOVES = (
    "hall",
    "straight",
    "turn_enter",
    "turn_enter_nth",
    "turn_hall",
    "turn_into",
    "through",
    "orient",
)
INSIDE_MOVES = ("forward", "halfway", "few_steps", "turn")
# what a move starts with, for the move before it (a "go forward" before a turn seeks doors)
_FIRST_STEP = {
    "hall": "forward",
    "straight": "forward",
    "forward": "forward",
    "few_steps": "forward",
    "halfway": "halfway",
    "through": "enter",
    "turn_enter": "turn",
    "turn_enter_nth": "turn",
    "turn_hall": "turn",
    "turn_into": "turn",
    "turn": "turn",
    "orient": "turn",
}

# (kind, side, index among the inside moves; outside 0, or which door on that side)
Move = tuple[str, str, int]


def parse_inside(sid: str, inside: list[str]) -> list[Move]:
    out = []
    for j, item in enumerate(inside):
        kind, _, side = item.partition(" ")
        if kind not in INSIDE_MOVES:
            raise TemplateError(f"{sid}: unknown inside move {item!r}")
        out.append((kind, side, j + 1))
    return out


class RouteMaker:
    """Chooses and walks the moves of one how description."""

    def __init__(self, g: Generator, rid: str, sid: str, age: str, ad: str) -> None:
        self.g, self.rid, self.sid, self.age, self.ad = g, rid, sid, age, ad
        _, self.furn, self.room = g.facts(sid)
        self.hall_names = {n.lower() for n in g.t.get("hall_names", [])}

    # --- phrases --------------------------------------------------------------------------
    def pool(self, kind: str, side: str, index: int) -> tuple[list[str], tuple[str, ...]]:
        moves = self.g.t["moves"]
        if kind == "orient":
            if side == "around":
                return moves["turn_around"][self.ad], ("move", "orient", side, self.ad)
            return moves["turn"][self.ad], ("move", "orient", side, self.ad)
        if kind in OUTSIDE_MOVES:
            return moves[kind][self.age][self.ad], ("move", kind, self.age, self.ad)
        return moves[kind][self.ad], ("move", kind, str(index), self.ad)

    def phrases(self, move: Move) -> list[str]:
        """The phrasings to try for ``move``: the slot's choice first, then the rest of its
        pool (only the choice when the scenario was written by hand)."""
        kind, side, index = move
        pool, key = self.pool(kind, side, index)
        ordered = self.g.choices(pool, self.sid, *key, rid=self.rid)
        if not self.g.spec(self.sid).hand and kind in INSIDE_MOVES:
            ordered += self.g.t.get("fallback_moves", {}).get(kind, {}).get(self.ad, [])
        name = self.g.room_name(self.room)
        nth = ORDINAL_WORDS.get(index, "") if kind == "turn_enter_nth" else ""
        return [p.format(side=side, room=name, nth=nth) for p in ordered]

    # --- walking --------------------------------------------------------------------------
    @staticmethod
    def _stub(move: Move | None) -> Step | None:
        if move is None:
            return None
        kind, side, index = move
        if _FIRST_STEP[kind] != "turn":
            return Step(kind=_FIRST_STEP[kind])
        return Step(kind="turn", side=side, ordinal=index if kind == "turn_enter_nth" else 1)

    def _try(self, w: Walker, moves: list[Move], after: Move | None) -> list[str] | None:
        """Walk ``moves`` on ``w`` (in place), choosing a true phrase for each; their
        phrases, or None (``w`` then is spoilt)."""
        out = []
        for k, move in enumerate(moves):
            nxt = self._stub(moves[k + 1] if k + 1 < len(moves) else after)
            for phrase in self.phrases(move):
                trial = w.copy()
                steps = [s for seg in phrase.split("|") for s in T.steps_of(seg)]
                try:
                    for i, s in enumerate(steps):
                        trial.step(i, s, steps[i + 1] if i + 1 < len(steps) else nxt)
                except Blocked:
                    continue
                w.__dict__.update(trial.__dict__)
                out.append(phrase)
                break
            else:
                return None
        return out

    def _door_kind(self, w: Walker) -> str:
        names = {n.lower() for n in self.g.w.room(w.room()).names}
        return "hall" if names & self.hall_names else "straight"

    def _approaches(self, w: Walker, door: Door, last: bool, walks_in: bool) -> list[list[Move]]:
        """Ways to go through ``door`` from the walker's pose, most natural first."""
        out: list[list[Move]] = []
        for turn in ("", "left", "right", "around"):
            trial = w.copy()
            if turn:
                trial.step(0, Step(kind="turn", side=turn), None)
            side = T.side_of(trial.pose, door.center)
            pre: list[Move] = [("orient", turn, 0)] if turn else []
            if side == "ahead" and trial.door_in_front() is door:
                out.append([*pre, ("through", "", 0)])
            elif side in ("left", "right"):
                order = [d.id for _, d in trial.side_doors(side)]
                if door.id not in order:
                    continue  # in the wall ahead: a turn first makes it a side door
                walk_up: Move = (self._door_kind(trial), "", 0)
                nth = order.index(door.id) + 1
                if nth > 1:  # "take the second door on your left"
                    take_nth: Move = ("turn_enter_nth", side, nth)
                    out += [[*pre, walk_up, take_nth], [*pre, take_nth]]
                elif last and self.age == "younger":
                    take: Move = ("turn_hall" if walks_in else "turn_into", side, 0)
                    out += [[*pre, walk_up, take], [*pre, take]]
                elif self.age == "older" and self.ad == "robot":
                    out += [
                        [*pre, ("turn_enter", side, 0)],
                        [*pre, walk_up, ("turn_enter", side, 0)],
                    ]
                else:
                    out += [
                        [*pre, walk_up, ("turn_enter", side, 0)],
                        [*pre, ("turn_enter", side, 0)],
                    ]
        return out

    def build(self, inside: list[Move]) -> tuple[list[Move], list[str]]:
        """The moves and phrases of the whole route (raises TemplateError when no way of
        saying it walks true)."""
        g = self.g
        path = T.door_path(g.w, self.room, self.furn.center_m)
        if path is None:
            raise TemplateError(f"{self.rid}: the {self.room} cannot be reached from the start")
        w = Walker(g.w, g.grid, goal_room=self.room)
        moves: list[Move] = []
        phrases: list[str] = []
        walks_in = bool(inside) and inside[0][0] == "forward"
        for j, door in enumerate(path.doors):
            last = j == len(path.doors) - 1
            beyond = path.rooms[j + 1]
            after = inside[0] if last and inside else None
            for approach in self._approaches(w, door, last, walks_in):
                trial = w.copy()
                said = self._try(trial, approach, after)
                if said is None:
                    continue
                through = trial.rooms[-1] == beyond or (
                    approach[-1][0] == "turn_hall" and trial.door_in_front() is door
                )
                if through:
                    w = trial
                    moves += approach
                    phrases += said
                    break
            else:
                raise TemplateError(f"{self.rid}: no true way through the {door.id}")
        said = self._try(w, inside, None)
        if said is None:
            raise TemplateError(f"{self.rid}: the moves {inside} are not passable")
        if len(moves + inside) < (2 if path.doors else 1):
            # [Move] + [Direction] + ...: a route into another room has two moves at least
            raise TemplateError(f"{self.rid}: a route of {len(moves + inside)} moves")
        return moves + inside, phrases + said


def inside_options(
    g: Generator, sc: dict[str, Any], rid: str, sid: str, ad: str
) -> list[list[Move]]:
    """The in-room moves to try: the scenario's (its slot's choice, when written by hand),
    else every candidate of the templates, the slot's choice first."""
    if sc.get("inside") is not None:
        return [parse_inside(sid, g.pick(sc["inside"], sid, "inside", ad, rid=rid))]
    pool = g.t["inside_candidates"]
    return [parse_inside(sid, c) for c in g.choices(pool, sid, "inside", ad, rid=rid)]
