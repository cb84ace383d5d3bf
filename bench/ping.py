"""The floor under every hop: a plain Python -> router -> Python ping-pong round trip.

Two processes on one router: this one publishes a payload of about an odometry message's
size and waits for it to come back; the echo (``python -m bench.ping --echo --router EP``,
started by :func:`round_trips`) answers as a service's runtime does (its callback only
enqueues, its main thread publishes, BLOCK congestion control). Half a round trip is the
least one hop of the lock-step loop can take on this machine, whatever the node does.

Usage: python -m bench.ping [--router EP] [--count 2000]
"""

from __future__ import annotations

import argparse
import queue
import signal
import statistics
import subprocess
import sys
import threading
import time
from dataclasses import dataclass

import zenoh

from shared import keys
from shared.bus import open_client

PING = keys.key("benchping", "ping")
PONG = keys.key("benchping", "pong")
PAYLOAD = bytes(180)  # about one msgpack Odometry
WARM_UP = 200


@dataclass(frozen=True, kw_only=True)
class PingFigures:
    """Round trips measured, their median and 90th percentile (µs)."""

    count: int
    median_us: float
    p90_us: float

    @property
    def hop_us(self) -> float:
        """Half the median round trip: one publisher -> router -> subscriber leg."""
        return self.median_us / 2


def echo(router: str) -> None:
    """Answer every ping with a pong until SIGTERM."""
    session = open_client(router=router)
    inbox: queue.SimpleQueue[bytes | None] = queue.SimpleQueue()  # put safe in a handler
    signal.signal(signal.SIGTERM, lambda *_: inbox.put(None))
    try:
        pub = session.declare_publisher(PONG, congestion_control=zenoh.CongestionControl.BLOCK)
        sub = session.declare_subscriber(
            PING,
            zenoh.handlers.Callback(lambda s: inbox.put(s.payload.to_bytes()), indirect=False),
        )
        print("ready", flush=True)
        while (payload := inbox.get()) is not None:
            pub.put(payload)
        sub.undeclare()
    finally:
        session.close()


def round_trips(router: str, count: int = 2000) -> PingFigures:
    """``count`` round trips to an echo process of our own on ``router``."""
    proc = subprocess.Popen(
        [sys.executable, "-m", "bench.ping", "--echo", "--router", router],
        stdout=subprocess.PIPE,
        stdin=subprocess.DEVNULL,
    )
    session = open_client(router=router)
    try:
        assert proc.stdout is not None
        proc.stdout.readline()  # "ready": its subscriber is declared
        back = threading.Event()
        sub = session.declare_subscriber(
            PONG, zenoh.handlers.Callback(lambda _s: back.set(), indirect=False)
        )
        pub = session.declare_publisher(PING, congestion_control=zenoh.CongestionControl.BLOCK)
        time.sleep(0.3)  # the router has both subscriptions
        times = []
        for i in range(WARM_UP + count):
            back.clear()
            t0 = time.perf_counter()
            pub.put(PAYLOAD)
            if not back.wait(5.0):
                raise RuntimeError("the echo process did not answer within 5 s")
            if i >= WARM_UP:
                times.append(time.perf_counter() - t0)
        sub.undeclare()
        pub.undeclare()
    finally:
        session.close()
        proc.terminate()
        try:
            proc.wait(5.0)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
    return PingFigures(
        count=len(times),
        median_us=statistics.median(times) * 1e6,
        p90_us=statistics.quantiles(times, n=10)[8] * 1e6,
    )


def main(argv: list[str] | None = None) -> None:
    p = argparse.ArgumentParser(prog="python -m bench.ping", description=__doc__)
    p.add_argument("--router", default=None, help="a router endpoint (default: one of ours)")
    p.add_argument("--count", type=int, default=2000)
    p.add_argument("--echo", action="store_true", help=argparse.SUPPRESS)
    args = p.parse_args(argv)
    if args.echo:
        echo(args.router)
        return
    from bench.mesh_runs import bare_router

    with bare_router(args.router) as router:
        f = round_trips(router, args.count)
    print(
        f"Python -> router -> Python round trip, {f.count}: median {f.median_us:.0f} µs, "
        f"p90 {f.p90_us:.0f} µs (one leg {f.hop_us:.0f} µs)"
    )


if __name__ == "__main__":
    main()
