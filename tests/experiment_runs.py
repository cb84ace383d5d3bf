"""Corpus runs of ``python -m services.experiment`` for the system tests, and their records.

A sample of the paper's corpus written to a file of its own, the runner started on it as a
user starts it (a real process: it starts its own mesh unless told ``--in-process``), and
the records it wrote, by id, minus what differs between buses and runs
(:mod:`services.experiment.parity`).
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

from services.experiment.parity import comparable
from tests.busutil import REPO

CORPUS = REPO / "scenarios" / "corpus" / "fetch_corpus.jsonl"


def corpus_sample(tmp_path: Path, every: int) -> tuple[Path, int]:
    """Every ``every``-th description of the corpus as a corpus file; (path, descriptions)."""
    lines = CORPUS.read_text().splitlines()[::every]
    path = tmp_path / "sample.jsonl"
    path.write_text("\n".join(lines) + "\n")
    return path, len(lines)


def run_experiment(corpus: Path, out: Path, *extra: str, timeout_s: float = 600) -> str:
    """Both modes of ``corpus`` into ``out``; what the runner printed. It must exit 0."""
    cmd = [sys.executable, "-m", "services.experiment", "--corpus", str(corpus)]
    cmd += ["--mode", "both", "--out", str(out), "--no-progress", *extra]
    done = subprocess.run(cmd, cwd=REPO, capture_output=True, text=True, timeout=timeout_s)
    assert done.returncode == 0, f"exit status {done.returncode}\n{done.stdout}{done.stderr}"
    return done.stdout


def rows(out: Path, mode: str) -> list[dict]:
    """The records of ``mode`` in ``out``, as written."""
    return [json.loads(x) for x in (out / mode / "trials.jsonl").read_text().splitlines()]


def records(out: Path, mode: str) -> dict[str, dict]:
    """The records of ``mode`` in ``out`` by id, in the form two runs must agree on."""
    return {r["id"]: comparable(r) for r in rows(out, mode)}
