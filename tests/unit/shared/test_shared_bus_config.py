"""Every Zenoh configuration the project opens: multicast scouting off, loopback endpoints."""

import json

from shared.bus import DEFAULT_ROUTER, make_config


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
