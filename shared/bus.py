"""Zenoh session factory and the small runtime every service's ``service.py`` uses.

Sessions are always loopback-safe by default: multicast scouting off and explicit endpoints.
The router endpoint comes from ``--router``, else ``$FETCH_ROUTER``, else
``tcp/127.0.0.1:7447``; a JSON5 file (``--zenoh-config`` or ``$FETCH_ZENOH_CONFIG``) may
replace the whole session configuration for multi-host deployments (multicast stays off).

The runtime turns Zenoh callbacks into one queue consumed by the service's main thread, so
handlers never run concurrently; every payload is decoded there, and a bad one becomes an
:class:`~shared.schema.ErrorEvent` on ``fetch/<robot>/error/<service>`` while the service
keeps running.
"""

from __future__ import annotations

import argparse
import json
import logging
import os
import queue
import signal
import threading
import time
from collections.abc import Callable
from typing import Any, TypeVar

import zenoh

from shared import keys
from shared.codec import decode, encode
from shared.errors import DecodeError, QueryError
from shared.schema import ErrorEvent, Message

DEFAULT_ROUTER = "tcp/127.0.0.1:7447"
ENV_ROUTER = "FETCH_ROUTER"
ENV_ZENOH_CONFIG = "FETCH_ZENOH_CONFIG"

log = logging.getLogger("fetch.bus")


def router_endpoint(override: str | None = None) -> str:
    return override or os.environ.get(ENV_ROUTER) or DEFAULT_ROUTER


def make_config(
    mode: str,
    connect: list[str] | None = None,
    listen: list[str] | None = None,
    config_file: str | None = None,
) -> zenoh.Config:
    """A Zenoh configuration with multicast scouting off and the given explicit endpoints."""
    config_file = config_file or os.environ.get(ENV_ZENOH_CONFIG) or None
    # a bare Config() is safe here only because multicast and both endpoint lists are set next
    conf = zenoh.Config.from_file(config_file) if config_file else zenoh.Config()
    conf.insert_json5("mode", json.dumps(mode))
    conf.insert_json5("scouting/multicast/enabled", "false")
    if connect is not None or not config_file:
        conf.insert_json5("connect/endpoints", json.dumps(list(connect or [])))
    if listen is not None or not config_file:
        conf.insert_json5("listen/endpoints", json.dumps(list(listen or [])))
    return conf


def open_client(router: str | None = None, config_file: str | None = None) -> zenoh.Session:
    """A client session connected to the router (see module docstring for the lookup)."""
    config_file = config_file or os.environ.get(ENV_ZENOH_CONFIG) or None
    connect = None if config_file and not router else [router_endpoint(router)]
    return zenoh.open(make_config("client", connect=connect, config_file=config_file))


def add_bus_arguments(parser: argparse.ArgumentParser) -> argparse.ArgumentParser:
    parser.add_argument(
        "--router",
        default=None,
        help=f"router endpoint (default ${ENV_ROUTER} or {DEFAULT_ROUTER})",
    )
    parser.add_argument(
        "--zenoh-config",
        default=None,
        help=f"JSON5 Zenoh client configuration (default ${ENV_ZENOH_CONFIG})",
    )
    parser.add_argument("--log-level", default=os.environ.get("FETCH_LOG_LEVEL", "INFO"))
    return parser


Handler = Callable[[str, Any], None]  # (robot, message)
Decoder = Callable[[bytes, str, str], Any]  # (payload, robot, key) -> message


T = TypeVar("T", bound=Message)


def _RAW(payload: bytes, _robot: str, _key: str) -> bytes:  # marker: deliver undecoded
    return payload


def message_decoder(cls: type[Message]) -> Decoder:
    return lambda payload, _robot, key_expr: decode(payload, cls, key_expr)


