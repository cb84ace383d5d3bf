"""Which cores the mesh's processes run on: the policy (pure), and the affinity of a real
process's every thread."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

from services.mesh.placement import (
    LOOP,
    LOOP_AFTER_S,
    SPREAD,
    Placement,
    set_affinity,
    usable_cpus,
)
from shared.graph import load_graph

LOOP_NAMES = frozenset({"router", "simulator", "perception", "planner"})


def test_the_graph_marks_the_lock_step_loop():
    assert {n.id for n in load_graph().nodes if n.lockstep} == {
        "simulator",
        "perception",
        "planner",
    }


def test_in_loop_mode_the_loop_shares_the_first_core_and_the_others_have_the_rest():
    p = Placement(cpus=(0, 1, 2, 3), loop=LOOP_NAMES)
    assert [p.cores(n, LOOP) for n in ("router", "planner", "simulator")] == [(0,)] * 3
    assert p.cores("recorder", LOOP) == p.cores("parser", LOOP) == (1, 2, 3)
    assert p.cores("planner", SPREAD) == p.cores("recorder", SPREAD) == (0, 1, 2, 3)


def test_one_core_places_nothing():
    p = Placement(cpus=(3,), loop=LOOP_NAMES)
    assert not p.places
    assert p.mode(0, SPREAD, 0.0, 100.0) == SPREAD
    assert p.cores("planner", LOOP) == p.cores("recorder", LOOP) == (3,)


def test_two_robots_in_flight_spread_at_once_and_one_goes_back_to_the_loop_after_a_while():
    p = Placement(cpus=(0, 1), loop=LOOP_NAMES)
    assert p.mode(1, SPREAD, 10.0, 10.0 + LOOP_AFTER_S / 2) == SPREAD  # not calm long enough
    assert p.mode(1, SPREAD, 10.0, 10.0 + LOOP_AFTER_S) == LOOP
    assert p.mode(0, LOOP, 10.0, 10.0) == LOOP  # stays
    assert p.mode(2, LOOP, None, 20.0) == SPREAD  # at once
    assert p.mode(1, SPREAD, None, 20.0) == SPREAD  # calm has not begun


@pytest.mark.skipif(not usable_cpus(), reason="this platform cannot place threads")
def test_set_affinity_places_every_thread_of_a_process():
    code = (
        "import threading, sys\n"
        "for _ in range(3): threading.Thread(target=sys.stdin.read).start()\n"
        "sys.stdin.read()"
    )
    proc = subprocess.Popen([sys.executable, "-c", code], stdin=subprocess.PIPE)
    try:
        tids = []
        while len(tids) < 4:  # the main thread and its three
            tids = os.listdir(f"/proc/{proc.pid}/task")
        one = usable_cpus()[-1:]
        assert set_affinity(proc.pid, one)
        assert {tuple(sorted(os.sched_getaffinity(int(t)))) for t in tids} == {one}
        assert set_affinity(proc.pid, usable_cpus())
        assert os.sched_getaffinity(proc.pid) == set(usable_cpus())
    finally:
        proc.kill()
        proc.wait()
    assert not set_affinity(proc.pid, usable_cpus())  # gone
