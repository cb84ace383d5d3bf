"""The Zenoh runtime: serves pure nodes (:mod:`shared.node`) on a real router.

A process runs one node (or a few sharing one session): the runtime subscribes to exactly
the node's declared inputs (``deploy/graph.yaml``), declares its queryables, a liveliness
token ``fetch/@alive/<node id>``, and one publisher per key it sends on, and refuses to
publish a stream the graph does not declare for the node (an error event instead).

Zenoh callbacks only enqueue ``(key, payload)``; the process's main thread takes samples
from that one queue in arrival order and calls :func:`shared.node.dispatch`, so a node's
handlers never run concurrently. A bad payload becomes an error event on
``fetch/<robot>/error/<node id>`` and the node keeps running. Every publisher uses BLOCK
congestion control: in lock-step one lost sample would stall a trial.
"""

from __future__ import annotations

import logging
import queue
import signal
import threading
import time
from collections.abc import Callable

import zenoh

from shared import keys
from shared.bus import describe_links, open_client
from shared.codec import decode, encode
from shared.errors import DecodeError, QueryError
from shared.graph import ALL, Graph, NodeSpec, load_graph
from shared.node import BusContext, Node, answer, check_handlers, checked, dispatch
from shared.schema import Message

Item = tuple[
    str, object
]  # ("sample", (spec, node, key, payload)) | ("query", ...) | ("stop", None)


