"""Robots in flight: the same corpus sample through the real mesh (router + six service
processes) with ``--robots auto`` (several robots at once, the default) and with
``--robots 1`` gives identical trial records, since each robot runs in lock-step."""

from __future__ import annotations

import json
import re
import subprocess
import sys

import pytest

from tests.busutil import REPO

CORPUS = REPO / "scenarios" / "corpus" / "fetch_corpus.jsonl"
NOT_COMPARED = ("wall_duration_s", "recording", "robot")


def rows(out, mode) -> list[dict]:
    return [json.loads(x) for x in (out / mode / "trials.jsonl").read_text().splitlines()]


def comparable(r: dict) -> dict:
    return {k: v for k, v in r.items() if k not in NOT_COMPARED}


def run(corpus, out, robots: str) -> str:
    cmd = [sys.executable, "-m", "services.experiment", "--corpus", str(corpus)]
    cmd += ["--mode", "both", "--out", str(out), "--no-progress"]
    cmd += [] if robots == "default" else ["--robots", robots]
    done = subprocess.run(cmd, cwd=REPO, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stdout + done.stderr
    return done.stdout


@pytest.mark.timeout(660)
def test_robots_auto_gives_the_records_of_one_robot(tmp_path):
    lines = CORPUS.read_text().splitlines()[::19]  # 8 descriptions across the corpus
    corpus = tmp_path / "sample.jsonl"
    corpus.write_text("\n".join(lines) + "\n")
    printed = run(corpus, tmp_path / "auto", "default")  # --robots auto is the default
    run(corpus, tmp_path / "one", "1")
    for mode in ("paper", "verified"):
        many, one = rows(tmp_path / "auto", mode), rows(tmp_path / "one", mode)
        assert len(many) == len(one) == len(lines)
        assert len({r["robot"] for r in many}) > 1  # robots really were in flight together
        assert {r["robot"] for r in one} == {"robot1"}
        by_id = {r["id"]: comparable(r) for r in one}
        for r in many:
            assert comparable(r) == by_id[r["id"]], r["id"]
        assert sum(r["success"] for r in many) >= len(lines) // 2  # real fetches
        run_line = (tmp_path / "auto" / mode / "report.md").read_text().rsplit("Run: ", 1)[1]
        n = int(re.match(r"\d+ trials on (\d+) robots at once \(chosen automatically", run_line)[1])
        assert n > 1 and f"{mode}: " in printed and "chosen automatically" in printed
        one_line = (tmp_path / "one" / mode / "report.md").read_text().rsplit("Run: ", 1)[1]
        assert one_line.startswith(f"{len(lines)} trials on 1 robot through the mesh")
