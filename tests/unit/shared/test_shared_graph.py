"""The graph file: it loads, every node's code has the handlers its inputs need, the runtime
refuses undeclared streams, a broken file is refused clearly, and the docs are current."""

from __future__ import annotations

import subprocess
import sys

import pytest

from shared import keys
from shared.errors import GraphFileError, UndeclaredKey, UnknownNode
from shared.graph import load_graph
from shared.graph_docs import REPO, TARGETS, render
from shared.node import Node, check_handlers, checked, dispatch
from shared.schema import Odometry
from shared.worlds import Worlds

GRAPH = load_graph()


def test_the_graph_names_the_mesh_nodes():
    assert [n.id for n in GRAPH.launched] == [
        "parser",
        "reasoner",
        "planner",
        "simulator",
        "perception",
        "recorder",
    ]
    with pytest.raises(UnknownNode, match="nope"):
        GRAPH.node("nope")


def test_every_launched_node_class_handles_exactly_its_declared_inputs(tmp_path):
    from services.recorder.rerun_log import Recorder

    worlds = Worlds()
    for spec in GRAPH.launched:
        cls = spec.node_class()
        node = cls(Recorder(tmp_path)) if spec.id == "recorder" else cls(worlds)
        assert node.id == spec.id
        check_handlers(spec, node)  # raises when a declared input has no handler
        handlers = {m for m in dir(node) if m.startswith(("on_", "answer_")) and m != "on_sample"}
        declared = {"on_" + s.replace("/", "_") for s in spec.inputs if s != "**"}
        declared |= {"answer_" + s for s in spec.queryables}
        assert handlers == declared, f"{spec.id}: handlers and graph differ"


class Chatty(Node):
    id = "perception"

    def on_trial_start(self, msg):
        return []

    def on_odom(self, msg):
        return [(keys.CMD_VEL, msg)]  # perception may not publish commands

    def on_trial_end(self, msg):
        return []


def test_an_undeclared_output_becomes_an_error_event_not_a_message():
    spec = GRAPH.node("perception")
    node = Chatty()
    odom = Odometry(
        robot="r1", trial="t", tick=0, x_m=0.0, y_m=0.0, yaw_rad=0.0, v_mps=0.0, w_radps=0.0
    )
    from shared.codec import encode

    outs = dispatch(spec, node, keys.key("r1", keys.ODOM), encode(odom))
    sent = checked(spec, node, outs)
    assert [k for k, _ in sent] == [keys.error_key("r1", "perception")]
    with pytest.raises(UndeclaredKey, match="may not publish 'cmd_vel'"):
        spec.check_output(keys.CMD_VEL)


def test_a_handler_missing_for_a_declared_input_is_refused():
    class Deaf(Node):
        id = "perception"

    with pytest.raises(UndeclaredKey, match="on_odom"):
        check_handlers(GRAPH.node("perception"), Deaf())


@pytest.mark.parametrize(
    "body,needle",
    [
        ("format: fetch-graph/9\n", "format"),
        ("format: fetch-graph/1\nnodes:\n  - id: a\n    inputs: {odom: Nope}\n", "Nope"),
        ("format: fetch-graph/1\nnodes:\n  - id: a\n    inputs: {Bad/Key: Odometry}\n", "Bad"),
        ("format: fetch-graph/1\nnodes:\n  - id: a\n  - id: a\n", "duplicate"),
        ("format: fetch-graph/1\nnodes:\n  - id: a\n    launch: true\n", "module"),
        ("format: [unclosed\n", "YAML"),
    ],
)
def test_a_broken_graph_file_is_refused_naming_what_is_wrong(tmp_path, body, needle):
    path = tmp_path / "graph.yaml"
    path.write_text(body)
    with pytest.raises(GraphFileError, match=needle):
        load_graph(path)


def test_readme_and_protocol_doc_are_generated_from_the_graph():
    for path, parts in TARGETS.items():
        text = path.read_text(encoding="utf-8")
        assert render(text, GRAPH, parts) == text, f"{path} differs: python -m shared.graph_docs"
    done = subprocess.run(
        [sys.executable, "-m", "shared.graph_docs", "--check"], cwd=REPO, capture_output=True
    )
    assert done.returncode == 0, done.stderr
