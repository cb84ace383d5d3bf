"""The user's commands through a real mesh: ``make up`` / ``status`` / ``fetch`` / ``put`` /
``down`` (the ``fetch-robot`` command underneath), the real ``zenoh`` CLI reading the live
messages with the project's msgpack decoder, and ``fetch-robot export`` of a recording."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml

from shared.bus import open_client
from shared.codec import decode_any, to_dict
from shared.world import DEFAULT_WORLD
from tests.busutil import REPO, Collector, free_port, wait_for

MUG = "um, the mug, it's uh on the night stand in the bedroom"
ZENOH = Path(sys.executable).parent / "zenoh"


def make(*args: str, env: dict[str, str], timeout: float = 180) -> subprocess.CompletedProcess:
    return subprocess.run(
        ["make", "-s", "-C", str(REPO), *args],
        env=env,
        capture_output=True,
        text=True,
        timeout=timeout,
    )


def cli(*args: str, env: dict[str, str]) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "services.cli", *args],
        cwd=REPO,
        env=env,
        capture_output=True,
        text=True,
        timeout=180,
    )


@pytest.fixture(scope="module")
def mesh(tmp_path_factory):
    """``make up`` on a free port, in a home without the 'statue' scenario (a copy of the
    paper's home under its own name), plain text running 'mug'."""
    tmp = tmp_path_factory.mktemp("cli-mesh")
    data = yaml.safe_load(DEFAULT_WORLD.read_text())
    data["scenarios"] = [s for s in data["scenarios"] if s["id"] != "statue"]
    world = tmp / DEFAULT_WORLD.name
    world.write_text(yaml.safe_dump(data))
    env = {**os.environ, "FETCH_RUN_DIR": str(tmp / "run")}
    env.pop("FETCH_ROUTER", None)
    port = free_port()
    up = make("up", f"PORT={port}", f"WORLD={world}", "SCENARIO=mug", env=env)
    try:
        assert up.returncode == 0, up.stdout + up.stderr
        yield {"env": env, "port": port, "tmp": tmp}
    finally:
        down = make("down", env=env)
        assert down.returncode == 0, down.stdout + down.stderr


def test_make_status_names_the_router_home_and_scenario(mesh):
    done = make("status", env=mesh["env"])  # no PORT: the running mesh's own router
    assert done.returncode == 0, done.stdout + done.stderr
    assert f"tcp/127.0.0.1:{mesh['port']}" in done.stdout
    assert "a plain-text instruction runs scenario mug" in done.stdout
    for service in ("parser", "reasoner", "planner", "simulator", "perception", "recorder"):
        assert f"{service:12s} alive" in done.stdout


def test_make_fetch_reports_the_outcome_and_export_reads_its_recording(mesh):
    out = mesh["tmp"] / "fetch-out"
    done = make(
        "fetch", f"TEXT={MUG}", "SCENARIO=mug", "MODE=verified", f"OUT={out}", env=mesh["env"]
    )
    assert done.returncode == 0, done.stdout + done.stderr
    assert "mug: succeeded (success) - mug in view on nightstand" in done.stdout
    assert "chose nightstand_" in done.stdout and " in bedroom" in done.stdout
    assert "path " in done.stdout and " m, spin" in done.stdout
    rec_line = next(ln for ln in done.stdout.splitlines() if "recording:" in ln)
    recording = Path(rec_line.split("recording:", 1)[1].strip())
    assert recording.suffix == ".rrd" and recording.is_file(), done.stdout
    record = json.loads((out / "trials.jsonl").read_text().splitlines()[-1])
    assert record["status"] == "succeeded" and record["recording"] == str(recording)

    jsonl = mesh["tmp"] / "export" / "trial.jsonl"
    exported = cli("export", str(recording), "--out", str(jsonl), env=mesh["env"])
    assert exported.returncode == 0, exported.stderr
    lines = [json.loads(line) for line in jsonl.read_text().splitlines()]
    by_key: dict[str, list[dict]] = {}
    for line in lines:
        by_key.setdefault(line["key"], []).append(line["message"])
    assert by_key["fetch/robot1/trial/start"][0]["scenario"] == "mug"
    odom = by_key["fetch/robot1/odom"]
    assert len(odom) > 10 and all(m["schema"] == "fetch.Odometry/1" for m in odom)
    snapshot = by_key["fetch/robot1/trial/snapshot"][0]
    assert snapshot["status"] == "succeeded" and snapshot["png"].endswith(" bytes>")
    assert [line["seq"] for line in lines] == sorted(line["seq"] for line in lines)
    assert f"{len(lines)} messages" in exported.stdout

    # and replay publishes its samples again, into its own namespace (docs/replay.md)
    behaviour = by_key["fetch/robot1/behaviour"]
    session = open_client(router=f"tcp/127.0.0.1:{mesh['port']}")
    try:
        seen = Collector(session, "replay/fetch/robot1/behaviour")
        args = ["replay", str(recording), "--speed", "0", "--only-stream", "behaviour"]
        replayed = cli(*args, env=mesh["env"])
        assert replayed.returncode == 0, replayed.stderr
        assert wait_for(lambda: len(seen.samples) == len(behaviour), timeout=10)
        assert [to_dict(decode_any(p)) for _, p in seen.samples] == behaviour
        seen.close()
    finally:
        session.close()


def test_make_fetch_exits_non_zero_when_the_fetch_fails(mesh):
    out = mesh["tmp"] / "fetch-fail"
    text = "the mug is in the kitchen on the counter"  # this home has no kitchen
    done = make("fetch", f"TEXT={text}", "SCENARIO=mug", f"OUT={out}", env=mesh["env"])
    assert done.returncode != 0
    assert "mug: ungrounded (failure)" in done.stdout, done.stdout + done.stderr
    assert "Traceback" not in done.stderr


def test_a_scenario_the_mesh_lacks_is_refused_before_or_by_the_parser(mesh):
    # checked against the running mesh's home: no trial is sent
    done = make("fetch", f"TEXT={MUG}", "SCENARIO=statue", env=mesh["env"])
    assert done.returncode != 0
    assert "unknown scenario 'statue'" in done.stderr
    assert "choose one of fork, glasses_case, laptop, monitor, mug" in done.stderr
    # a client that does not know the mesh's home sends it; the parser's refusal ends the
    # fetch at once with the parser's reason (not a timeout), and a failing exit
    env = {**mesh["env"], "FETCH_RUN_DIR": str(mesh["tmp"] / "elsewhere")}
    router = f"tcp/127.0.0.1:{mesh['port']}"
    out = mesh["tmp"] / "refused"
    done = cli("fetch", MUG, "--scenario", "statue", "--router", router, "--out", str(out), env=env)
    assert done.returncode == 1, done.stdout + done.stderr
    assert "statue: aborted (failure) - the parser refused the instruction" in done.stdout
    assert "unknown scenario 'statue'" in done.stdout


def test_plain_text_put_runs_the_mesh_scenario_and_the_zenoh_cli_decodes_it(mesh):
    router = f"tcp/127.0.0.1:{mesh['port']}"
    log = mesh["tmp"] / "subscribe.log"
    with open(log, "w") as sink:
        sub = subprocess.Popen(
            [str(ZENOH), "--mode", "client", "--cfg", f'connect/endpoints:["{router}"]']
            + ["--cfg", "scouting/multicast/enabled:false", "subscribe", "-k", "fetch/**"]
            + ["-k", "cliprobe/ready", "--decoder", "msgpack", "--line", "{key} {value}"],
            stdout=sink,
            stderr=subprocess.STDOUT,
        )
    try:

        def ready() -> bool:  # the subscriber is declared once it prints a probe
            subprocess.run(
                [str(ZENOH), "--mode", "client", "--cfg", f'connect/endpoints:["{router}"]']
                + ["--cfg", "scouting/multicast/enabled:false", "put", "-k", "cliprobe/ready"]
                + ["-v", "probe"],
                capture_output=True,
                timeout=30,
            )
            return "cliprobe/ready" in log.read_text()

        assert wait_for(ready, timeout=60, step=0.5), log.read_text()
        text = "the mug is on the nightstand in the bedroom"
        put = make("put", f"TEXT={text}", f"PORT={mesh['port']}", env=mesh["env"])
        assert put.returncode == 0, put.stderr
        assert wait_for(lambda: "trial/snapshot" in log.read_text(), timeout=90, step=0.2)
        time.sleep(0.3)
    finally:
        sub.terminate()
        sub.wait(10)
    lines = [ln.split(" ", 1) for ln in log.read_text().splitlines() if ln.startswith("fetch/")]
    messages = [(key, json.loads(value)) for key, value in lines]
    assert messages, log.read_text()
    assert "Traceback" not in log.read_text()
    assert not [m for _, m in messages if "undecodable" in m]
    kinds = {key.split("/", 2)[2]: m for key, m in messages}
    assert kinds["instruction"]["text"] == text  # plain text, read as the parser reads it
    assert kinds["trial/start"]["scenario"] == "mug"  # the scenario `make up` set
    assert kinds["odom"]["schema"] == "fetch.Odometry/1" and "x_m" in kinds["odom"]
    assert kinds["trial/snapshot"]["status"] == "succeeded"
