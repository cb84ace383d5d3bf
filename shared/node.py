"""Pure nodes and the one dispatch path every bus uses.

A node holds one service's logic and no Zenoh. It has one method per input stream of the
graph file, named ``on_<stream>`` (``trial/start`` -> ``on_trial_start``), that takes the
decoded message and returns the messages to send as ``(stream, message)`` pairs; the key is
``fetch/<message.robot>/<stream>``. A queryable stream is answered by ``answer_<stream>``
(request -> reply). A raw input (``"**"``, the recorder) is ``on_sample(key, payload)``.
Queries the node makes go through ``self.ctx.query(...)``, which the bus provides.

A node with ROS 2 topics in the graph file (``ros2: inputs/outputs``, keys outside
``fetch/``, CDR payloads) names their key expressions in ``ros2_keys()``, takes each input
in ``on_ros2_<topic>(payload, key)`` and returns a :class:`Ros2Sample` for each output, as
``(topic, Ros2Sample(...))``; :func:`dispatch_ros2` and :func:`ros2_ready` are their
dispatch and check. Only the Zenoh runtime has a ROS 2 side; the in-memory bus drops them.

:func:`dispatch` is the only place a payload becomes a handler call: decoding, the check
that the message's robot is the key's, and turning a handler fault into an error event. The
Zenoh runtime (:mod:`shared.runtime`) and the in-memory bus (:mod:`shared.memory_bus`) both
call it, so a node behaves the same on either.
"""

from __future__ import annotations

import logging
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Protocol, TypeVar

from shared import keys
from shared.codec import decode, decode_instruction, encode
from shared.errors import DecodeError, UndeclaredKey
from shared.graph import ALL, TYPES, NodeSpec
from shared.schema import ErrorEvent, Instruction, Message

Out = tuple[str, Message]  # (stream, message)
T = TypeVar("T", bound=Message)
UNKNOWN_ROBOT = "unknown"
MAX_DETAIL = 4000
MAX_REPORTED = 256  # robot names refused and reported once each (then reported afresh)
IDLE_S = 30.0  # wall time after which a node forgets a robot it has heard nothing of
SWEEP_S = 1.0  # how often it looks (a timer of the Zenoh runtime)


@dataclass(frozen=True, kw_only=True)
class Ros2Sample:
    """A sample for a ROS 2 topic: its CDR payload and, for rmw_zenoh, the attachment."""

    payload: bytes
    attachment: bytes | None = None


class Context(Protocol):
    """What a bus offers a node besides delivering its inputs."""

    log: logging.Logger

    def query(
        self, robot: str, stream: str, request: Message, reply_cls: type[T], timeout_s: float = 5.0
    ) -> T:
        """The reply of the node answering ``stream``; :class:`~shared.errors.QueryError`
        when none answers in time or the reply is bad."""
        ...


class BusContext:
    """The :class:`Context` a bus gives a node: its logger, and queries checked against
    the node's declared ones and sent with the bus's own ``ask(robot, stream, request,
    reply_cls, timeout_s)``."""

    def __init__(self, spec: NodeSpec, ask: Callable[..., Message]) -> None:
        self.spec, self._ask = spec, ask
        self.log = logging.getLogger(f"fetch.{spec.id}")

    def query(
        self, robot: str, stream: str, request: Message, reply_cls: type[T], timeout_s: float = 5.0
    ) -> T:
        self.spec.check_query(stream)
        return self._ask(robot, stream, request, reply_cls, timeout_s)


