"""The Zenoh runtime: serves pure nodes (:mod:`shared.node`) on a real router.

A process runs one node (or a few sharing one session): the runtime subscribes to exactly
the node's declared inputs (``deploy/graph.yaml``), declares its queryables, a liveliness
token ``fetch/@alive/<node id>``, and one publisher per key it sends on for a robot of the
mesh's list and per ROS 2 key (any other key, of a robot name the mesh was not given, is put
without one: Zenoh keeps a little memory for every key a publisher was ever declared on,
undeclared or not, so forged names would grow the process), and refuses to publish a stream
the graph does not declare for the node (an error event instead). A node with ROS 2 topics
in the graph file (the ROS 2 bridge) is also subscribed to the keys it names for its ROS 2
inputs (samples from other sessions only) and publishes its :class:`~shared.node.Ros2Sample`
outputs, with their attachments, on its ROS 2 keys.

Zenoh callbacks only enqueue ``(key, payload)``; the process's main thread takes samples
from that one queue in arrival order and calls :func:`shared.node.dispatch`, so a node's
handlers never run concurrently. A node that reads every key (``"**"``: the recorder) is on
no trial's critical path and hears every sample of every robot, so its samples wait in a
Zenoh FIFO channel instead (no Python on the network thread, no wake-up per sample): the
main thread drains it every ``DRAIN_S`` in one go, in arrival order. The channel holds
``DRAIN_CAPACITY`` samples; when it is full the network thread waits (nothing is dropped).
A bad payload becomes an error event on ``fetch/<robot>/error/<node id>`` and the node keeps
running. Every publisher uses BLOCK congestion control: in lock-step one lost sample would
stall a trial.

A process started before its router waits for it (one log line saying so); after a router
restart Zenoh reconnects the session and restores its declarations, and the runtime logs
the loss and the return. ``robots`` (the mesh's configured robot list) restricts the robots
served: a sample of any other robot is refused with one error event per robot name.
"""

from __future__ import annotations

import logging
import os
import queue
import signal
import sys
import threading
import time
from collections.abc import Callable

import zenoh

from shared import keys
from shared.bus import describe_links, open_client_waiting, router_endpoint
from shared.codec import decode, encode
from shared.errors import DecodeError, QueryError
from shared.graph import ALL, Graph, NodeSpec, load_graph
from shared.node import (
    SWEEP_S,
    BusContext,
    Node,
    answer,
    call_handler,
    check_handlers,
    checked,
    dispatch,
    dispatch_ros2,
    ros2_ready,
)
from shared.schema import Message

ROUTER_CHECK_S = 0.5  # how often the runtime looks whether its router is still there
DRAIN_S = 0.01  # how often the samples of a node reading every key are taken in
DRAIN_CAPACITY = 1 << 16  # samples such a node's channel holds before the network waits
# A standby process (started by the supervisor ahead of need, with its imports done and its
# node built) waits for one line on stdin before it opens its session: it replaces a
# process that died without the seconds a cold start takes on a loaded machine.
ENV_STANDBY = "FETCH_STANDBY"


