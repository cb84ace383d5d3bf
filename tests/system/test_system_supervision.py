"""A mesh that heals itself: real processes killed with SIGKILL during a corpus run against
a supervised mesh (``make up``'s supervisor), a router restarted under running services, a
service started before its router. Bounded versions of ``make chaos``; no wall-clock
figure is asserted (how fast they came back is printed by ``make chaos``)."""

from __future__ import annotations

import json
import re
import subprocess
import sys
import time
from pathlib import Path

import pytest

from services.mesh.supervise import BACKOFF_MAX_S, restart_delay
from shared.bus import open_client
from tests.busutil import REPO, alive_services, free_port, start_process, stop_process, wait_for


def chaos(tmp_path: Path, *args: str) -> tuple[str, dict[str, str]]:
    cmd = [sys.executable, "-m", "services.experiment.chaos", "--port", str(free_port())]
    cmd += ["--out", str(tmp_path / "chaos"), "--back-within-s", "60", *args]
    done = subprocess.run(cmd, cwd=REPO, capture_output=True, text=True, timeout=900)
    out = done.stdout + done.stderr
    line = next((x for x in out.splitlines() if x.startswith("chaos: ")), "")
    assert line, out
    figures = dict(re.findall(r"(restarts|aborted|retried|lost|succeeded) ([^\s;]+)", line))
    assert done.returncode == 0, out
    return out, figures


@pytest.mark.timeout(900)
def test_every_service_killed_in_turn_comes_back_and_every_trial_is_recorded_once(tmp_path):
    out, figures = chaos(tmp_path, "--trials", "12")
    assert figures["lost"] == "0" and figures["succeeded"] == "12/12", out
    assert figures["restarts"] == "6", out  # each of the six services once
    for name in ("parser", "reasoner", "planner", "simulator", "perception", "recorder"):
        assert re.search(rf"killed {name} \(pid \d+\) after record \d+: back in", out), out
    # a trial in flight when its service died was aborted, then run again and recorded once
    assert int(figures["retried"]) >= 1 and figures["aborted"] == figures["retried"], out
    recs = [
        json.loads(x) for x in (tmp_path / "chaos/verified/trials.jsonl").read_text().splitlines()
    ]
    assert len({r["id"] for r in recs}) == len(recs) == 12
    assert all(r["status"] == "succeeded" for r in recs)
    assert sum(r["retried"] for r in recs) == int(figures["retried"])


@pytest.mark.timeout(600)
def test_a_router_restart_during_a_run_every_service_reconnects_and_the_run_completes(tmp_path):
    out, figures = chaos(tmp_path, "--trials", "4", "--kill", "router")
    assert "killed router" in out and "back in" in out, out
    assert figures["lost"] == "0" and figures["succeeded"] == "4/4", out
    assert figures["restarts"] == "1", out


@pytest.mark.timeout(120)
def test_a_service_started_before_its_router_waits_for_it(tmp_path):
    endpoint = f"tcp/127.0.0.1:{free_port()}"
    log = tmp_path / "parser.log"
    parser = start_process(["-m", "services.parser", "--router", endpoint], log)
    router = None
    try:
        assert wait_for(lambda: "is not up yet" in log.read_text(), 30.0), log.read_text()
        time.sleep(1.0)
        assert parser.poll() is None, log.read_text()  # still waiting, no traceback
        assert "Traceback" not in log.read_text()
        router = start_process(["-m", "services.router", "--listen", endpoint], tmp_path / "r.log")
        session = None

        def up() -> bool:
            nonlocal session
            try:
                session = session or open_client(router=endpoint)
            except Exception:  # noqa: BLE001 - the router is binding
                return False
            return "parser" in alive_services(session)

        assert wait_for(up, 30.0, step=0.2), log.read_text()
        assert "is up after" in log.read_text()
        session.close()
    finally:
        assert stop_process(parser) == 0, log.read_text()
        if router is not None:
            stop_process(router)


def test_a_crash_loop_backs_off():
    delays = [restart_delay(n) for n in range(1, 12)]
    assert delays[0] == 0.0  # the first death: at once
    assert all(b >= a for a, b in zip(delays, delays[1:], strict=False))
    assert 0 < delays[1] < delays[3] and delays[-1] == BACKOFF_MAX_S


@pytest.mark.timeout(120)
def test_a_service_that_runs_without_its_liveliness_token_is_killed_and_restarted(
    tmp_path, monkeypatch
):
    import services.mesh.supervise as supervise
    from services.mesh.processes import Launcher, ProcessSpec

    monkeypatch.setattr(supervise, "LIVELINESS_GRACE_S", 1.0)
    monkeypatch.setattr(supervise, "STANDBY_AFTER_S", 600.0)  # cold starts only, here
    launcher = Launcher(f"tcp/127.0.0.1:{free_port()}", run_dir=tmp_path)
    hung = (sys.executable, "-c", "import time; time.sleep(600)")  # alive, never serving
    launcher.services = [ProcessSpec(name="parser", command=hung)]
    launcher.start()
    sup = supervise.Supervisor(launcher)
    sup.start()
    try:
        first = launcher.procs["parser"].pid
        assert wait_for(lambda: sup.restarts()["parser"] >= 1, 60.0, step=0.1)
        assert launcher.procs["parser"].pid != first
        assert sup.watched["parser"].exits[0] == -9  # killed by the supervisor
    finally:
        sup.stop()
        launcher.stop()