class Node:
    """Base of every node: its graph id, its bus context, and error events."""

    id = ""
    # the robots of the mesh's configured list (None: any robot); set by the bus
    served: frozenset[str] | None = None

    def __init__(self) -> None:
        self.ctx: Context | None = None
        self.log = logging.getLogger(f"fetch.{self.id}")
        self.refused_robots: set[str] = set()
        self.sweeps = 0  # idle sweeps so far (a wall-clock bus runs them every SWEEP_S)
        self.last_heard: dict[str, int] = {}  # robot -> the sweep count when last heard of

    # --- per-robot state and its idle time ---------------------------------------------------
    def forget(self, robot: str) -> list[Out]:
        """Free every piece of state held for ``robot`` (its trial is over or it went
        idle); what it returns is sent. Nodes that keep per-robot state override it."""
        return []

    def keeps_robot_state(self) -> bool:
        return type(self).forget is not Node.forget

    def heard(self, robot: str) -> None:
        self.last_heard[robot] = self.sweeps

    def sweep(self, _now_s: float = 0.0) -> list[Out]:
        """One idle sweep: forget every robot not heard of for ``IDLE_S``."""
        self.sweeps += 1
        limit = IDLE_S / SWEEP_S
        out: list[Out] = []
        for robot in [r for r, t in self.last_heard.items() if self.sweeps - t > limit]:
            del self.last_heard[robot]
            self.log.info("%s: idle for %g s, its state freed", robot, IDLE_S)
            out += self.forget(robot)
        return out

    def admits(self, robot: str) -> bool:
        return self.served is None or robot in self.served

    def refuse_robot(self, robot: str, key_expr: str) -> list[Out]:
        """An error event for the first sample of a robot outside the mesh's list."""
        if robot in self.refused_robots:
            return []
        if len(self.refused_robots) >= MAX_REPORTED:
            self.refused_robots.clear()
        self.refused_robots.add(robot)
        known = ", ".join(sorted(self.served or ()))
        return [
            self.error(
                UNKNOWN_ROBOT,
                key_expr,
                "unknown_robot",
                f"robot {robot!r} is not in the mesh's robot list ({known}); its samples "
                "are ignored",
            )
        ]

    def attach(self, ctx: Context) -> None:
        self.ctx = ctx
        self.log = ctx.log

    def error(
        self, robot: str, key_expr: str, error: str, detail: str = "", trial: str = ""
    ) -> Out:
        """An error event about ``key_expr`` (published on ``error/<node id>``)."""
        self.log.warning("error on %s: %s %s", key_expr, error, detail)
        robot = robot if robot and robot != keys.ANY else UNKNOWN_ROBOT
        return (
            f"{keys.ERROR}/{self.id}",
            ErrorEvent(
                robot=robot,
                trial=trial,
                service=self.id,
                key=key_expr,
                error=error[:MAX_DETAIL],
                detail=detail[:MAX_DETAIL],
            ),
        )

    def ros2_keys(self) -> dict[str, str]:
        """The key expression of each ROS 2 topic the graph file declares for the node."""
        return {}

    def timers(self) -> list[tuple[float, Callable[[float], list[Out]]]]:
        """``(period_s, fn(now_s))`` pairs for a bus that runs on the wall clock (the Zenoh
        runtime); the lock-step in-memory bus needs none."""
        return []

    def close(self) -> list[Out]:
        """Called once when the bus stops; what it returns is still sent."""
        return []


def handler_name(stream: str) -> str:
    return "on_" + stream.replace("/", "_")


def ros2_handler_name(topic: str) -> str:
    return "on_ros2_" + topic.replace("/", "_")


def answer_name(stream: str) -> str:
    return "answer_" + stream.replace("/", "_")


def check_handlers(spec: NodeSpec, node: Node) -> None:
    """Every declared input and queryable has its method (else the graph and code differ)."""
    missing = [
        name
        for name in (
            *("on_sample" if s == ALL else handler_name(s) for s in spec.inputs),
            *(answer_name(s) for s in spec.queryables),
            *(ros2_handler_name(t) for t in spec.ros2_inputs),
        )
        if not callable(getattr(node, name, None))
    ]
    if missing:
        raise UndeclaredKey(f"node {spec.id!r} lacks {missing} for the inputs the graph declares")
    topics = {*spec.ros2_inputs, *spec.ros2_outputs}
    named = set(node.ros2_keys()) if topics else set()
    if topics - named:
        raise UndeclaredKey(
            f"node {spec.id!r} names no key for the ROS 2 topics {sorted(topics - named)}"
        )


def _decoder(cls: type[Message]) -> Callable[[bytes, str, str], Message]:
    if cls is Instruction:
        return decode_instruction
    return lambda payload, _robot, key_expr: decode(payload, cls, key_expr)


