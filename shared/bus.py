"""The Zenoh session factory every process uses (the runtime of nodes is ``shared.runtime``).

Sessions are always loopback-safe by default: multicast scouting off and explicit endpoints.
The router endpoint comes from ``--router``, else ``$FETCH_ROUTER``, else
``tcp/127.0.0.1:7447``; a JSON5 file (``--zenoh-config`` or ``$FETCH_ZENOH_CONFIG``) may
replace the whole session configuration for multi-host deployments (multicast stays off).
A namespace (``namespace=``) puts every key of a session under a prefix on the wire, so the
session and the rest of the mesh do not hear each other (replay uses it).

The runtime that serves nodes on such a session is :mod:`shared.runtime`.
"""

from __future__ import annotations

import argparse
import json
import logging
import os
import threading
import time

import zenoh

from shared import keys

DEFAULT_ROUTER = "tcp/127.0.0.1:7447"
ENV_ROUTER = "FETCH_ROUTER"
ENV_ZENOH_CONFIG = "FETCH_ZENOH_CONFIG"
# Zenoh does its network work on five thread pools (rx, tx, acc, net, app), so a sample
# changes threads, often CPUs, several times on its way through a process. For a lock-step
# mesh of small messages fewer pools are faster: receiving, accepting and the rest share the
# application's pool, and only sending keeps its own. Sending must keep it: a task that
# finds a link's queue full waits on its thread (congestion control BLOCK) for the sender to
# empty it, so a sender on that same thread would never run. Every process of ours sets it
# before its first session (Zenoh reads it then); a ZENOH_RUNTIME of the user's own is kept.
ENV_ZENOH_RUNTIME = "ZENOH_RUNTIME"
POOLS = "(rx: (handover: app), acc: (handover: app), net: (handover: app))"
os.environ.setdefault(ENV_ZENOH_RUNTIME, POOLS)

log = logging.getLogger("fetch.bus")


def router_endpoint(override: str | None = None) -> str:
    return override or os.environ.get(ENV_ROUTER) or DEFAULT_ROUTER


def make_config(
    mode: str,
    connect: list[str] | None = None,
    listen: list[str] | None = None,
    config_file: str | None = None,
    namespace: str | None = None,
) -> zenoh.Config:
    """A Zenoh configuration with multicast scouting off and the given explicit endpoints.

    Without a file, the whole configuration is written here: mode, multicast off, and both
    endpoint lists (loopback ones, from the callers). A deployment file keeps all its own
    endpoints unless ``connect``/``listen`` are given; multicast is forced off either way.
    ``namespace`` (checked by :func:`shared.keys.namespace`) prefixes every key on the wire."""
    config_file = config_file or os.environ.get(ENV_ZENOH_CONFIG) or None
    if not config_file:
        conf = zenoh.Config.from_json5(
            json.dumps(
                {
                    "mode": mode,
                    "scouting": {"multicast": {"enabled": False}},
                    "connect": {"endpoints": list(connect or [])},
                    "listen": {"endpoints": list(listen or [])},
                }
            )
        )
    else:
        conf = zenoh.Config.from_file(config_file)
        conf.insert_json5("mode", json.dumps(mode))
        conf.insert_json5("scouting/multicast/enabled", "false")
        if connect is not None:
            conf.insert_json5("connect/endpoints", json.dumps(list(connect)))
        if listen is not None:
            conf.insert_json5("listen/endpoints", json.dumps(list(listen)))
    if namespace:
        conf.insert_json5("namespace", json.dumps(keys.namespace(namespace)))
    return conf


def config_endpoints(conf: zenoh.Config, which: str) -> list[str]:
    """The ``listen`` or ``connect`` endpoints a configuration really holds (a per-mode
    mapping, ``{router: [...], peer: [...]}``, gives the list of its own mode)."""
    value = json.loads(conf.get_json(f"{which}/endpoints") or "[]")
    if isinstance(value, dict):
        value = value.get(json.loads(conf.get_json("mode") or '"client"'), [])
    return [str(v) for v in value or []]


def describe_links(session: zenoh.Session) -> str:
    """The session's open links as ``src -> dst`` (the addresses really in use)."""
    links = [f"{link.src} -> {link.dst}" for link in session.info.links()]
    return ", ".join(links) if links else "no link"


def open_client(
    router: str | None = None, config_file: str | None = None, namespace: str | None = None
) -> zenoh.Session:
    """A client session connected to the router (see module docstring for the lookup)."""
    return zenoh.open(client_config(router, config_file, namespace))


def client_config(
    router: str | None = None, config_file: str | None = None, namespace: str | None = None
) -> zenoh.Config:
    """The configuration :func:`open_client` opens: ``router`` replaces the connect
    endpoints of a file; without a file, the router endpoint is the only one."""
    config_file = config_file or os.environ.get(ENV_ZENOH_CONFIG) or None
    connect = None if config_file and not router else [router_endpoint(router)]
    return make_config("client", connect=connect, config_file=config_file, namespace=namespace)


RETRY_S = 0.5  # how often a service tries a router that is not up yet


def open_client_waiting(
    router: str | None = None,
    config_file: str | None = None,
    stop: threading.Event | None = None,
    name: str = "",
    namespace: str | None = None,
) -> zenoh.Session | None:
    """A client session, waiting for a router that is not up yet (one log line when it is
    not, one when it is); None when ``stop`` is set first. Once open, Zenoh reconnects the
    session by itself after a router restart, declarations included."""
    endpoint = router_endpoint(router)
    waited = 0.0
    while True:
        try:
            session = open_client(router, config_file, namespace)
        except zenoh.ZError as exc:
            if waited == 0.0:
                log.warning(
                    "%s: router %s is not up yet (%s); waiting for it, retrying every %g s",
                    name or "client",
                    endpoint,
                    str(exc).split(" at ")[0],
                    RETRY_S,
                )
            waited += RETRY_S
            if stop is not None and stop.wait(RETRY_S):
                return None
            if stop is None:
                time.sleep(RETRY_S)
            continue
        if waited:
            log.info("%s: router %s is up after %.1f s", name or "client", endpoint, waited)
        return session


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
    parser.add_argument(
        "--robots",
        type=_robots,
        default=None,
        help="the robots this mesh serves: names joined with ',', or N for robot1..robotN "
        "(default: any robot); samples of any other robot are refused with an error event",
    )
    return parser


def _robots(spec: str) -> frozenset[str] | None:
    from shared.bounds import robot_list  # bounds needs no Zenoh; keep the import light

    try:
        return robot_list(spec)
    except ValueError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def setup_logging(level: str = "INFO") -> None:
    logging.basicConfig(
        level=getattr(logging, str(level).upper(), logging.INFO),
        format="%(asctime)s %(levelname)s %(name)s: %(message)s",
    )
