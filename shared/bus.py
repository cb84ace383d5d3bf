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

import zenoh

from shared import keys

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


def setup_logging(level: str = "INFO") -> None:
    logging.basicConfig(
        level=getattr(logging, str(level).upper(), logging.INFO),
        format="%(asctime)s %(levelname)s %(name)s: %(message)s",
    )
