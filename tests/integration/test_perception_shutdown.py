"""The perception service's shutdown: SIGTERM stops it and its liveliness token goes with
it, on a router of its own (the shared one keeps serving the other tests)."""

from __future__ import annotations

import socket
import subprocess
import sys
from pathlib import Path

from shared.bus import open_client
from tests.integration.test_perception_service import (
    REPO,
    sigterm,
    start_service,
    token_present,
    wait_until,
)


def free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


def test_sigterm_stops_the_service_and_the_router(tmp_path: Path) -> None:
    """A router and a service of their own, so that the shared ones keep serving."""
    endpoint = f"tcp/127.0.0.1:{free_port()}"
    with open(tmp_path / "router.log", "wb") as log:
        router = subprocess.Popen(
            [sys.executable, "-m", "services.router", "--listen", endpoint],
            cwd=REPO,
            stdout=log,
            stderr=subprocess.STDOUT,
        )
    service = None
    session = None
    try:

        def opened() -> bool:
            nonlocal session
            try:
                session = open_client(router=endpoint)
            except Exception:  # the router is not listening yet
                return False
            return True

        assert wait_until(opened, 15.0), (tmp_path / "router.log").read_text()
        service = start_service(endpoint, tmp_path / "perception.log")
        assert wait_until(lambda: token_present(session), 20.0)
        assert sigterm(service) == 0, (tmp_path / "perception.log").read_text()
        assert wait_until(lambda: not token_present(session), 5.0)  # the token went with it
    finally:
        if session is not None:
            session.close()
        service_code = sigterm(service) if service is not None else 0
        router_code = sigterm(router)
    assert service_code == 0
    assert router_code == 0, (tmp_path / "router.log").read_text()
