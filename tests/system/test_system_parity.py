"""One node, two buses: the same corpus sample through the real mesh (router + six service
processes) and on the in-memory bus gives identical trial records."""

from __future__ import annotations

import json
import subprocess
import sys

from tests.busutil import REPO
from tests.experiment_runs import corpus_sample, records, run_experiment


def test_mesh_and_memory_bus_give_identical_records(tmp_path):
    corpus, n = corpus_sample(tmp_path, every=12)
    run_experiment(corpus, tmp_path / "mesh")
    run_experiment(corpus, tmp_path / "memory", "--in-process")
    for mode in ("paper", "verified"):
        mesh, memory = records(tmp_path / "mesh", mode), records(tmp_path / "memory", mode)
        assert len(mesh) == n and mesh.keys() == memory.keys()
        for rid in mesh:
            assert mesh[rid] == memory[rid], rid
        assert sum(r["success"] for r in mesh.values()) >= n // 2  # real fetches, not no-ops


def test_identical_records_in_a_generated_home(tmp_path):
    """A home the generator drew, its template corpus: the same records on both buses."""
    done = subprocess.run(
        [sys.executable, "-m", "scenarios.corpus.generate", "--world"]
        + [str(REPO / "scenarios" / "homes" / "generated" / "home_1_3.yaml")]
        + ["--out", str(tmp_path / "all.jsonl")],
        cwd=REPO,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert done.returncode == 0, done.stderr
    rows = [json.loads(x) for x in (tmp_path / "all.jsonl").read_text().splitlines()][::15]
    for r in rows:
        r["world"] = "home_1_3"
    corpus = tmp_path / "sample.jsonl"
    corpus.write_text("\n".join(json.dumps(r) for r in rows) + "\n")
    homes = ("--homes", "scenarios/homes/generated")
    run_experiment(corpus, tmp_path / "mesh", *homes)
    run_experiment(corpus, tmp_path / "memory", "--in-process", *homes)
    for mode in ("paper", "verified"):
        mesh, memory = records(tmp_path / "mesh", mode), records(tmp_path / "memory", mode)
        assert len(mesh) == len(rows) >= 5 and mesh == memory
        assert all(r["world"] == "home_1_3" for r in mesh.values())