def dispatch(spec: NodeSpec, node: Node, key_expr: str, payload: bytes) -> list[Out]:
    """Deliver one sample to ``node``; what it answers, or an error event. Never raises."""
    if ALL in spec.inputs:
        if node.served is not None:
            try:
                if keys.parse(key_expr)[0] not in node.served:
                    return []  # a robot outside the mesh's list: not recorded
            except ValueError:
                pass
        return call_handler(node, key_expr, "", lambda: node.on_sample(key_expr, payload))
    try:
        robot, stream = keys.parse(key_expr)
        keys.key(robot, stream)
    except ValueError as exc:
        return [node.error("", key_expr, "bad_key", str(exc))]
    if stream not in spec.inputs:
        return []
    if not node.admits(robot):
        return node.refuse_robot(robot, key_expr)
    cls = spec.input_type(stream)
    try:
        msg = _decoder(cls)(payload, robot, key_expr)
    except DecodeError as exc:
        return [node.error(robot, key_expr, "decode_error", str(exc))]
    if msg.robot != robot:
        return [
            node.error(
                robot,
                key_expr,
                "decode_error",
                f"message robot {msg.robot!r} does not match the key's robot {robot!r}",
                msg.trial,
            )
        ]
    handler = getattr(node, handler_name(stream))
    node.heard(robot)
    return call_handler(node, key_expr, msg.trial, lambda: handler(msg), robot)


def dispatch_ros2(spec: NodeSpec, node: Node, topic: str, key_expr: str, payload: bytes):
    """Deliver one ROS 2 sample to ``node.on_ros2_<topic>``; what it answers, or an error
    event. Never raises."""
    handler = getattr(node, ros2_handler_name(topic))
    return call_handler(node, key_expr, "", lambda: handler(payload, key_expr))


def ros2_ready(
    spec: NodeSpec, node: Node, outs: list[Out]
) -> tuple[list[tuple[str, bytes, bytes | None]], list[Out]]:
    """``(key, payload, attachment)`` of each :class:`Ros2Sample` among ``outs`` the graph
    declares for the node, and error events for those it does not."""
    ready: list[tuple[str, bytes, bytes | None]] = []
    errors: list[Out] = []
    names = node.ros2_keys()
    for topic, msg in outs:
        if not isinstance(msg, Ros2Sample):
            continue
        try:
            spec.check_ros2_output(topic)
        except UndeclaredKey as exc:
            errors.append(node.error("", topic, "undeclared_output", str(exc)))
            continue
        ready.append((names[topic], msg.payload, msg.attachment))
    return ready, errors


def call_handler(
    node: Node, key_expr: str, trial: str, fn: Callable[[], Any], robot: str = ""
) -> list[Out]:
    """``fn()``'s outputs, or an error event when it raises (never fatal)."""
    try:
        return list(fn() or [])
    except Exception as exc:  # a handler fault is reported, never fatal
        node.log.exception("handler failed on %s", key_expr)
        return [node.error(robot, key_expr, "handler_error", f"{type(exc).__name__}: {exc}", trial)]


def answer(spec: NodeSpec, node: Node, key_expr: str, payload: bytes) -> bytes:
    """The encoded reply of ``node`` to a query on ``key_expr``; raises on a bad request
    (:class:`DecodeError`) or a handler fault (the bus replies with the error)."""
    robot, stream = keys.parse(key_expr)
    if not node.admits(robot):
        raise DecodeError(key_expr, "robot", f"{robot!r} is not in the mesh's robot list")
    request_cls = TYPES[spec.queryables[stream][0]]
    request = decode(payload, request_cls, key_expr)
    if request.robot != robot:
        raise DecodeError(key_expr, "robot", f"{request.robot!r} does not match the key")
    return encode(getattr(node, answer_name(stream))(request))


def checked(spec: NodeSpec, node: Node, outs: list[Out]) -> list[tuple[str, bytes]]:
    """``(key, payload)`` of each output; an undeclared stream becomes an error event."""
    ready: list[tuple[str, bytes]] = []
    for stream, msg in outs:
        if isinstance(msg, Ros2Sample):  # the ROS 2 side (ros2_ready), not the fetch bus
            continue
        try:
            spec.check_output(stream)
            declared = spec.outputs.get(stream, "ErrorEvent")
            if type(msg).__name__ != declared:
                raise UndeclaredKey(
                    f"node {spec.id!r} sent a {type(msg).__name__} on {stream!r}, "
                    f"which the graph file types {declared}"
                )
            key_expr = keys.key(msg.robot, stream)
        except (UndeclaredKey, ValueError) as exc:
            stream, msg = node.error(msg.robot, stream, "undeclared_output", str(exc), msg.trial)
            key_expr = keys.key(msg.robot, stream)
        ready.append((key_expr, encode(msg)))
    return ready
