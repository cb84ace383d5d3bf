"""The checks fetch-robot makes before it starts anything (services/cli/checks.py)."""

from __future__ import annotations

import socket
from pathlib import Path

import pytest

from services.cli import checks
from services.cli.checks import CliError
from services.experiment.__main__ import default_out
from shared import paths


def test_a_listening_port_is_busy_and_a_free_one_is_not():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        s.listen()
        port = s.getsockname()[1]
        with pytest.raises(CliError, match=f"port {port} on 127.0.0.1 is in use"):
            checks.port_free(port)
    checks.port_free(port)  # closed again: free


def test_zenoh_reason_drops_the_rust_source_location():
    exc = RuntimeError(
        "Unable to connect to any of [Single(tcp/127.0.0.1:1)]!  at /root/.cargo/git/"
        "checkouts/zenoh-x/zenoh/src/net/runtime/orchestrator.rs:447."
    )
    assert checks.zenoh_reason(exc) == "Unable to connect to any of [Single(tcp/127.0.0.1:1)]!"


def test_writable_folder_creates_nothing_and_refuses_one_under_a_file(tmp_path):
    assert checks.writable_folder(tmp_path / "a" / "b") == tmp_path / "a" / "b"
    assert not (tmp_path / "a").exists() and not list(tmp_path.iterdir())
    (tmp_path / "f").write_text("")
    with pytest.raises(CliError, match="cannot write to .* --out"):
        checks.writable_folder(tmp_path / "f" / "out")


def test_the_run_folder_is_the_checkout_s_or_the_environment_s(monkeypatch, tmp_path):
    monkeypatch.delenv(paths.ENV_RUN_DIR, raising=False)
    assert paths.is_checkout() and paths.run_dir() == paths.ROOT / ".run"
    monkeypatch.setenv(paths.ENV_RUN_DIR, str(tmp_path / "run"))
    assert paths.run_dir() == tmp_path / "run"


def test_the_mesh_info_falls_back_to_the_defaults_without_a_pid_file(tmp_path, monkeypatch):
    monkeypatch.setenv("FETCH_ROUTER", "tcp/127.0.0.1:17123")
    info = checks.mesh_info(tmp_path / "mesh.json")
    assert not info.up and info.router == "tcp/127.0.0.1:17123" and info.scenario == ""
    (tmp_path / "mesh.json").write_text(
        '{"router": "tcp/127.0.0.1:17124", "world": "/w/home.yaml", "homes": "", '
        '"scenario": "mug", "pids": {}}'
    )
    info = checks.mesh_info(tmp_path / "mesh.json")
    assert info.up and (info.router, info.world, info.scenario) == (
        "tcp/127.0.0.1:17124",
        "/w/home.yaml",
        "mug",
    )


def test_each_kind_of_run_has_its_own_output_folder():
    assert default_out(checks.DEFAULT_CORPUS) == Path("results/experiment")
    assert default_out(Path("scenarios/examples/heldout_test.jsonl")) == Path(
        "results/heldout_test"
    )
    assert default_out(None) == Path("results/fetch")
