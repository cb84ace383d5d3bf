"""The parser node: ``instruction`` in; ``trial/start`` and ``chunks`` out.

The parser is the front door of a trial: it accepts an instruction (msgpack or plain UTF-8
from the ``zenoh`` CLI), gives it a trial id when it has none, settles the trial's home and
scenario (an instruction that names none runs the ones the mesh was started with), announces
the trial on ``trial/start`` and publishes the chunk tree (status ``unparseable`` when none
is found, so the rest of the mesh ends the trial cleanly). An instruction naming a home or
scenario the mesh does not have, or a bad mode, is refused with an error event, and so is
an instruction for a robot that is busy with another trial (``busy``: the sender sees it on
``fetch/<robot>/error/parser``; the running trial goes on) or one naming a trial that has
already run.
"""

from __future__ import annotations

import itertools
import time

from services.parser.chunker import chunk_text
from services.parser.vocabulary import Names
from shared import keys
from shared.errors import UnknownId, WorldFileError
from shared.node import Node, Out
from shared.schema import ChunkTree, Instruction, Status, TrialEnd, TrialStart
from shared.trial_guard import TrialGuard
from shared.world import World
from shared.worlds import Worlds

MODES = ("paper", "verified")


class ParserNode(Node):
    id = "parser"

    def __init__(self, worlds: Worlds, default_scenario: str = "") -> None:
        super().__init__()
        self.worlds, self.default_scenario = worlds, default_scenario
        self._names: dict[int, Names] = {}
        self._counter = itertools.count(1)
        self.trials = TrialGuard()

    def names(self, world: World) -> Names:
        key = id(world)
        if key not in self._names:
            self._names[key] = Names.from_world(world)
        return self._names[key]

    def _trial_id(self, robot: str) -> str:
        return f"{robot}-{time.strftime('%Y%m%dT%H%M%S', time.gmtime())}-{next(self._counter)}"

    def _scenario(self, ins: Instruction, world_id: str) -> str:
        if ins.scenario:
            return ins.scenario
        if world_id == self.worlds.default and self.default_scenario:
            return self.default_scenario
        return ""

    def on_instruction(self, ins: Instruction) -> list[Out]:
        robot = ins.robot
        key_expr = keys.key(robot, keys.INSTRUCTION)

        def refuse(detail: str) -> list[Out]:
            return [self.error(robot, key_expr, "bad_instruction", detail, ins.trial)]

        if ins.mode not in MODES:
            return refuse(f"mode must be one of {MODES}, got {ins.mode!r}")
        world_id = ins.world or self.worlds.default
        try:
            world = self.worlds.get(world_id)
        except (UnknownId, WorldFileError) as exc:
            return refuse(str(exc))
        scenario = self._scenario(ins, world_id)
        if not scenario:
            known = ", ".join(s.id for s in world.scenarios)
            return refuse(f"name a scenario of the home {world_id!r} (its scenarios: {known})")
        try:
            world.scenario(scenario)
        except UnknownId as exc:
            return refuse(f"{exc} in the home {world_id!r}")
        trial = ins.trial or self._trial_id(robot)
        busy = self.trials.refusal(robot, trial)
        if busy:
            return [self.error(robot, key_expr, "busy", busy, trial)]
        self.trials.start(robot, trial)
        text = ins.text[: Instruction.MAX_TEXT_CHARS]
        result = chunk_text(ins.text, self.names(world))
        return [
            (
                keys.TRIAL_START,
                TrialStart(
                    robot=robot,
                    trial=trial,
                    text=text,
                    world=world_id,
                    scenario=scenario,
                    mode=ins.mode,
                    object=ins.object[: Instruction.MAX_TEXT_CHARS],
                ),
            ),
            (
                keys.CHUNKS,
                ChunkTree(
                    robot=robot,
                    trial=trial,
                    text=text,
                    world=world_id,
                    chunks=result.chunks,
                    status=Status.RUNNING if result.ok else Status.UNPARSEABLE,
                    message=result.message,
                    place=result.place,
                    telling=result.telling,
                ),
            ),
        ]

    def on_trial_end(self, msg: TrialEnd) -> list[Out]:
        self.trials.end(msg.robot, msg.trial)
        return []

    def forget(self, robot: str) -> list[Out]:
        self.trials.forget(robot)
        return []
