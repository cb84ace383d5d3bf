"""Every Zenoh configuration the project opens: multicast scouting off, loopback endpoints."""

import json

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
