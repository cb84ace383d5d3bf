"""Per-robot state is bounded: the simulator's bodies, the perception's and the planner's
state of robots that went idle are freed after the idle time, so 200 made-up robot names
leave the nodes' memory where it was; a mesh with a robot list keeps none for them at all."""

from __future__ import annotations

import gc
import tracemalloc

from services.experiment.inprocess import build_nodes
from shared import keys
from shared.graph import load_graph
from shared.memory_bus import MemoryBus
from shared.node import IDLE_S, SWEEP_S
from shared.schema import ErrorEvent, TrialStart
from shared.worlds import Worlds

STATEFUL = ("simulator", "perception", "planner", "parser")


def mesh() -> MemoryBus:
    graph = load_graph()
    return MemoryBus(graph, build_nodes(graph, Worlds()))


def visit(bus: MemoryBus, names: list[str]) -> None:
    """Each robot starts a trial: a body, odometry, percepts and a waiting planner."""
    for name in names:
        start = TrialStart(
            robot=name, trial=f"{name}-t", text="x", world="two_room_home", scenario="fork"
        )
        bus.publish(name, keys.TRIAL_START, start)
    bus.run()


def state_sizes(bus: MemoryBus) -> dict[str, int]:
    nodes = {n.id: n for _, n in bus.nodes}
    return {
        "simulator": len(nodes["simulator"].sim.robots),
        "perception": len(nodes["perception"].oracle.robots) + len(nodes["perception"].held),
        "planner": len(nodes["planner"].robots) + len(nodes["planner"].early),
        "heard": sum(len(n.last_heard) for n in nodes.values()),
    }


def sweep_past_idle(bus: MemoryBus) -> None:
    for _ in range(int(IDLE_S / SWEEP_S) + 2):
        for _spec, node in bus.nodes:
            assert node.sweep() == []  # forgetting sends nothing
    bus.run()


def current_bytes() -> int:
    gc.collect()
    return tracemalloc.get_traced_memory()[0]


def test_200_fake_robots_leave_the_nodes_memory_where_it_was():
    bus = mesh()
    visit(bus, [f"warm{i}" for i in range(5)])  # the home's caches, loaded once
    sweep_past_idle(bus)
    assert state_sizes(bus) == {"simulator": 0, "perception": 0, "planner": 0, "heard": 0}
    tracemalloc.start()
    try:
        before = current_bytes()
        visit(bus, [f"fake{i}" for i in range(200)])
        grown = current_bytes() - before
        sizes = state_sizes(bus)
        assert sizes["simulator"] == 200 and sizes["perception"] == 200, sizes
        sweep_past_idle(bus)
        left = current_bytes() - before
    finally:
        tracemalloc.stop()
    assert state_sizes(bus) == {"simulator": 0, "perception": 0, "planner": 0, "heard": 0}
    assert grown > 1_000_000  # 200 bodies and states are real memory ...
    print(f"200 robots: {grown} bytes, {left} bytes left after the idle time")
    assert left < grown * 0.05, (grown, left)  # ... and it is given back


def test_a_mesh_with_a_robot_list_keeps_nothing_for_other_names():
    bus = mesh()
    for _spec, node in bus.nodes:
        node.served = frozenset({"robot1"})
    errors: list[str] = []
    bus.tap(lambda k, p: errors.append(k) if "/error/" in k else None)
    visit(bus, [f"fake{i}" for i in range(200)] * 2)
    assert state_sizes(bus) == {"simulator": 0, "perception": 0, "planner": 0, "heard": 0}
    # one error event per node and name (the second round is not reported again)
    nodes_with_trial_start = 3  # simulator, perception, planner
    assert len(errors) == 200 * nodes_with_trial_start
    assert all(k.startswith("fetch/unknown/error/") for k in errors)
    from shared.codec import decode

    ev = decode(bus_last_error(bus, errors), ErrorEvent)
    assert ev.error == "unknown_robot"


def bus_last_error(bus: MemoryBus, errors: list[str]) -> bytes:
    payloads: list[bytes] = []
    bus.tap(lambda k, p: payloads.append(p) if "/error/" in k else None)
    bus.publish("fake_last", keys.TRIAL_START, TrialStart(
        robot="fake_last", trial="t", text="x", world="two_room_home", scenario="fork"
    ))  # fmt: skip
    bus.run()
    return payloads[0]
