"""Robots in flight: the same corpus sample through the real mesh (router + six service
processes) with ``--robots auto`` (several robots at once, the default) and with
``--robots 1`` gives identical trial records, since each robot runs in lock-step."""

from __future__ import annotations

import re

import pytest

from services.experiment.parity import comparable
from tests.experiment_runs import corpus_sample, rows, run_experiment


@pytest.mark.timeout(660)
def test_robots_auto_gives_the_records_of_one_robot(tmp_path):
    corpus, count = corpus_sample(tmp_path, every=19)  # 8 descriptions across the corpus
    printed = run_experiment(corpus, tmp_path / "auto", timeout_s=300)  # auto: the default
    run_experiment(corpus, tmp_path / "one", "--robots", "1", timeout_s=300)
    for mode in ("paper", "verified"):
        many, one = rows(tmp_path / "auto", mode), rows(tmp_path / "one", mode)
        assert len(many) == len(one) == count
        assert len({r["robot"] for r in many}) > 1  # robots really were in flight together
        assert {r["robot"] for r in one} == {"robot1"}
        by_id = {r["id"]: comparable(r) for r in one}
        for r in many:
            assert comparable(r) == by_id[r["id"]], r["id"]
        assert sum(r["success"] for r in many) >= count // 2  # real fetches
        run_line = (tmp_path / "auto" / mode / "report.md").read_text().rsplit("Run: ", 1)[1]
        n = int(re.match(r"\d+ trials on (\d+) robots at once \(chosen automatically", run_line)[1])
        assert n > 1 and f"{mode}: " in printed and "chosen automatically" in printed
        one_line = (tmp_path / "one" / mode / "report.md").read_text().rsplit("Run: ", 1)[1]
        assert one_line.startswith(f"{count} trials on 1 robot through the mesh")
