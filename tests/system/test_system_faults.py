"""Faults are visible: a reasoner that is down or broken gives a clear trial status, never a
silent local answer; local grounding only when asked for, and then said in the record; a
chain naming a place the home lacks ends the trial at once."""

from __future__ import annotations

import socket
from pathlib import Path

import pytest

from services.experiment.client import MeshClient
from services.experiment.inprocess import InMemoryMesh
from services.experiment.watch import TrialRequest
from services.mesh.__main__ import wait_alive
from services.mesh.processes import Launcher
from services.planner.node import PlannerNode
from services.reasoner.node import ReasonerNode
from shared import keys
from shared.bus import open_client
from shared.schema import RdtChain, RdtNode, Status
from shared.worlds import Worlds

FIG1 = "the fork is in the living room on the right on the table to the right side behind the couch"
REQ = TrialRequest(id="fig1", scenario="fork", text=FIG1, mode="paper")


class BrokenReasoner(ReasonerNode):
    def answer_ground(self, q):
        raise RuntimeError("histogram of forces unavailable")


class AtticReasoner(ReasonerNode):
    def on_chunks(self, tree):
        chain = RdtChain(
            robot=tree.robot,
            trial=tree.trial,
            status=Status.RUNNING,
            message="",
            instruction_kind="static",
            room="attic",
            object="fork",
            nodes=[RdtNode(reference="NONE", direction="front", target="table")],
        )
        return [(keys.RDT, chain)]


def mesh_with(*swap) -> InMemoryMesh:
    mesh = InMemoryMesh(Worlds())
    nodes = [n for n in mesh.bus.nodes if n[1].id not in {s.id for s in swap}]
    from shared.memory_bus import MemoryBus

    mesh.bus = MemoryBus(mesh.bus.graph, [n for _, n in nodes] + list(swap))
    mesh.bus.tap(mesh._on)
    return mesh


def test_a_broken_reasoner_aborts_the_trial_saying_why():
    rec = mesh_with(BrokenReasoner(Worlds())).run(REQ)
    assert rec.status == Status.ABORTED and not rec.success
    assert "grounding failed" in rec.message and "histogram of forces unavailable" in rec.message
    assert not rec.local_grounding


def test_local_grounding_only_when_asked_and_then_recorded():
    worlds = Worlds()
    local = ReasonerNode(worlds).answer_ground
    rec = mesh_with(BrokenReasoner(worlds), PlannerNode(worlds, local=local)).run(REQ)
    assert rec.status == Status.SUCCEEDED and rec.local_grounding


def test_a_missing_reasoner_ends_the_trial_clearly_in_memory():
    rec = InMemoryMesh(Worlds(), without=("reasoner",)).run(REQ)
    assert rec.status == Status.ABORTED and "nothing in flight" in rec.message


def test_a_chain_naming_a_room_the_home_lacks_ends_the_trial_at_once():
    rec = mesh_with(AtticReasoner(Worlds())).run(REQ)
    assert rec.status == Status.UNGROUNDED and "attic" in rec.message
    assert rec.sim_duration_s == 0.0  # at the first tick, not at the 300 s timeout


def _endpoint() -> str:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return f"tcp/127.0.0.1:{s.getsockname()[1]}"


@pytest.mark.timeout(90)
def test_a_reasoner_that_is_down_is_named_in_the_trial_status(tmp_path: Path):
    router = _endpoint()
    launcher = Launcher(router, run_dir=tmp_path, recordings=tmp_path / "rec", scenario="fork")
    names = [n for n in launcher.expected() if n != "reasoner"]
    launcher.start(names)
    try:
        assert set(names) <= wait_alive(router, names)
        session = open_client(router=router)
        client = MeshClient(session, "faultbot", "two_room_home")
        try:
            rec = client.run(REQ, timeout_s=30, stall_s=3, recording_wait_s=5)
        finally:
            client.close()
            session.close()
        assert rec.status == Status.ABORTED
        assert "not alive: reasoner" in rec.message, rec.message
    finally:
        launcher.stop()
