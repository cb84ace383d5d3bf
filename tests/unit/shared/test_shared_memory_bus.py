"""The in-memory bus: the msgpack round trip on every message, first-in first-out
delivery, queries answered by the node that declares them."""

from __future__ import annotations

import pytest

from shared import keys
from shared.errors import QueryError
from shared.graph import load_graph
from shared.memory_bus import MemoryBus
from shared.node import Node
from shared.schema import ErrorEvent, Odometry, Percepts, TrialStart
from tests.factories import grounding_query

GRAPH = load_graph()


def odom(tick: int, **kw) -> Odometry:
    base = dict(robot="r1", trial="t", tick=tick, x_m=1.0, y_m=2.0, yaw_rad=0.0, v_mps=0.0)
    return Odometry(**{**base, "w_radps": 0.0, **kw})


class Sim(Node):
    """Answers each command with the next odometry (a stand-in simulator)."""

    id = "simulator"

    def __init__(self):
        super().__init__()
        self.seen = []

    def on_trial_start(self, msg):
        self.seen.append(("start", msg.trial))
        return [(keys.ODOM, odom(0, trial=msg.trial))]

    def on_cmd_vel(self, msg):
        self.seen.append(("cmd", msg.tick))
        return []

    def on_trial_end(self, msg):
        return []


class Eyes(Node):
    id = "perception"

    def __init__(self, bad=False):
        super().__init__()
        self.ticks, self.bad = [], bad

    def on_trial_start(self, msg):
        return []

    def on_odom(self, msg):
        self.ticks.append(msg.tick)
        if self.bad == "type":  # odometry where the graph says percepts
            return [(keys.PERCEPTS, msg)]
        if self.bad:  # a string where a float belongs only fails at decoding, as on Zenoh
            return [(keys.PERCEPTS, percepts(x_m="far"))]
        return []

    def on_trial_end(self, msg):
        return []


class Plan(Node):
    id = "planner"

    def __init__(self):
        super().__init__()
        self.got = []

    def on_trial_start(self, msg):
        return []

    def on_rdt(self, msg):
        return []

    def on_percepts(self, msg):
        self.got.append(msg)
        return []

    def on_trial_end(self, msg):
        return []


def percepts(**kw) -> Percepts:
    base = dict(robot="r1", trial="t", tick=0, x_m=1.0, y_m=2.0, yaw_rad=0.0)
    return Percepts(**{**base, "furniture": [], "objects": [], **kw})


def start(trial="t") -> TrialStart:
    return TrialStart(robot="r1", trial=trial, text="x", world="w", scenario="s")


def test_samples_are_delivered_in_order_through_the_codec():
    sim, eyes = Sim(), Eyes()
    bus = MemoryBus(GRAPH, [sim, eyes])
    seen = []
    bus.tap(lambda k, p: seen.append(k))
    bus.publish("r1", keys.TRIAL_START, start("a"))
    bus.publish("r1", keys.TRIAL_START, start("b"))
    assert bus.run() == 4
    assert sim.seen == [("start", "a"), ("start", "b")]
    assert eyes.ticks == [0, 0]
    assert seen == [keys.key("r1", s) for s in ("trial/start", "trial/start", "odom", "odom")]


@pytest.mark.parametrize("bad", [True, "type"])
def test_an_encoding_or_typing_bug_shows_as_an_error_event(bad):
    plan = Plan()
    bus = MemoryBus(GRAPH, [Sim(), Eyes(bad=bad), plan])
    errors = []
    bus.tap(lambda k, p: errors.append(k) if "/error/" in k else None)
    bus.publish("r1", keys.TRIAL_START, start())
    bus.run()
    assert plan.got == [], "a bad message must not reach a handler"
    node = "planner" if bad is True else "perception"  # refused on decoding / on sending
    assert errors == [keys.error_key("r1", node)]


def test_a_query_without_a_node_that_answers_it_fails_clearly():
    bus = MemoryBus(GRAPH, [Sim()])
    q = grounding_query(robot="r1", trial="t", world="w", room="r")
    from shared.schema import GroundingReply

    with pytest.raises(QueryError, match="no node answers"):
        bus.query("r1", keys.GROUND, q, GroundingReply)


def test_a_message_whose_robot_is_not_the_keys_is_refused():
    sim = Sim()
    bus = MemoryBus(GRAPH, [sim])
    events = []
    bus.tap(lambda k, p: events.append(p) if "/error/" in k else None)
    bus.publish("r2", keys.TRIAL_START, start())  # says robot r1 on r2's key
    bus.run()
    assert sim.seen == [] and len(events) == 1
    from shared.codec import decode

    assert "does not match" in decode(events[0], ErrorEvent).detail