class Service:
    """A bus-connected service: subscriptions, publications, liveliness, errors, shutdown."""

    def __init__(self, name: str, router: str | None = None, config_file: str | None = None):
        self.name = name
        self._router, self._config_file = router, config_file
        self._inbox: queue.Queue[tuple[str, bytes, Decoder, Handler] | None] = queue.Queue()
        self._routes: list[tuple[str, Decoder, Handler]] = []
        self._queryables: list[tuple[str, Decoder, Callable[[str, Any], Message]]] = []
        self._timers: list[list[Any]] = []  # [period_s, next_due, fn]
        self._publishers: dict[str, Any] = {}
        self._stop = threading.Event()
        self.session: zenoh.Session | None = None
        self.log = logging.getLogger(f"fetch.{name}")
        self.errors = 0

    # --- declaration -------------------------------------------------------------------
    def subscribe(
        self,
        stream: str,
        cls_or_decoder: type[Message] | Decoder,
        handler: Handler,
        robot: str = keys.ANY,
    ) -> None:
        decoder = (
            message_decoder(cls_or_decoder) if isinstance(cls_or_decoder, type) else cls_or_decoder
        )
        self._routes.append((keys.key(robot, stream), decoder, handler))

    def subscribe_raw(self, key_expr: str, handler: Callable[[str, bytes], None]) -> None:
        """Undecoded samples, ``handler(key, payload)`` (the recorder's ``fetch/**``)."""
        self._routes.append((key_expr, _RAW, handler))

    def queryable(
        self, stream: str, cls: type[Message], handler: Callable[[str, Any], Message]
    ) -> None:
        """Answer queries on ``fetch/*/<stream>``: ``handler(robot, request) -> reply``."""
        self._queryables.append((keys.key(keys.ANY, stream), message_decoder(cls), handler))

    def query(
        self, robot: str, stream: str, request: Message, reply_cls: type[T], timeout_s: float = 5.0
    ) -> T:
        """Ask the queryable on ``fetch/<robot>/<stream>``; the decoded reply.

        Raises :class:`QueryError` when nobody answers in time or the reply is bad."""
        assert self.session is not None, "service is not running"
        key_expr = keys.key(robot, stream)
        replies = self.session.get(key_expr, payload=encode(request), timeout=timeout_s)
        for reply in replies:
            if reply.ok is None:
                raise QueryError(f"{key_expr}: error reply {reply.err.payload.to_string()!r}")
            try:
                return decode(reply.ok.payload.to_bytes(), reply_cls, key_expr)
            except DecodeError as exc:
                raise QueryError(str(exc)) from None
        raise QueryError(f"{key_expr}: no reply within {timeout_s} s (is the service up?)")

    def every(self, period_s: float, fn: Callable[[], None]) -> None:
        """Call ``fn`` from the main loop every ``period_s`` seconds of wall time."""
        self._timers.append([period_s, time.monotonic() + period_s, fn])

    # --- publication -------------------------------------------------------------------
    def put(self, key_expr: str, payload: bytes) -> None:
        pub = self._publishers.get(key_expr)
        if pub is None:
            assert self.session is not None, "service is not running"
            # BLOCK: in lock-step one lost sample stalls a trial; never drop one under load
            pub = self._publishers[key_expr] = self.session.declare_publisher(
                key_expr, congestion_control=zenoh.CongestionControl.BLOCK
            )
        pub.put(payload)

    def publish(self, robot: str, stream: str, msg: Message) -> None:
        self.put(keys.key(robot, stream), encode(msg))

    def report_error(
        self, robot: str, key_expr: str, error: str, detail: str = "", trial: str = ""
    ) -> None:
        self.errors += 1
        self.log.warning("error on %s: %s %s", key_expr, error, detail)
        robot = robot if robot and robot != keys.ANY else "unknown"
        try:
            event = ErrorEvent(
                robot=robot,
                trial=trial,
                service=self.name,
                key=key_expr,
                error=error[:4000],
                detail=detail[:4000],
            )
            self.put(keys.error_key(robot, self.name), encode(event))
        except Exception:  # an error report must never take the service down
            self.log.exception("could not publish error event")

    # --- running -----------------------------------------------------------------------
    def stop(self) -> None:
        self._stop.set()
        self._inbox.put(None)

    def _enqueue(self, decoder: Decoder, handler: Handler) -> Callable[[zenoh.Sample], None]:
        def callback(sample: zenoh.Sample) -> None:
            if sample.kind == zenoh.SampleKind.PUT:
                self._inbox.put((str(sample.key_expr), sample.payload.to_bytes(), decoder, handler))

        return callback

    def _enqueue_query(self, decoder: Decoder, handler: Callable[[str, Any], Message]):
        def callback(query: zenoh.Query) -> None:
            payload = query.payload.to_bytes() if query.payload is not None else b""

            def decode_or_refuse(data: bytes, robot: str, key_expr: str) -> Any:
                try:
                    return decoder(data, robot, key_expr)
                except DecodeError as exc:
                    query.reply_err(str(exc))
                    query.drop()
                    raise

            self._inbox.put(
                (
                    str(query.key_expr),
                    payload,
                    decode_or_refuse,
                    lambda robot, msg: self._answer(query, robot, msg, handler),
                )
            )

        return callback

    def _answer(
        self, query: zenoh.Query, robot: str, msg: Any, handler: Callable[[str, Any], Message]
    ) -> None:
        try:
            reply = handler(robot, msg)
        except Exception as exc:
            query.reply_err(f"{type(exc).__name__}: {exc}")
            query.drop()
            raise
        query.reply(query.key_expr, encode(reply))
        query.drop()  # finalise now, so the querier is not left waiting for more replies

    def _dispatch(self, key_expr: str, payload: bytes, decoder: Decoder, handler: Handler) -> None:
        if decoder is _RAW:
            try:
                handler(key_expr, payload)
            except Exception as exc:
                self.log.exception("raw handler failed on %s", key_expr)
                self.report_error("", key_expr, "handler_error", f"{type(exc).__name__}: {exc}")
            return
        try:
            robot, _stream = keys.parse(key_expr)
        except ValueError as exc:
            self.report_error("", key_expr, str(exc))
            return
        try:
            msg = decoder(payload, robot, key_expr)
        except DecodeError as exc:
            self.report_error(robot, key_expr, "decode_error", str(exc))
            return
        try:
            handler(robot, msg)
        except Exception as exc:  # a handler fault is reported, never fatal
            self.log.exception("handler failed on %s", key_expr)
            self.report_error(
                robot,
                key_expr,
                "handler_error",
                f"{type(exc).__name__}: {exc}",
                trial=getattr(msg, "trial", ""),
            )

    def _run_timers(self) -> float:
        now = time.monotonic()
        wait = 0.5
        for timer in self._timers:
            period, due, fn = timer
            if now >= due:
                timer[1] = max(due + period, now)
                try:
                    fn()
                except Exception as exc:
                    self.log.exception("timer failed")
                    self.report_error("", f"timer/{self.name}", "timer_error", repr(exc))
            wait = min(wait, max(0.0, timer[1] - time.monotonic()))
        return wait

    def run(self, on_start: Callable[[], None] | None = None) -> None:
        """Open the session, declare everything, and serve until SIGTERM / SIGINT / stop()."""
        if threading.current_thread() is threading.main_thread():
            for sig in (signal.SIGTERM, signal.SIGINT):
                signal.signal(sig, lambda *_: self.stop())
        self.session = open_client(self._router, self._config_file)
        subscribers, token = [], None
        try:
            for key_expr, decoder, handler in self._routes:
                # indirect=False: the callback (a queue put) runs on the network thread, so
                # samples keep their arrival order across all of this service's keys
                callback = zenoh.handlers.Callback(self._enqueue(decoder, handler), indirect=False)
                subscribers.append(self.session.declare_subscriber(key_expr, callback))
            for key_expr, decoder, handler in self._queryables:
                subscribers.append(
                    self.session.declare_queryable(
                        key_expr,
                        zenoh.handlers.Callback(
                            self._enqueue_query(decoder, handler), indirect=False
                        ),
                    )
                )
            token = self.session.liveliness().declare_token(keys.alive(self.name))
            self.log.info("%s up, router %s", self.name, router_endpoint(self._router))
            if on_start:
                on_start()
            while not self._stop.is_set():
                wait = self._run_timers() if self._timers else 0.5
                try:
                    item = self._inbox.get(timeout=wait)
                except queue.Empty:
                    continue
                if item is None:
                    continue
                self._dispatch(*item)
        finally:
            for sub in subscribers:
                sub.undeclare()
            if token is not None:
                token.undeclare()
            for pub in self._publishers.values():
                pub.undeclare()
            self.session.close()
            self.session = None
            self.log.info("%s stopped", self.name)


def setup_logging(level: str = "INFO") -> None:
    logging.basicConfig(
        level=getattr(logging, str(level).upper(), logging.INFO),
        format="%(asctime)s %(levelname)s %(name)s: %(message)s",
    )