class Runtime:
    def __init__(
        self,
        nodes: list[Node],
        router: str | None = None,
        config_file: str | None = None,
        graph: Graph | None = None,
        name: str | None = None,
        namespace: str | None = None,
    ) -> None:
        graph = graph or load_graph()
        self.nodes: list[tuple[NodeSpec, Node]] = []
        for node in nodes:
            spec = graph.node(node.id)
            check_handlers(spec, node)
            node.attach(BusContext(spec, self.query))
            self.nodes.append((spec, node))
        self.name = name or self.nodes[0][0].id
        self._router, self._config_file = router, config_file
        self._namespace = namespace  # every key under this prefix on the wire (shared.bus)
        self._inbox: queue.Queue = queue.Queue()
        self._publishers: dict[str, zenoh.Publisher] = {}
        self._stop = threading.Event()
        self.session: zenoh.Session | None = None
        self.log = logging.getLogger(f"fetch.{self.name}")

    # --- queries and publication (main thread) ---------------------------------------------
    def query(
        self, robot: str, stream: str, request: Message, reply_cls: type, timeout_s: float = 5.0
    ) -> Message:
        assert self.session is not None, "the runtime is not running"
        key_expr = keys.key(robot, stream)
        replies = self.session.get(key_expr, payload=encode(request), timeout=timeout_s)
        for reply in replies:
            if reply.ok is None:
                raise QueryError(f"{key_expr}: error reply {reply.err.payload.to_string()!r}")
            try:
                return decode(reply.ok.payload.to_bytes(), reply_cls, key_expr)
            except DecodeError as exc:
                raise QueryError(str(exc)) from None
        raise QueryError(f"{key_expr}: no reply within {timeout_s} s (is the node up?)")

    def _put(self, key_expr: str, payload: bytes) -> None:
        pub = self._publishers.get(key_expr)
        if pub is None:
            assert self.session is not None
            pub = self._publishers[key_expr] = self.session.declare_publisher(
                key_expr, congestion_control=zenoh.CongestionControl.BLOCK
            )
        pub.put(payload)

    def _send(self, spec: NodeSpec, node: Node, outs) -> None:
        for key_expr, payload in checked(spec, node, outs):
            self._put(key_expr, payload)

    # --- callbacks (network threads): enqueue only ------------------------------------------
    def _on_sample(self, spec: NodeSpec, node: Node) -> Callable[[zenoh.Sample], None]:
        def callback(sample: zenoh.Sample) -> None:
            if sample.kind == zenoh.SampleKind.PUT:
                item = (spec, node, str(sample.key_expr), sample.payload.to_bytes())
                self._inbox.put(("sample", item))

        return callback

    def _on_query(self, spec: NodeSpec, node: Node) -> Callable[[zenoh.Query], None]:
        def callback(query: zenoh.Query) -> None:
            self._inbox.put(("query", (spec, node, query)))

        return callback

    def _answer(self, spec: NodeSpec, node: Node, query: zenoh.Query) -> None:
        key_expr = str(query.key_expr)
        payload = query.payload.to_bytes() if query.payload is not None else b""
        try:
            reply = answer(spec, node, key_expr, payload)
        except Exception as exc:
            query.reply_err(f"{type(exc).__name__}: {exc}")
            robot = key_expr.split("/")[1] if key_expr.count("/") >= 2 else ""
            self._send(spec, node, [node.error(robot, key_expr, "query_error", str(exc))])
        else:
            query.reply(query.key_expr, reply)
        finally:
            query.drop()  # finalise now, so the querier is not left waiting for more replies

    # --- running ----------------------------------------------------------------------------
    def stop(self) -> None:
        self._stop.set()
        self._inbox.put(("stop", None))

    def run(self) -> None:
        """Open the session, declare everything, and serve until SIGTERM / SIGINT / stop()."""
        if threading.current_thread() is threading.main_thread():
            for sig in (signal.SIGTERM, signal.SIGINT):
                signal.signal(sig, lambda *_: self.stop())
        self.session = open_client(self._router, self._config_file, self._namespace)
        declared: list = []
        timers = [
            [period, time.monotonic() + period, fn, spec, node]
            for spec, node in self.nodes
            for period, fn in node.timers()
        ]
        try:
            for spec, node in self.nodes:
                for stream in spec.inputs:
                    key_expr = keys.everything() if stream == ALL else keys.key(keys.ANY, stream)
                    # indirect=False: the callback (a queue put) runs on the network thread,
                    # so samples keep their arrival order across all of this node's keys
                    cb = zenoh.handlers.Callback(self._on_sample(spec, node), indirect=False)
                    declared.append(self.session.declare_subscriber(key_expr, cb))
                for stream in spec.queryables:
                    cb = zenoh.handlers.Callback(self._on_query(spec, node), indirect=False)
                    declared.append(self.session.declare_queryable(keys.key(keys.ANY, stream), cb))
                declared.append(self.session.liveliness().declare_token(keys.alive(spec.id)))
            self.log.info(
                "%s up%s, connected %s",
                ", ".join(s.id for s, _ in self.nodes),
                f" in namespace {self._namespace}" if self._namespace else "",
                describe_links(self.session),
            )
            while not self._stop.is_set():
                wait = self._run_timers(timers) if timers else 0.5
                try:
                    kind, item = self._inbox.get(timeout=wait)
                except queue.Empty:
                    continue
                if kind == "sample":
                    spec, node, key_expr, payload = item
                    self._send(spec, node, dispatch(spec, node, key_expr, payload))
                elif kind == "query":
                    self._answer(*item)
            for spec, node in self.nodes:
                self._send(spec, node, node.close())
        finally:
            for d in declared:
                d.undeclare()
            for pub in self._publishers.values():
                pub.undeclare()
            self.session.close()
            self.session = None
            self.log.info("%s stopped", self.name)

    def _run_timers(self, timers: list) -> float:
        now = time.monotonic()
        wait = 0.5
        for timer in timers:
            period, due, fn, spec, node = timer
            if now >= due:
                timer[1] = max(due + period, now)
                try:
                    outs = fn(now)
                except Exception as exc:
                    self.log.exception("timer failed")
                    outs = [node.error("", f"timer/{spec.id}", "timer_error", repr(exc))]
                self._send(spec, node, outs)
            wait = min(wait, max(0.0, timer[1] - time.monotonic()))
        return wait
