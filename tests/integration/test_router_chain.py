"""Two router processes chained by their configuration files alone, on loopback: every
endpoint of each file holds (two listen endpoints, one connect) and the logs name them."""

from __future__ import annotations

import json
from pathlib import Path

from conftest import free_port, start_process, stop_process, wait_for

from shared.bus import open_client


def router_file(path: Path, listen: list[str], connect: list[str]) -> str:
    path.write_text(
        json.dumps(
            {
                "mode": "router",
                "listen": {"endpoints": listen},
                "connect": {"endpoints": connect},
                "scouting": {"multicast": {"enabled": False}},
            }
        )
    )
    return str(path)


def test_two_routers_chained_by_configuration(tmp_path: Path):
    a1, a2, b = (f"tcp/127.0.0.1:{free_port()}" for _ in range(3))
    file_a = router_file(tmp_path / "a.json5", [a1, a2], [])
    file_b = router_file(tmp_path / "b.json5", [b], [a1])
    log_a, log_b = tmp_path / "a.log", tmp_path / "b.log"
    router_a = start_process(["-m", "services.router", "--zenoh-config", file_a], log_a)
    router_b = start_process(["-m", "services.router", "--zenoh-config", file_b], log_b)
    sessions = []
    try:
        assert wait_for(lambda: "link up" in log_b.read_text(), timeout=20), log_b.read_text()
        # a client of A's second endpoint hears a client of B: the chain carries samples
        for endpoint in (a2, b):
            sessions.append(open_client(router=endpoint))
        got: list[bytes] = []
        sub = sessions[0].declare_subscriber(
            "fetch/chain/**", lambda s: got.append(bytes(s.payload.to_bytes()))
        )
        assert wait_for(
            lambda: (sessions[1].put("fetch/chain/ping", b"over two routers"), bool(got))[1],
            timeout=20,
        )
        assert got[0] == b"over two routers"
        sub.undeclare()
    finally:
        for s in sessions:
            s.close()
        assert stop_process(router_b) == 0
        assert stop_process(router_a) == 0
    text_a, text_b = log_a.read_text(), log_b.read_text()
    assert f"listening on {a1}, {a2}; connecting to no other router" in text_a
    assert f"listening on {b}; connecting to {a1}" in text_b
    assert f"-> {a1}" in text_b  # B's link to A, by the address really used
    assert ":7447" not in text_a + text_b and "Traceback" not in text_a + text_b
