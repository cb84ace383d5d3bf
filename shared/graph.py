"""The dataflow graph (``deploy/graph.yaml``): nodes, their streams and message types.

``load_graph()`` reads and checks the file (:class:`~shared.errors.GraphFileError` names the
node and the field); :class:`NodeSpec` answers what a node may read and write. The runtime,
the in-memory bus, the mesh launcher and the docs all read this one file.
"""

from __future__ import annotations

import importlib
import re
import sys
from dataclasses import dataclass, field
from functools import cache
from pathlib import Path
from typing import Any

from shared import keys
from shared.data_file import read_yaml
from shared.errors import GraphFileError, UndeclaredKey, UnknownNode
from shared.schema import MESSAGE_TYPES, Message

FORMAT = "fetch-graph/1"
DEFAULT_GRAPH = Path(__file__).resolve().parent.parent / "deploy" / "graph.yaml"
RAW = "raw"  # the message type of an undecoded input ("**")
ALL = "**"
TYPES: dict[str, type[Message]] = {t.__name__: t for t in MESSAGE_TYPES}


@dataclass(frozen=True, kw_only=True)
class NodeSpec:
    id: str
    about: str
    module: str  # ``python -m <module>`` runs it as a process
    node: str  # ``package.module:Class`` of the pure node ("" for an external client)
    launch: bool
    args: tuple[str, ...]
    # on the lock-step loop of a robot's ticks (services/mesh/placement.py)
    lockstep: bool = False
    inputs: dict[str, str]  # stream -> message type name (or "raw")
    outputs: dict[str, str]
    queryables: dict[str, tuple[str, str]]  # stream -> (request, reply) type names
    queries: dict[str, tuple[str, str]]
    # ROS 2 topics (keys outside ``fetch/``, CDR payloads): topic -> ROS 2 message type; the
    # node names their key expressions (``Node.ros2_keys()``: they depend on its options)
    ros2_inputs: dict[str, str] = field(default_factory=dict)
    ros2_outputs: dict[str, str] = field(default_factory=dict)

    @property
    def error_stream(self) -> str:
        return f"{keys.ERROR}/{self.id}"

    def input_type(self, stream: str) -> type[Message] | None:
        """The message class of an input (None for a raw input)."""
        name = self.inputs[stream]
        return None if name == RAW else TYPES[name]

    def check_output(self, stream: str) -> None:
        """Raise :class:`UndeclaredKey` unless the node may publish ``stream``."""
        if stream not in self.outputs and stream != self.error_stream:
            raise UndeclaredKey(
                f"node {self.id!r} may not publish {stream!r}: its outputs in the graph file "
                f"are {sorted(self.outputs)} (and {self.error_stream})"
            )

    def check_ros2_output(self, topic: str) -> None:
        if topic not in self.ros2_outputs:
            raise UndeclaredKey(
                f"node {self.id!r} may not publish ROS 2 topic {topic!r}: its ROS 2 outputs in "
                f"the graph file are {sorted(self.ros2_outputs)}"
            )

    def check_query(self, stream: str) -> None:
        if stream not in self.queries:
            raise UndeclaredKey(
                f"node {self.id!r} may not query {stream!r}: its queries in the graph file "
                f"are {sorted(self.queries)}"
            )

    def command(self, **values: str) -> list[str]:
        return [sys.executable, "-m", self.module, *(a.format(**values) for a in self.args)]

    def node_class(self) -> type:
        """The pure node class (imported by path: the runner may load what it runs)."""
        module, _, cls = self.node.partition(":")
        return getattr(importlib.import_module(module), cls)


@dataclass(frozen=True, kw_only=True)
class Graph:
    router_module: str
    router_args: tuple[str, ...]
    nodes: tuple[NodeSpec, ...]

    def node(self, node_id: str) -> NodeSpec:
        for n in self.nodes:
            if n.id == node_id:
                return n
        raise UnknownNode(node_id, [n.id for n in self.nodes])

    @property
    def launched(self) -> tuple[NodeSpec, ...]:
        return tuple(n for n in self.nodes if n.launch)

    def router_command(self, **values: str) -> list[str]:
        return [
            sys.executable,
            "-m",
            self.router_module,
            *(a.format(**values) for a in self.router_args),
        ]

    def publishers(self, stream: str) -> list[str]:
        return [n.id for n in self.nodes if stream in n.outputs or stream == n.error_stream]

    def subscribers(self, stream: str) -> list[str]:
        return [n.id for n in self.nodes if stream in n.inputs or ALL in n.inputs]


