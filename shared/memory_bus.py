"""The in-memory lock-step bus: the mesh's nodes in one process, without a network.

It runs the very node objects the Zenoh runtime runs, wired by the same graph file, and
every message makes the same msgpack round trip (encoded on send, decoded and validated on
delivery by :func:`shared.node.dispatch`), so an encoding bug shows on both buses. Samples
are delivered one at a time in the order they were sent (first in, first out), to the
subscribers in the graph file's order; a query is answered at once by the node that
declares the queryable. ``run()`` returns when nothing is left in flight.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Callable

from shared import keys
from shared.codec import decode, encode
from shared.errors import DecodeError, QueryError
from shared.graph import ALL, Graph, NodeSpec
from shared.node import BusContext, Node, answer, check_handlers, checked, dispatch
from shared.schema import Message

Tap = Callable[[str, bytes], None]  # (key, payload) of every sample, for an observer


class MemoryBus:
    def __init__(self, graph: Graph, nodes: list[Node]) -> None:
        self.graph = graph
        self.nodes: list[tuple[NodeSpec, Node]] = []
        for node in nodes:
            spec = graph.node(node.id)
            check_handlers(spec, node)
            node.attach(BusContext(spec, self.query))
            self.nodes.append((spec, node))
        self.queue: deque[tuple[str, bytes]] = deque()
        self.taps: list[Tap] = []
        self.delivered = 0

    def tap(self, fn: Tap) -> None:
        """Call ``fn(key, payload)`` for every sample sent on the bus (a runner's view)."""
        self.taps.append(fn)

    def publish(self, robot: str, stream: str, msg: Message | bytes) -> None:
        """Send from outside the graph's nodes (a runner or a test)."""
        payload = msg if isinstance(msg, bytes) else encode(msg)
        self.queue.append((keys.key(robot, stream), payload))

    def run(self, max_samples: int = 10_000_000) -> int:
        """Deliver until nothing is in flight (or ``max_samples``); samples delivered."""
        n = 0
        while self.queue and n < max_samples:
            key_expr, payload = self.queue.popleft()
            n += 1
            for tap in self.taps:
                tap(key_expr, payload)
            try:
                _robot, stream = keys.parse(key_expr)
            except ValueError:
                stream = ""
            for spec, node in self.nodes:
                if stream in spec.inputs or ALL in spec.inputs:
                    self.queue.extend(checked(spec, node, dispatch(spec, node, key_expr, payload)))
        self.delivered += n
        return n

    def query(
        self, robot: str, stream: str, request: Message, reply_cls: type, timeout_s: float = 0.0
    ) -> Message:
        """Answered at once by the node declaring ``stream`` (``timeout_s`` is moot here)."""
        key_expr = keys.key(robot, stream)
        for spec, node in self.nodes:
            if stream in spec.queryables:
                try:
                    reply = answer(spec, node, key_expr, encode(request))
                except Exception as exc:
                    raise QueryError(
                        f"{key_expr}: error reply '{type(exc).__name__}: {exc}'"
                    ) from None
                try:
                    return decode(reply, reply_cls, key_expr)
                except DecodeError as exc:
                    raise QueryError(str(exc)) from None
        raise QueryError(f"{key_expr}: no node answers (is the {stream} node on this bus?)")

    def close(self) -> None:
        for spec, node in self.nodes:
            self.queue.extend(checked(spec, node, node.close()))
        self.run()
