"""The mesh in one process: the graph's nodes on the in-memory lock-step bus.

The very node objects the service processes run (``deploy/graph.yaml`` names their classes),
wired by :class:`shared.memory_bus.MemoryBus`, with every message through the msgpack codec;
a trial is followed by the same :class:`~services.experiment.watch.TrialWatch` the Zenoh
client uses. There is no second chain of the services' logic here.
"""

from __future__ import annotations

import dataclasses
import time
from pathlib import Path

from services.experiment.watch import TrialRequest, TrialWatch
from shared import keys
from shared.graph import Graph, load_graph
from shared.memory_bus import MemoryBus
from shared.node import Node
from shared.schema import Instruction, Odometry, Status, TrialEnd, TrialRecord
from shared.world import World
from shared.worlds import Worlds

NODES = ("parser", "reasoner", "planner", "simulator", "perception")


def build_nodes(
    graph: Graph,
    worlds: Worlds,
    max_sim_s: float = 300.0,
    recordings: Path | None = None,
    without: tuple[str, ...] = (),
) -> list[Node]:
    """The mesh's nodes, as the service processes build them (the recorder with
    ``recordings``); ``without`` leaves some out (a mesh with a node down)."""
    args = {
        "parser": lambda cls: cls(worlds),
        "reasoner": lambda cls: cls(worlds),
        "planner": lambda cls: cls(worlds),
        "simulator": lambda cls: cls(worlds, max_sim_s),
        "perception": lambda cls: cls(worlds),
    }
    nodes = [args[n](graph.node(n).node_class()) for n in NODES if n not in without]
    if recordings is not None and "recorder" not in without:
        from services.recorder.rerun_log import Recorder  # the runner may load what it runs

        recorder = Recorder(recordings, worlds.load_default(), sparse=True, worlds=worlds)
        nodes.append(graph.node("recorder").node_class()(recorder))
    return nodes


class InMemoryMesh:
    """Runs trials one after another on one in-memory bus (its nodes keep their state
    between trials, as the services do)."""

    def __init__(
        self,
        worlds: Worlds,
        max_sim_s: float = 300.0,
        recordings: Path | None = None,
        without: tuple[str, ...] = (),
        graph: Graph | None = None,
    ) -> None:
        self.worlds = worlds
        graph = graph or load_graph()
        self.bus = MemoryBus(graph, build_nodes(graph, worlds, max_sim_s, recordings, without))
        self._watch: TrialWatch | None = None
        self.last: TrialWatch | None = None  # the last trial's samples (its odometry)
        self.bus.tap(self._on)

    def _on(self, key_expr: str, payload: bytes) -> None:
        if self._watch is not None:
            self._watch.on_sample(key_expr, payload)

    def run(self, req: TrialRequest, robot: str = "robot1") -> TrialRecord:
        world = req.world or self.worlds.default
        watch = self._watch = TrialWatch(
            robot=robot, trial=req.trial_id, world=self.worlds.get(world)
        )
        t0 = time.monotonic()
        ins = Instruction(
            robot=robot,
            trial=req.trial_id,
            text=req.text,
            world=world,
            scenario=req.scenario,
            mode=req.mode,
            object=req.object,
        )
        self.bus.publish(robot, keys.INSTRUCTION, ins)
        self.bus.run()
        lost = ""
        if not watch.done:  # nothing in flight and no outcome: a node refused or failed
            lost = (
                f"the trial stopped at tick {watch.last_tick()} with nothing in flight "
                "(a node refused a message or is missing; see its error events)"
            )
            if watch.end is None:
                last = watch.odom[-1] if watch.odom else None
                end = TrialEnd(
                    robot=robot,
                    trial=req.trial_id,
                    stamp_s=last.stamp_s if last else 0.0,
                    status=Status.ABORTED,
                    message="the runner stopped a trial that had no outcome",
                )
                self.bus.publish(robot, keys.TRIAL_END, end)
                self.bus.run()
        record = watch.record(req, world, time.monotonic() - t0, lost)
        self.bus.publish(robot, keys.TRIAL_RECORD, record)
        self.bus.run()
        if watch.recording is not None:
            record = dataclasses.replace(record, recording=watch.recording.path)
        self._watch, self.last = None, watch
        return record

    def close(self) -> None:
        self.bus.close()


@dataclasses.dataclass(frozen=True, kw_only=True)
class LocalTrial:
    """One trial's record and its odometry stream."""

    record: TrialRecord
    odometry: list[Odometry]

    def __getattr__(self, name: str):  # the record's fields: status, message, success, ...
        return getattr(self.record, name)


def run_local(
    world: World,
    scenario: str,
    text: str,
    mode: str = "paper",
    trial: str = "t",
    max_sim_s: float = 300.0,
    asked: str = "",
) -> LocalTrial:
    """One trial in ``world`` on a fresh in-memory mesh (tests and benchmarks); ``asked``:
    the object the request names apart from the description."""
    mesh = InMemoryMesh(Worlds.of(world), max_sim_s=max_sim_s)
    req = TrialRequest(id=trial, scenario=scenario, text=text, mode=mode, object=asked)
    try:
        rec = mesh.run(req)
        return LocalTrial(record=rec, odometry=sorted(mesh.last.odom, key=lambda o: o.tick))
    finally:
        mesh.close()
