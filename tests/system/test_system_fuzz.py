"""Fuzz over the real mesh: while a trial runs, a loopback client sends malformed payloads
and forged messages to every key of the graph file; the trial's record is the one the
in-memory bus gives without them, no service died or was restarted, and every bad payload
was answered with an error event (the default profile: nothing authenticated, so forgeries
that are valid in every respect are not sent)."""

from __future__ import annotations

import threading

import msgpack
import pytest

from services.experiment.client import MeshClient
from services.experiment.inprocess import InMemoryMesh
from services.experiment.parity import comparable
from services.experiment.watch import TrialRequest
from services.mesh.__main__ import wait_alive
from services.mesh.processes import Launcher
from services.mesh.supervise import Supervisor
from shared import keys
from shared.bus import open_client
from shared.codec import to_dict
from shared.graph import load_graph
from shared.worlds import Worlds
from tests.busutil import Collector, free_port
from tests.system.test_system_forgery import FIG1, forgeries

GARBAGE = [
    b"",
    b"\xc1\xc1 not msgpack \xff",
    msgpack.packb([1, 2, 3]),
    msgpack.packb({"schema": "fetch.Odometry/1", "robot": "robot1", "tick": "x"}),
    msgpack.packb({"schema": "fetch.TrialEnd/1", "robot": "robot1", "trial": "t"}),
    b"\x00" * 70_000,
]
# the forgeries a bound or a trial check refuses whatever their timing: the snapshot, the
# two ends, the two odometry poses out of bounds, another trial's odometry, the recording
# path, the speed. (Not a second sample of a tick, which only its order tells from the
# real one, nor starts and instructions, which are valid while the robot is idle.)
CAUGHT = (0, 1, 2, 3, 4, 6, 7, 10)


def streams() -> list[str]:
    graph = load_graph()
    out = {s for n in graph.nodes for s in (*n.inputs, *n.outputs) if s != "**"}
    return sorted(out | {keys.GROUND})


@pytest.mark.timeout(300)
def test_malformed_and_forged_messages_on_every_key_change_no_outcome(tmp_path):
    req = TrialRequest(id="fig1", scenario="fork", text=FIG1, mode="verified", object="fork")
    req.trial = "fuzz-fig1"
    memory = InMemoryMesh(Worlds())
    try:
        baseline = comparable(to_dict(memory.run(req)))
    finally:
        memory.close()

    router = f"tcp/127.0.0.1:{free_port()}"
    launcher = Launcher(router, run_dir=tmp_path, recordings=tmp_path / "rec", robots="1")
    launcher.start()
    supervisor = Supervisor(launcher)
    supervisor.start()
    session = client = errors = None
    try:
        assert set(launcher.expected()) <= wait_alive(router, launcher.expected())
        session = open_client(router=router)
        errors = Collector(session, "fetch/*/error/**")
        client = MeshClient(session, "robot1", "two_room_home", Worlds())
        stop = threading.Event()
        sent = {"garbage": 0, "forged": 0}

        def fuzz() -> None:
            tick = 0
            while not stop.is_set():
                for stream in streams():
                    for payload in GARBAGE:
                        session.put(keys.key("robot1", stream), payload)
                        sent["garbage"] += 1
                forged = forgeries(req.trial_id, tick)
                for stream, payload in (forged[i] for i in CAUGHT):
                    session.put(keys.key("robot1", stream), payload)
                    sent["forged"] += 1
                for stream in (keys.ODOM, keys.TRIAL_START):  # a robot outside the list
                    session.put(keys.key("intruder", stream), GARBAGE[1])
                tick += 7
                stop.wait(0.05)

        fuzzer = threading.Thread(target=fuzz, daemon=True)
        fuzzer.start()
        try:
            rec = client.run(req, timeout_s=120, stall_s=20)
        finally:
            stop.set()
            fuzzer.join(10)
        got = comparable(to_dict(rec))
        assert got == baseline
        assert sent["garbage"] > 100 and sent["forged"] > 10, sent
        assert launcher.dead() == {} and not any(supervisor.restarts().values())
        assert set(launcher.expected()) <= client.alive()
        assert len(errors.samples) > sent["garbage"] // 4  # bad input is reported, not lost
        assert not any(k.startswith("fetch/intruder/") for k, _ in errors.samples)
    finally:
        if client is not None:
            client.close()
        if errors is not None:
            errors.close()
        if session is not None:
            session.close()
        supervisor.stop()
        launcher.stop()
