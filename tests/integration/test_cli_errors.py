"""Every failure a user can cause with ``fetch-robot`` (and the make targets over it) is one
line naming the cause and the fix, without a traceback, and a non-zero exit."""

from __future__ import annotations

import os
import socket
import subprocess
import sys
from pathlib import Path

import pytest

from tests.busutil import REPO, free_port

SCENARIOS = "fork, glasses_case, statue, laptop, monitor, mug"


@pytest.fixture()
def env(tmp_path: Path) -> dict[str, str]:
    e = {**os.environ, "FETCH_RUN_DIR": str(tmp_path / "run")}
    e.pop("FETCH_ROUTER", None)
    return e


def run(args: list[str], env: dict[str, str], module: str = "services.cli"):
    return subprocess.run(
        [sys.executable, "-m", module, *args],
        cwd=REPO,
        env=env,
        capture_output=True,
        text=True,
        timeout=120,
    )


def one_line_error(done: subprocess.CompletedProcess, *words: str) -> str:
    """The single line of stderr, after checking the exit code and the absence of a
    traceback; every one of ``words`` must be in it."""
    assert done.returncode != 0, done.stdout
    assert "Traceback" not in done.stderr + done.stdout
    lines = [ln for ln in done.stderr.splitlines() if ln.strip()]
    assert len(lines) == 1, done.stderr
    for w in words:
        assert w in lines[0], lines[0]
    return lines[0]


def unreachable() -> str:
    return f"tcp/127.0.0.1:{free_port()}"  # nothing listens there


# --- router unreachable --------------------------------------------------------------------


def test_fetch_with_no_router_says_start_the_mesh(env):
    router = unreachable()
    done = run(["fetch", "the fork is on the table", "--router", router], env)
    line = one_line_error(done, f"cannot reach the Zenoh router at {router}", "make up")
    assert ".rs:" not in line  # no Rust source location


def test_the_experiment_module_with_no_router_is_one_line(env, tmp_path):
    router = unreachable()
    args = ["--text", "the fork", "--router", router, "--out", str(tmp_path / "o")]
    line = one_line_error(run(args, env, module="services.experiment"), router, "make up")
    assert ".rs:" not in line


def test_status_with_no_router_says_start_the_mesh(env):
    one_line_error(run(["mesh", "status", "--router", unreachable()], env), "make up")


def test_replay_with_no_router_says_start_the_mesh(env, tmp_path):
    rec = tmp_path / "some.rrd"
    rec.write_bytes(b"")
    one_line_error(run(["replay", str(rec), "--router", unreachable()], env), "cannot reach")


def test_make_fetch_with_no_mesh_is_one_line_from_the_command(env, tmp_path):
    port, out = str(free_port()), tmp_path / "fetch-out"
    done = subprocess.run(
        ["make", "-s", "-C", str(REPO), "fetch", f"PORT={port}", "TEXT=the fork", f"OUT={out}"],
        env=env,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert done.returncode != 0 and "Traceback" not in done.stderr
    ours = [ln for ln in done.stderr.splitlines() if ln.startswith("fetch-robot")]
    assert len(ours) == 1 and f"127.0.0.1:{port}" in ours[0] and "make up" in ours[0]
    assert not out.exists()  # a refused command changes nothing


# --- port busy -----------------------------------------------------------------------------


def test_mesh_up_on_a_busy_port_refuses_at_once(env, tmp_path):
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        s.listen()
        port = s.getsockname()[1]
        done = run(["mesh", "up", "--port", str(port)], env)
    one_line_error(done, f"port {port} on 127.0.0.1 is in use", "--port", "make down")
    assert not (tmp_path / "run" / "mesh.json").exists()  # nothing was started


# --- files missing -------------------------------------------------------------------------


@pytest.mark.parametrize(
    "args, words",
    [
        (["replay", "no/such.rrd"], ["recording", "no/such.rrd", "does not exist"]),
        (["export", "no/such.rrd"], ["recording", "does not exist"]),
        (["experiment", "--corpus", "no/such.jsonl"], ["corpus", "does not exist", "--corpus"]),
        (["mesh", "up", "--port", "0", "--world", "no/such.yaml"], ["port 0"]),
        (["mesh", "up", "--world", "no/such.yaml"], ["world file", "does not exist", "--world"]),
        (["mesh", "up", "--homes", "no/such/dir"], ["homes folder", "does not exist", "--homes"]),
    ],
)
def test_a_missing_file_names_it_and_the_flag(env, args, words):
    if "up" in args and "--port" not in args:
        args = [*args, "--port", str(free_port())]
    one_line_error(run(args, env), *words)


def test_a_file_that_is_no_recording_is_refused(env, tmp_path):
    bad = tmp_path / "notes.rrd"
    bad.write_text("not a recording")
    one_line_error(run(["export", str(bad)], env), "cannot read the recording", ".rrd")


# --- unwritable output ---------------------------------------------------------------------


@pytest.mark.parametrize(
    "args",
    [
        ["fetch", "the fork is on the table", "--scenario", "fork"],
        ["experiment", "--text", "the fork is on the table", "--in-process"],
        ["export", "RECORDING"],
    ],
)
def test_an_unwritable_output_names_it_and_the_flag(env, tmp_path, args):
    blocker = tmp_path / "a-file"
    blocker.write_text("")  # a folder cannot be made under a file, even by root
    rec = tmp_path / "x.rrd"
    rec.write_bytes(b"")
    args = [str(rec) if a == "RECORDING" else a for a in args]
    out = blocker / "out" / ("x.jsonl" if args[0] == "export" else "")
    one_line_error(run([*args, "--out", str(out)], env), "cannot write to", "--out")


def test_the_experiment_module_refuses_an_unwritable_output(env, tmp_path):
    blocker = tmp_path / "a-file"
    blocker.write_text("")
    args = ["--text", "the fork", "--in-process", "--out", str(blocker / "o")]
    done = run(args, env, module="services.experiment")
    one_line_error(done, "cannot write to", "--out")


# --- unknown scenario or mode --------------------------------------------------------------


@pytest.mark.parametrize(
    "args",
    [
        ["fetch", "the fork is on the table", "--scenario", "spoon"],
        ["experiment", "--text", "the fork", "--scenario", "spoon"],
        ["mesh", "up", "--scenario", "spoon", "--port", "PORT"],
    ],
)
def test_an_unknown_scenario_lists_the_valid_ones(env, args):
    args = [str(free_port()) if a == "PORT" else a for a in args]
    one_line_error(run(args, env), "unknown scenario 'spoon'", SCENARIOS, "--scenario")


def test_an_unknown_mode_names_the_valid_ones(env):
    done = run(["fetch", "the fork", "--scenario", "fork", "--mode", "fast"], env)
    one_line_error(done, "unknown mode 'fast'", "paper or verified", "--mode")


def test_an_unknown_subcommand_is_one_line(env):
    one_line_error(run(["fly"], env), "invalid choice: 'fly'", "--help")


# --- make help -----------------------------------------------------------------------------


def test_make_help_lists_every_target():
    done = subprocess.run(
        ["make", "-s", "-C", str(REPO), "help"], capture_output=True, text=True, timeout=60
    )
    assert done.returncode == 0, done.stderr
    listed = {ln.split(":", 1)[0] for ln in done.stdout.splitlines() if not ln.startswith(" ")}
    phony = next(
        ln for ln in (REPO / "Makefile").read_text().splitlines() if ln.startswith(".PHONY:")
    )
    assert set(phony.split(":", 1)[1].split()) == listed
