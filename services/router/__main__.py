"""``python -m services.router [--listen EP ...] [--connect EP ...] [--zenoh-config FILE]``.

Serves until SIGTERM. Without a file it listens on ``--listen`` (default ``$FETCH_ROUTER`` or
``tcp/127.0.0.1:7447``). A JSON5 file keeps every endpoint it lists, ``listen`` and
``connect`` (a router connecting to another router chains them); ``--listen`` and
``--connect`` replace the file's list of the same name. Multicast scouting is always off, and
a wildcard address (``0.0.0.0``, ``[::]``) is refused. The log names the endpoints of the
configuration in force and every link as it opens and closes (``src -> dst``).
"""

from __future__ import annotations

import argparse
import logging
import signal
import sys
import threading

import zenoh

from shared.bus import config_endpoints, make_config, router_endpoint, setup_logging

log = logging.getLogger("fetch.router")

WILDCARD_HOSTS = ("0.0.0.0", "[::]", "::")


def wildcard_endpoints(endpoints: list[str]) -> list[str]:
    """The endpoints that would bind every interface (``tcp/0.0.0.0:7447``, ``tcp/[::]:1``)."""
    out = []
    for ep in endpoints:
        address = ep.split("/", 1)[-1].split("#", 1)[0]
        host = address.rsplit(":", 1)[0] if address.count(":") == 1 or "]" in address else address
        if host in WILDCARD_HOSTS:
            out.append(ep)
    return out


def router_config(
    listen: list[str] | None, connect: list[str] | None, config_file: str | None
) -> zenoh.Config:
    """The router's configuration: the file's endpoints unless replaced by the flags;
    without a file, ``listen`` (default: the router endpoint) and ``connect`` (default none)."""
    if not config_file:
        listen = listen or [router_endpoint()]
        connect = connect or []
    return make_config("router", connect=connect, listen=listen, config_file=config_file)


def _reason(exc: Exception) -> str:
    """Zenoh's message without the source location it appends (`` at /path/file.rs:12``)."""
    return str(exc).split(" at /", 1)[0]


def _on_link(event: zenoh.LinkEvent) -> None:
    state = "up" if event.kind == zenoh.SampleKind.PUT else "down"
    log.info("link %s: %s -> %s (zid %s)", state, event.link.src, event.link.dst, event.link.zid)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m services.router",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument(
        "--listen",
        action="append",
        default=None,
        metavar="EP",
        help="endpoint to listen on, repeatable (default: the file's, else $FETCH_ROUTER "
        "or tcp/127.0.0.1:7447)",
    )
    parser.add_argument(
        "--connect",
        action="append",
        default=None,
        metavar="EP",
        help="endpoint of another router to connect to, repeatable (default: the file's)",
    )
    parser.add_argument("--zenoh-config", default=None, help="JSON5 router configuration file")
    parser.add_argument("--log-level", default="INFO")
    args = parser.parse_args(argv)
    setup_logging(args.log_level)
    try:
        conf = router_config(args.listen, args.connect, args.zenoh_config)
    except Exception as exc:  # zenoh raises ZError for a missing or broken file
        print(f"router: error: cannot use {args.zenoh_config}: {_reason(exc)}", file=sys.stderr)
        return 2
    listen, connect = config_endpoints(conf, "listen"), config_endpoints(conf, "connect")
    if not listen:
        print("router: error: no listen endpoint (give --listen or a file's)", file=sys.stderr)
        return 2
    wild = wildcard_endpoints(listen)
    if wild:
        print(
            f"router: error: {', '.join(wild)} would listen on every interface; "
            "name the address to serve (e.g. tcp/10.203.0.1:7447)",
            file=sys.stderr,
        )
        return 2
    stop = threading.Event()
    for sig in (signal.SIGTERM, signal.SIGINT):
        signal.signal(sig, lambda *_: stop.set())
    try:
        session = zenoh.open(conf)
    except Exception as exc:  # e.g. an address this host does not have
        print(
            f"router: error: cannot listen on {', '.join(listen)}: {_reason(exc)}", file=sys.stderr
        )
        return 1
    try:
        log.info(
            "router %s listening on %s; connecting to %s",
            session.info.zid(),
            ", ".join(listen),
            ", ".join(connect) or "no other router",
        )
        links = session.info.declare_link_events_listener(_on_link, history=True)
        while not stop.wait(0.5):
            pass
        links.undeclare()
    finally:
        session.close()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
