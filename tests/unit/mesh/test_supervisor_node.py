"""The supervisor's view of the bus: which trials are in flight, and their ends when a
service dies (pure logic)."""

from __future__ import annotations

from services.mesh.supervisor_node import SupervisorNode
from shared.schema import Instruction, Status, TrialEnd
from tests.factories import trial_start


def ends(out) -> list[TrialEnd]:
    return [m for s, m in out if s == "trial/end"]


def test_a_death_ends_every_trial_in_flight_aborted_naming_the_service():
    n = SupervisorNode()
    n.on_trial_start(trial_start(trial="t1"))
    n.on_trial_start(trial_start(robot="r2", trial="u1"))
    n.on_trial_end(TrialEnd(robot="r2", trial="u1", status=Status.SUCCEEDED, message=""))
    [end] = ends(n.service_died("planner", "killed by signal 9"))
    assert (end.robot, end.trial, end.status) == ("r1", "t1", Status.ABORTED)
    assert "planner service died (killed by signal 9)" in end.message
    assert end.stamp_s == 0.0  # no stamp: the supervisor follows no ticks
    assert ends(n.service_died("planner", "again")) == []  # nothing left in flight


def test_a_trial_that_starts_while_a_service_is_down_is_ended_at_once_and_again_at_its_start():
    n = SupervisorNode()
    n.mark_down("reasoner", "killed by signal 9")
    ins = Instruction(robot="r1", trial="t1", text="x")
    [end] = ends(n.on_instruction(ins))
    assert "while a service was down: reasoner" in end.message
    [again] = ends(n.on_trial_start(trial_start(trial="t1")))  # its start came after its end
    assert again.trial == "t1" and again.status == Status.ABORTED
    assert ends(n.on_trial_start(trial_start(trial="t1"))) == []  # once
    n.service_back("reasoner")
    assert ends(n.on_instruction(Instruction(robot="r1", trial="t2", text="x"))) == []


def test_a_refused_second_instruction_does_not_hide_the_running_trial():
    n = SupervisorNode()
    n.on_trial_start(trial_start(trial="t1"))
    n.on_instruction(Instruction(robot="r1", trial="second", text="x"))
    trials = {e.trial for e in ends(n.service_died("simulator", "exit code 1"))}
    assert "t1" in trials


def test_the_supervisor_node_counts_robots_with_a_trial_in_flight():
    n = SupervisorNode()
    assert n.robots_in_flight() == 0
    n.on_instruction(Instruction(robot="r1", trial="t1", text="x"))
    n.on_trial_start(trial_start(trial="t1"))
    n.on_trial_start(trial_start(robot="r2", trial="u1"))
    assert n.robots_in_flight() == 2
    n.on_trial_end(TrialEnd(robot="r2", trial="u1", status=Status.SUCCEEDED, message=""))
    assert n.robots_in_flight() == 1
    n.forget("r1")
    assert n.robots_in_flight() == 0
