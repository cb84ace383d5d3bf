"""Every Zenoh configuration the project opens: multicast scouting off, loopback endpoints."""

import json
import os
import socket
import subprocess
import sys

import pytest

from shared.bus import DEFAULT_ROUTER, client_config, config_endpoints, make_config


def get(conf, key):
    return json.loads(conf.get_json(key))


def test_a_default_client_config_is_loopback_without_multicast(monkeypatch):
    monkeypatch.delenv("FETCH_ZENOH_CONFIG", raising=False)
    conf = make_config("client", connect=[DEFAULT_ROUTER])
    assert get(conf, "scouting/multicast/enabled") is False
    assert get(conf, "connect/endpoints") == ["tcp/127.0.0.1:7447"]
    assert get(conf, "listen/endpoints") == []
    # with no endpoints given the lists are set empty, never left to Zenoh's defaults
    bare = make_config("peer")
    assert get(bare, "scouting/multicast/enabled") is False
    assert get(bare, "connect/endpoints") == [] and get(bare, "listen/endpoints") == []


def test_a_config_file_still_gets_multicast_off(tmp_path, monkeypatch):
    monkeypatch.delenv("FETCH_ZENOH_CONFIG", raising=False)
    f = tmp_path / "client.json5"
    f.write_text(
        '{ mode: "client", connect: { endpoints: ["tcp/127.0.0.1:7999"] },'
        " scouting: { multicast: { enabled: true } } }"
    )
    conf = make_config("client", config_file=str(f))
    assert get(conf, "scouting/multicast/enabled") is False
    assert get(conf, "connect/endpoints") == ["tcp/127.0.0.1:7999"]


def test_a_namespace_prefixes_the_session_and_a_bad_one_is_refused(monkeypatch):
    monkeypatch.delenv("FETCH_ZENOH_CONFIG", raising=False)
    conf = make_config("client", connect=[DEFAULT_ROUTER], namespace="replay")
    assert get(conf, "namespace") == "replay"
    assert get(make_config("client"), "namespace") is None
    with pytest.raises(ValueError, match="namespace"):
        make_config("client", namespace="replay/*")


def test_config_endpoints_reads_lists_and_per_mode_maps(tmp_path, monkeypatch):
    monkeypatch.delenv("FETCH_ZENOH_CONFIG", raising=False)
    f = tmp_path / "router.json5"
    f.write_text(
        '{ mode: "router", listen: { endpoints: { router: ["tcp/127.0.0.1:7001"], peer: [] } },'
        ' connect: { endpoints: ["tcp/127.0.0.1:7002", "tcp/127.0.0.1:7003"] } }'
    )
    conf = make_config("router", config_file=str(f))
    assert config_endpoints(conf, "listen") == ["tcp/127.0.0.1:7001"]
    assert config_endpoints(conf, "connect") == ["tcp/127.0.0.1:7002", "tcp/127.0.0.1:7003"]
    # a router endpoint given to a client replaces the file's connect list, and only it
    client = client_config("tcp/127.0.0.1:7009", str(f))
    assert config_endpoints(client, "connect") == ["tcp/127.0.0.1:7009"]
    assert config_endpoints(client_config(None, str(f)), "connect") == [
        "tcp/127.0.0.1:7002",
        "tcp/127.0.0.1:7003",
    ]


THREADS = """
import collections, os, time
from shared.bus import make_config
import zenoh
a = zenoh.open(make_config("peer", listen=["tcp/127.0.0.1:{port}"]))
b = zenoh.open(make_config("peer", connect=["tcp/127.0.0.1:{port}"]))
time.sleep(0.5)  # the link between the two is up, with its rx and tx tasks
pools = collections.Counter(
    open(f"/proc/self/task/{{t}}/comm").read().strip().rsplit("-", 1)[0]
    for t in os.listdir("/proc/self/task")
)
print(" ".join(sorted(pools)))
b.close()
a.close()
"""


def _zenoh_pools(port: int, env: dict) -> set[str]:
    out = subprocess.run(
        [sys.executable, "-c", THREADS.format(port=port)],
        env=env,
        capture_output=True,
        text=True,
        timeout=30,
        check=True,
    )
    return set(out.stdout.split())


@pytest.mark.skipif(not os.path.isdir("/proc/self/task"), reason="needs /proc")
def test_every_process_runs_zenoh_on_two_thread_pools_unless_the_user_sets_its_own():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    env = {k: v for k, v in os.environ.items() if k != "ZENOH_RUNTIME"}
    ours = _zenoh_pools(port, env)
    assert {"app", "tx"} <= ours and not ours & {"rx", "acc", "net"}
    # a ZENOH_RUNTIME of the user's own is kept: Zenoh's own pools (rx, tx, ...) come back
    theirs = _zenoh_pools(port, {**env, "ZENOH_RUNTIME": "(app: (worker_threads: 2))"})
    assert {"rx", "tx"} <= theirs