_ROS_TYPE = re.compile(r"^[A-Za-z][A-Za-z0-9_]*/msg/[A-Z][A-Za-z0-9]*$")


def _ros2_topics(file: Path, where: str, value: Any) -> dict[str, str]:
    """``{topic: package/msg/Type}`` of a node's ``ros2: inputs/outputs`` section."""
    if value is None:
        return {}
    if not isinstance(value, dict):
        _fail(file, where, f"expected a mapping of ROS 2 topic to message type, got {value!r}")
    out = {}
    for topic, typ in value.items():
        try:
            keys.ros_name(str(topic))
        except ValueError as exc:
            _fail(file, f"{where}.{topic}", str(exc))
        if not isinstance(typ, str) or not _ROS_TYPE.match(typ):
            _fail(file, f"{where}.{topic}", f"expected a ROS 2 message type, got {typ!r}")
        out[str(topic)] = typ
    return out


def _fail(file: Path, where: str, reason: str):
    raise GraphFileError(f"{file}: {where}: {reason}")


def _streams(file: Path, where: str, value: Any, pairs: bool) -> dict:
    if value is None:
        return {}
    if not isinstance(value, dict):
        _fail(file, where, f"expected a mapping of stream to message type, got {value!r}")
    out = {}
    for stream, typ in value.items():
        if stream != ALL:
            try:
                keys.key(keys.ANY, str(stream))
            except ValueError as exc:
                _fail(file, f"{where}.{stream}", str(exc))
        names = list(typ) if pairs and isinstance(typ, list) else [typ]
        if pairs and len(names) != 2:
            _fail(file, f"{where}.{stream}", "expected [request type, reply type]")
        for name in names:
            if name not in TYPES and not (name == RAW and stream == ALL):
                _fail(file, f"{where}.{stream}", f"unknown message type {name!r}")
        out[str(stream)] = tuple(names) if pairs else names[0]
    return out


@cache
def load_graph(path: Path = DEFAULT_GRAPH) -> Graph:
    path = Path(path)
    data = read_yaml(path, lambda reason: GraphFileError(f"{path}: {reason}"))
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        _fail(path, "(top)", f"expected format {FORMAT!r}")
    router = data.get("router") or {}
    nodes, seen = [], set()
    for i, item in enumerate(data.get("nodes") or []):
        where = f"nodes[{i}]"
        if not isinstance(item, dict) or not isinstance(item.get("id"), str):
            _fail(path, where, "expected a mapping with an 'id'")
        nid = item["id"]
        if nid in seen:
            _fail(path, where, f"duplicate node id {nid!r}")
        seen.add(nid)
        ros2 = item.get("ros2") or {}
        if not isinstance(ros2, dict):
            _fail(path, f"{where}.ros2", "expected a mapping with 'inputs' and 'outputs'")
        spec = NodeSpec(
            id=nid,
            about=str(item.get("about", "")),
            module=str(item.get("module", "")),
            node=str(item.get("node", "")),
            launch=bool(item.get("launch", False)),
            lockstep=bool(item.get("lockstep", False)),
            args=tuple(str(a) for a in item.get("args") or []),
            inputs=_streams(path, f"{where}.inputs", item.get("inputs"), False),
            outputs=_streams(path, f"{where}.outputs", item.get("outputs"), False),
            queryables=_streams(path, f"{where}.queryables", item.get("queryables"), True),
            queries=_streams(path, f"{where}.queries", item.get("queries"), True),
            ros2_inputs=_ros2_topics(path, f"{where}.ros2.inputs", ros2.get("inputs")),
            ros2_outputs=_ros2_topics(path, f"{where}.ros2.outputs", ros2.get("outputs")),
        )
        if spec.launch and not (spec.module and spec.node):
            _fail(path, where, "a launched node needs 'module' and 'node'")
        nodes.append(spec)
    return Graph(
        router_module=str(router.get("module", "services.router")),
        router_args=tuple(str(a) for a in router.get("args") or []),
        nodes=tuple(nodes),
    )
