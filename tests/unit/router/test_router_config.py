"""The router's configuration: every endpoint of its file holds unless a flag replaces it."""

import pytest

from services.router.__main__ import main, router_config, wildcard_endpoints
from shared.bus import config_endpoints

CHAINED = """{
  mode: "router",
  listen: { endpoints: ["tcp/127.0.0.1:7101", "tcp/127.0.0.1:7102"] },
  connect: { endpoints: ["tcp/127.0.0.1:7200"] },
  scouting: { multicast: { enabled: true } },
}"""


@pytest.fixture()
def chained(tmp_path, monkeypatch):
    monkeypatch.delenv("FETCH_ZENOH_CONFIG", raising=False)
    monkeypatch.delenv("FETCH_ROUTER", raising=False)
    f = tmp_path / "router.json5"
    f.write_text(CHAINED)
    return str(f)


def endpoints(conf):
    return config_endpoints(conf, "listen"), config_endpoints(conf, "connect")


def test_a_file_keeps_its_listen_and_connect_endpoints(chained):
    conf = router_config(None, None, chained)
    assert endpoints(conf) == (
        ["tcp/127.0.0.1:7101", "tcp/127.0.0.1:7102"],
        ["tcp/127.0.0.1:7200"],
    )
    assert conf.get_json("scouting/multicast/enabled") == "false"


def test_flags_replace_only_their_own_list(chained):
    conf = router_config(["tcp/127.0.0.1:7300"], None, chained)
    assert endpoints(conf) == (["tcp/127.0.0.1:7300"], ["tcp/127.0.0.1:7200"])
    conf = router_config(None, ["tcp/127.0.0.1:7400"], chained)
    assert endpoints(conf)[1] == ["tcp/127.0.0.1:7400"]


def test_without_a_file_the_router_listens_on_loopback_and_connects_nowhere(monkeypatch):
    monkeypatch.delenv("FETCH_ZENOH_CONFIG", raising=False)
    monkeypatch.delenv("FETCH_ROUTER", raising=False)
    assert endpoints(router_config(None, None, None)) == (["tcp/127.0.0.1:7447"], [])


def test_wildcard_addresses_are_found():
    assert wildcard_endpoints(
        ["tcp/0.0.0.0:7447", "tcp/[::]:7447", "tcp/10.203.0.1:7447", "tcp/[::1]:1", "udp/::"]
    ) == ["tcp/0.0.0.0:7447", "tcp/[::]:7447", "udp/::"]


def test_a_wildcard_listen_endpoint_is_refused_in_one_line(capsys, monkeypatch):
    monkeypatch.delenv("FETCH_ZENOH_CONFIG", raising=False)
    assert main(["--listen", "tcp/0.0.0.0:17699"]) == 2
    err = capsys.readouterr().err.strip()
    assert "every interface" in err and "\n" not in err


def test_a_missing_file_is_one_line(capsys, tmp_path):
    assert main(["--zenoh-config", str(tmp_path / "nope.json5")]) == 2
    err = capsys.readouterr().err.strip()
    assert "nope.json5" in err and "\n" not in err and ".rs:" not in err
