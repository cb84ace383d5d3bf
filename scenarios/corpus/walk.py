"""Walking a route description: the moves a phrase prescribes and where they lead.

A route is walked on an occupancy grid of the walls and every furniture footprint, inflated
by the robot radius (``shared.occupancy.world_grid``). Until the robot is in the goal room
(without a goal room: while it is in the start room) it *seeks doors*: "go forward" before a
turn runs to the centre line of the next door on that side, and a turn before "through the
door" first walks up to that door. A door's side is judged where the robot is when it
reaches the door, from its heading then. Headings stay multiples of 90 deg.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from scenarios.corpus.records import read_word_file
from shared.geometry import pose_of, wrap_angle
from shared.occupancy import OccupancyGrid, world_grid
from shared.schema import Pose
from shared.world import ENTRY_DEPTH_M, Door, World

FEW_STEPS_M = 1.0  # "a few steps", "a little" (the reasoner's phrase dictionary agrees)
MIN_ADVANCE_M = 0.3  # a "go forward" that cannot move this far is false
SAMPLE_M = 0.02
GRID_RESOLUTION_M = 0.05
GRID_PAD_M = 0.5  # past the outer walls: a wall on the grid's edge would be clipped away
SIDE_OFFSET_M = 0.3  # a door nearer the heading line is ahead, not on a side
MAX_RUN_M = 20.0

_WORD = re.compile(r"[a-z]+")
WORDS_FILE = Path(__file__).resolve().parent / "walk_words.yaml"


def _load_words(path: Path = WORDS_FILE) -> dict[str, Any]:
    return read_word_file(path, "fetch-corpus-walk-words/1")


WORDS = _load_words()
TURN_SIDES = tuple(WORDS["turn_sides"])
ENTER_WORDS = frozenset(WORDS["enter"])
FORWARD_WORDS = frozenset(WORDS["forward"])
FEW_STEPS = tuple(WORDS["few_steps"])
ORDINALS: dict[str, int] = dict(WORDS["ordinals"])
ORDINAL_WORDS = {n: w for w, n in ORDINALS.items()}


@dataclass(frozen=True, kw_only=True)
class Step:
    """One move: ``forward`` (until the next cue, or ``distance_m``), ``halfway`` (to the
    room's middle along the heading), ``turn`` (90 deg to ``side``, 180 deg for
    ``around``), ``enter`` (through the door ahead, ``ENTRY_DEPTH_M`` into the room)."""

    kind: str
    side: str = ""
    ordinal: int = 1  # a turn to the second door on that side, ...
    distance_m: float | None = None
    to_wall: bool = False  # "go forward to the wall": what stops the robot must be a wall


def steps_of(move: str) -> list[Step]:
    """The moves one motion phrase prescribes, in order (turn first, then the translation).

    "take a right through the door" -> turn right, enter; "go forward" -> forward;
    "walk a few steps" -> forward 1 m; "go halfway into the room", "walk to the middle of
    the room" -> halfway; "go forward to the wall" -> forward, stopped by a wall;
    "turn left" -> turn left; "turn around" -> turn around; "into the living room" -> enter.
    Raises ValueError for a phrase with no move, or with two turn directions.
    """
    low = move.lower()
    ws = _WORD.findall(low)
    sides = [s for s in TURN_SIDES if s in ws]
    around = WORDS["around"]
    if around["word"] in ws and any(w in ws for w in around["with"]):
        sides.append("around")
    if len(sides) > 1:
        raise ValueError(f"two turn directions in {move!r}")
    nth = [ORDINALS[w] for w in ws if w in ORDINALS]
    steps = [Step(kind="turn", side=sides[0], ordinal=nth[0] if nth else 1)] if sides else []
    if any(w in ws for w in WORDS["halfway"]):  # "go halfway into the room" enters no door
        steps.append(Step(kind="halfway"))
    elif any(w in ENTER_WORDS for w in ws):
        steps.append(Step(kind="enter"))
    elif any(p in low for p in FEW_STEPS):
        steps.append(Step(kind="forward", distance_m=FEW_STEPS_M))
    elif not sides and any(w in FORWARD_WORDS for w in ws):
        steps.append(Step(kind="forward", to_wall=WORDS["to_wall"] in ws))
    if not steps:
        raise ValueError(f"no move in {move!r}")
    return steps


@dataclass(frozen=True, kw_only=True)
class Walk:
    """The outcome of walking a route: whether it was passable, the pose after every step
    and the rooms passed through, in order."""

    ok: bool
    reason: str
    poses: tuple[Pose, ...] = ()
    rooms: tuple[str, ...] = ()

    @property
    def final(self) -> Pose:
        return self.poses[-1]


def corpus_grid(world: World, furniture: bool = True) -> OccupancyGrid:
    """The grid routes are walked on: walls (and furniture), inflated by the robot radius."""
    return world_grid(
        world,
        world.robot.radius_m,
        resolution_m=GRID_RESOLUTION_M,
        furniture=furniture,
        pad_m=GRID_PAD_M,
    )


class Blocked(Exception):
    """A move that cannot be made (internal to the walk; :func:`walk` reports it)."""


def snap(yaw: float) -> float:
    """Turns are 90 deg in an axis-aligned home: keep headings exact multiples of 90 deg."""
    return wrap_angle(round(yaw / (math.pi / 2)) * (math.pi / 2))


class Walker:
    """A robot walking moves one at a time (copy it to try a move without committing)."""

    def __init__(
        self,
        world: World,
        grid: OccupancyGrid,
        start: Pose | None = None,
        goal_room: str | None = None,
    ) -> None:
        self.world, self.grid, self.goal_room = world, grid, goal_room
        r = world.robot
        p = start or pose_of(r.start_x_m, r.start_y_m, r.start_yaw_rad)
        self.pose = replace(p, yaw_rad=snap(p.yaw_rad))
        self.rooms: list[str] = [self.room()]
        self.walls: OccupancyGrid | None = None  # the structure alone, built when needed

    def copy(self) -> Walker:
        w = Walker.__new__(Walker)
        w.__dict__.update(self.__dict__)
        w.rooms = list(self.rooms)
        return w

    def room(self) -> str:
        r = self.world.room_at(self.pose.x_m, self.pose.y_m)
        return r.id if r else ""

    def seeking(self) -> bool:
        """Still on the way: door cues apply (see the module docstring)."""
        if self.goal_room is None:
            return self.room() == self.rooms[0]
        return self.room() != self.goal_room

    def heading(self) -> tuple[float, float]:
        return math.cos(self.pose.yaw_rad), math.sin(self.pose.yaw_rad)

    def _at(self, d: float) -> tuple[float, float]:
        hx, hy = self.heading()
        return self.pose.x_m + hx * d, self.pose.y_m + hy * d

    def advance(self, d: float) -> None:
        """Move ``d`` metres ahead; raises when the footprint would hit something."""
        n = max(1, int(math.ceil(d / SAMPLE_M)))
        for k in range(1, n + 1):
            x, y = self._at(d * k / n)
            if not self.grid.free(x, y):
                raise Blocked(
                    f"collision at ({x:.2f}, {y:.2f}) moving from "
                    f"({self.pose.x_m:.2f}, {self.pose.y_m:.2f})"
                )
        x, y = self._at(d)
        self.pose = pose_of(x, y, self.pose.yaw_rad)
        room = self.room()
        if room and room != self.rooms[-1]:
            self.rooms.append(room)

    def free_run(self, grid: OccupancyGrid | None = None) -> float:
        """How far ahead the robot can go before it would be blocked."""
        grid = grid or self.grid
        d = 0.0
        while d < MAX_RUN_M:
            x, y = self._at(d + SAMPLE_M)
            if not grid.free(x, y):
                return d
            d += SAMPLE_M
        return d

    def doors_here(self) -> tuple[Door, ...]:
        """The doors of the room the robot is in."""
        room = self.room()
        return self.world.doors_of(room) if room else ()

    def side_doors(self, side: str) -> list[tuple[float, Door]]:
        """(distance ahead to its centre line, door) of each door of this room in a wall
        alongside the robot on ``side``, nearest first."""
        hx, hy = self.heading()
        out = []
        for door in self.doors_here():
            alongside = abs(hy) > 0.5 if door.axis == "x" else abs(hx) > 0.5
            dx, dy = door.center[0] - self.pose.x_m, door.center[1] - self.pose.y_m
            along = dx * hx + dy * hy
            lateral = dx * -hy + dy * hx  # > 0: on the left
            if not alongside or along < -0.05 or abs(lateral) < SIDE_OFFSET_M:
                continue
            if (lateral > 0) == (side == "left"):
                out.append((max(along, 0.0), door))
        return sorted(out, key=lambda t: t[0])

    def door_ahead(self, side: str, ordinal: int = 1) -> float | None:
        """Distance ahead to the centre line of the ``ordinal``-th door on ``side`` (None
        if there is none)."""
        doors = self.side_doors(side)
        return doors[ordinal - 1][0] if len(doors) >= ordinal else None

    def door_in_front(self):
        """The nearest door of this room straight ahead that the robot fits through."""
        hx, hy = self.heading()
        best = None
        for door in self.doors_here():
            dx, dy = door.center[0] - self.pose.x_m, door.center[1] - self.pose.y_m
            along, lateral = dx * hx + dy * hy, dx * -hy + dy * hx
            across = abs(hx) > 0.5 if door.axis == "x" else abs(hy) > 0.5
            fits = across and along > 0.0 and abs(lateral) <= door.width_m / 2 - 0.2
            if fits and (best is None or along < best[0]):
                best = (along, door)
        return best[1] if best else None

    def step(self, i: int, s: Step, nxt: Step | None) -> None:
        """Make move ``s`` (``i``: its number, for messages; ``nxt``: the move after it)."""
        if s.kind == "forward":
            self._forward(i, s, nxt)
        elif s.kind == "halfway":
            room = self.world.room_at(self.pose.x_m, self.pose.y_m)
            if room is None:
                raise Blocked(f"step {i + 1}: outside every room")
            cx, cy = room.bounds.center
            hx, hy = self.heading()
            d = (cx - self.pose.x_m) * hx + (cy - self.pose.y_m) * hy
            if d < MIN_ADVANCE_M:
                raise Blocked(f"step {i + 1}: the room's middle is not ahead")
            self.advance(d)
        elif s.kind == "turn":
            if s.side != "around" and self.seeking() and nxt is not None and nxt.kind == "enter":
                d = self.door_ahead(s.side, s.ordinal)
                if d is None:
                    raise Blocked(f"step {i + 1}: no door {s.ordinal} on the {s.side} ahead")
                if d > 0.01:
                    self.advance(d)
            turn = {"left": math.pi / 2, "right": -math.pi / 2, "around": math.pi}[s.side]
            self.pose = replace(self.pose, yaw_rad=snap(self.pose.yaw_rad + turn))
        elif s.kind == "enter":
            door = self.door_in_front()
            if door is None:
                raise Blocked(
                    f"step {i + 1}: no door right ahead at "
                    f"({self.pose.x_m:.2f}, {self.pose.y_m:.2f})"
                )
            hx, hy = self.heading()
            if door.axis == "x":
                to_wall = (door.wall_m - self.pose.x_m) / hx
            else:
                to_wall = (door.wall_m - self.pose.y_m) / hy
            self.advance(to_wall + ENTRY_DEPTH_M)
        else:
            raise ValueError(f"unknown step {s.kind!r}")

    def _forward(self, i: int, s: Step, nxt: Step | None) -> None:
        if s.distance_m is not None:
            self.advance(s.distance_m)
            return
        d = None
        if self.seeking() and nxt is not None and nxt.kind == "turn" and nxt.side != "around":
            d = self.door_ahead(nxt.side, nxt.ordinal)
        if d is None:
            d = self.free_run()
            if s.to_wall:
                if self.walls is None:
                    self.walls = corpus_grid(self.world, furniture=False)
                if abs(self.free_run(self.walls) - d) > 0.1:
                    raise Blocked(
                        f"step {i + 1}: furniture, not a wall, stops the robot at {d:.2f} m"
                    )
        if d < MIN_ADVANCE_M:
            raise Blocked(
                f"step {i + 1} ({s.kind}): blocked at once at "
                f"({self.pose.x_m:.2f}, {self.pose.y_m:.2f})"
            )
        self.advance(d)


def walk(
    steps: list[Step],
    world: World,
    grid: OccupancyGrid | None = None,
    goal_room: str | None = None,
    start: Pose | None = None,
) -> Walk:
    """Walk the moves from ``start`` (default: the robot's start pose).

    ``forward``: while seeking doors, when the next move turns to a side with a door ahead,
    up to that door's centre line; otherwise until blocked ahead (at least
    ``MIN_ADVANCE_M``; by a wall when ``to_wall``), or exactly ``distance_m``.
    ``halfway``: to the middle of the current room along the heading. ``turn``: 90 deg
    (180 for around); while seeking doors, a turn followed by ``enter`` first walks up to
    the door on that side ("take a right through the door"). ``enter``: a door must be
    straight ahead; the robot passes it and stops ``ENTRY_DEPTH_M`` past its wall. Any
    collision of the inflated footprint fails the walk.
    """
    w = Walker(world, grid or corpus_grid(world), start, goal_room)
    poses: list[Pose] = []
    try:
        for i, s in enumerate(steps):
            w.step(i, s, steps[i + 1] if i + 1 < len(steps) else None)
            poses.append(w.pose)
    except Blocked as exc:
        return Walk(ok=False, reason=str(exc), poses=tuple(poses), rooms=tuple(w.rooms))
    return Walk(ok=True, reason="ok", poses=tuple(poses), rooms=tuple(w.rooms))