def wait_for_go(name: str) -> bool:
    """Block until the supervisor says go (a line on stdin); False when stdin closes."""
    logging.getLogger(f"fetch.{name}").info("%s ready on standby", name)
    line = sys.stdin.readline()
    if not line:
        return False
    os.environ.pop(ENV_STANDBY, None)
    logging.getLogger(f"fetch.{name}").info("%s taking over", name)
    return True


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
        robots: frozenset[str] | None = None,
    ) -> None:
        graph = graph or load_graph()
        self.nodes: list[tuple[NodeSpec, Node]] = []
        for node in nodes:
            spec = graph.node(node.id)
            check_handlers(spec, node)
            node.attach(BusContext(spec, self.query))
            if robots is not None:
                node.served = robots
            self.nodes.append((spec, node))
        self._served = robots
        self.name = name or self.nodes[0][0].id
        self._router, self._config_file = router, config_file
        self._namespace = namespace  # every key under this prefix on the wire (shared.bus)
        # SimpleQueue: its put may be called from the SIGTERM handler, which runs on the main
        # thread between two bytecodes, maybe inside this thread's own get; a Queue's lock
        # would then be taken twice by one thread and the process would never stop
        self._inbox: queue.SimpleQueue = queue.SimpleQueue()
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

    def _put(
        self, key_expr: str, payload: bytes, attachment: bytes | None = None, keep: bool = False
    ) -> None:
        """Send on ``key_expr``, through its publisher if it has one or should (``keep``, or
        a key of a robot of the mesh's list), else with a plain put that leaves nothing."""
        pub = self._publishers.get(key_expr)
        if pub is None:
            assert self.session is not None
            if not (keep or self._of_a_served_robot(key_expr)):
                self.session.put(
                    key_expr,
                    payload,
                    attachment=attachment,
                    congestion_control=zenoh.CongestionControl.BLOCK,
                )
                return
            pub = self._publishers[key_expr] = self.session.declare_publisher(
                key_expr, congestion_control=zenoh.CongestionControl.BLOCK
            )
        pub.put(payload, attachment=attachment)

    def _of_a_served_robot(self, key_expr: str) -> bool:
        if self._served is None:
            return False
        try:
            robot, _stream = keys.parse(key_expr)
        except ValueError:
            return False
        return robot in self._served

    def _send(self, spec: NodeSpec, node: Node, outs) -> None:
        ros2, errors = ros2_ready(spec, node, outs)
        for key_expr, payload in checked(spec, node, [*outs, *errors]):
            self._put(key_expr, payload)
        for key_expr, payload, attachment in ros2:
            self._put(key_expr, payload, attachment, keep=True)

    # --- callbacks (network threads): enqueue only ------------------------------------------
    def _on_sample(self, spec: NodeSpec, node: Node) -> Callable[[zenoh.Sample], None]:
        def callback(sample: zenoh.Sample) -> None:
            if sample.kind == zenoh.SampleKind.PUT:
                item = (spec, node, str(sample.key_expr), sample.payload.to_bytes())
                self._inbox.put(("sample", item))

        return callback

    def _on_ros2(self, spec: NodeSpec, node: Node, topic: str) -> Callable[[zenoh.Sample], None]:
        def callback(sample: zenoh.Sample) -> None:
            if sample.kind == zenoh.SampleKind.PUT:
                item = (spec, node, topic, str(sample.key_expr), sample.payload.to_bytes())
                self._inbox.put(("ros2", item))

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

    def post(self, node: Node, fn: Callable[[], list]) -> None:
        """Run ``fn()`` on the runtime's own thread, as a handler of ``node`` (another
        thread's event, such as a supervisor's), and send what it returns."""
        spec = next(s for s, n in self.nodes if n is node)
        self._inbox.put(("call", (spec, node, fn)))

    def connected(self) -> bool:
        session = self.session
        return session is not None and bool(list(session.info.routers_zid()))

    def _watch_router(self, was: bool) -> bool:
        now = self.connected()
        if was and not now:
            self.log.warning("lost the router %s; reconnecting", router_endpoint(self._router))
        elif now and not was:
            self.log.info("reconnected to the router %s", router_endpoint(self._router))
        return now

    def run(self) -> None:
        """Open the session, declare everything, and serve until SIGTERM / SIGINT / stop()."""
        if os.environ.get(ENV_STANDBY) == "1" and not wait_for_go(self.name):
            return
        if threading.current_thread() is threading.main_thread():
            for sig in (signal.SIGTERM, signal.SIGINT):
                signal.signal(sig, lambda *_: self.stop())
        # a router not up yet is waited for (one log line); on a secure mesh, credentials the
        # router refuses are waited on the same way, with the router's reason in that line
        self.session = open_client_waiting(
            self._router, self._config_file, self._stop, self.name, self._namespace
        )
        if self.session is None:  # stopped while waiting for the router
            return
        declared: list = []
        drained: list[tuple[NodeSpec, Node, zenoh.Subscriber]] = []
        timers = [
            [period, time.monotonic() + period, fn, spec, node]
            for spec, node in self.nodes
            for period, fn in [
                *node.timers(),
                *([(SWEEP_S, node.sweep)] if node.keeps_robot_state() else []),
            ]
        ]
        try:
            for spec, node in self.nodes:
                for stream in spec.inputs:
                    if stream == ALL:  # drained in batches (module docstring)
                        channel = zenoh.handlers.FifoChannel(DRAIN_CAPACITY)
                        sub = self.session.declare_subscriber(keys.everything(), channel)
                        declared.append(sub)
                        drained.append((spec, node, sub))
                        continue
                    key_expr = keys.key(keys.ANY, stream)
                    # indirect=False: the callback (a queue put) runs on the network thread,
                    # so samples keep their arrival order across all of this node's keys
                    cb = zenoh.handlers.Callback(self._on_sample(spec, node), indirect=False)
                    declared.append(self.session.declare_subscriber(key_expr, cb))
                for topic in spec.ros2_inputs:
                    cb = zenoh.handlers.Callback(self._on_ros2(spec, node, topic), indirect=False)
                    key_expr = node.ros2_keys()[topic]
                    # remote samples only: a ROS 2 topic the node also publishes is not echoed
                    declared.append(
                        self.session.declare_subscriber(
                            key_expr, cb, allowed_origin=zenoh.Locality.REMOTE
                        )
                    )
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
            linked, next_check = True, time.monotonic() + ROUTER_CHECK_S
            while not self._stop.is_set():
                wait = self._run_timers(timers) if timers else 0.5
                if time.monotonic() >= next_check:
                    linked, next_check = self._watch_router(linked), time.monotonic() + 1.0
                if drained:
                    self._drain(drained)
                    wait = min(wait, DRAIN_S)
                try:
                    kind, item = self._inbox.get(timeout=min(wait, ROUTER_CHECK_S))
                except queue.Empty:
                    continue
                if kind == "sample":
                    spec, node, key_expr, payload = item
                    self._send(spec, node, dispatch(spec, node, key_expr, payload))
                elif kind == "ros2":
                    spec, node, topic, key_expr, payload = item
                    self._send(spec, node, dispatch_ros2(spec, node, topic, key_expr, payload))
                elif kind == "query":
                    self._answer(*item)
                elif kind == "call":
                    spec, node, fn = item
                    self._send(spec, node, call_handler(node, f"call/{spec.id}", "", fn))
            if drained:
                self._drain(drained)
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

    def _drain(self, drained: list[tuple[NodeSpec, Node, zenoh.Subscriber]]) -> None:
        """Dispatch every sample waiting in the channels of nodes that read every key."""
        for spec, node, sub in drained:
            while (sample := sub.try_recv()) is not None:
                if sample.kind == zenoh.SampleKind.PUT:
                    key_expr, payload = str(sample.key_expr), sample.payload.to_bytes()
                    self._send(spec, node, dispatch(spec, node, key_expr, payload))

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
