"""The same trial as the mesh runs, in one process without Zenoh (for tests and benchmarks).

It chains the services' own pure logic exactly as the bus does: chunker -> translator ->
per tick (simulator -> perception oracle -> behaviour) -> the oracle's snapshot verdict.
"""

from __future__ import annotations

from dataclasses import dataclass

from services.parser.chunker import chunk_text
from services.parser.vocabulary import Names
from services.perception.oracle import Oracle
from services.planner.behaviour import FetchBehaviour
from services.reasoner.grounding import ground
from services.reasoner.translator import Translation, Translator
from services.simulator.trials import Simulator
from shared import keys
from shared.schema import Odometry, Status, TrialEnd, TrialStart, VelocityCommand
from shared.world import World


@dataclass
class LocalTrial:
    status: str
    message: str
    odometry: list[Odometry]
    target_room: str
    target_furniture: str
    objects_in_view: list[str]
    success: bool


def run_local(
    world: World,
    scenario: str,
    text: str,
    mode: str = "paper",
    max_sim_s: float = 300.0,
    robot: str = "local",
    trial: str = "t",
) -> LocalTrial:
    chunks = chunk_text(text, Names.from_world(world))
    t = (
        Translator(world).translate(chunks.chunks, text)
        if chunks.ok
        else Translation(Status.UNPARSEABLE, chunks.message, instruction_kind="")
    )

    def local_ground(target, nodes, furniture, entry, room_id, current, probes=None):
        room = world.room(room_id)
        return ground(
            target,
            nodes,
            furniture,
            entry,
            room.bounds,
            current,
            lambda f: room.contains(f.center_x_m, f.center_y_m),
            probes,
        )

    behaviour = FetchBehaviour(world, t.chain(robot, trial), mode, local_ground)
    simulator, oracle = Simulator(world, scenario, max_sim_s), Oracle(world, scenario)
    start = TrialStart(robot=robot, trial=trial, text=text, scenario=scenario, mode=mode)
    oracle.start_trial(robot, start)
    publications = simulator.start(robot, start)
    odom: list[Odometry] = []
    end: TrialEnd | None = None
    while end is None:
        for stream, msg in publications:
            if stream == keys.ODOM:
                odom.append(msg)
            elif stream == keys.TRIAL_END:
                end = msg  # the simulator's time budget ran out
        if end is not None:
            break
        percepts = oracle.percepts(robot, odom[-1])
        v, w = behaviour.step(percepts)
        if behaviour.outcome is not None:
            end = behaviour.outcome.trial_end(robot, trial, percepts.stamp_s)
            break
        publications = simulator.command(
            robot,
            VelocityCommand(
                robot=robot,
                trial=trial,
                stamp_s=percepts.stamp_s,
                tick=percepts.tick,
                v_mps=v,
                w_radps=w,
            ),
        )
    snap = oracle.snapshot(robot, end)
    return LocalTrial(
        snap.status,
        snap.message,
        odom,
        end.target_room,
        end.target_furniture,
        list(snap.objects_in_view),
        snap.success,
    )
