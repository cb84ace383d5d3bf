"""``pip install .`` of a clean copy of the project into a fresh virtual environment gives a
working ``fetch-robot`` command that finds its data files (world files, corpora, lexicon,
furniture kinds, the graph file) in the installed package, runs a fetch in one process and
through a mesh it starts itself, and keeps its run folder out of site-packages.

No network: the dependencies are those of the running environment (made visible to the new
one by a ``.pth`` line), the package is built with ``--no-deps --no-build-isolation``.
"""

from __future__ import annotations

import json
import os
import shutil
import site
import subprocess
import sys
from pathlib import Path

import pytest

from tests.busutil import REPO, free_port

MUG = "um, the mug, it's uh on the night stand in the bedroom"
NOT_SHIPPED = (".git", ".venv", ".run", "results", "build", "*.egg-info", "__pycache__")
NOT_SHIPPED += (".pytest_cache", ".ruff_cache", ".hypothesis", "*.rrd")


def sh(args: list, cwd: Path, env: dict[str, str], timeout: float = 300):
    return subprocess.run(
        [str(a) for a in args], cwd=cwd, env=env, capture_output=True, text=True, timeout=timeout
    )


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("install")
    src = tmp / "src"
    shutil.copytree(REPO, src, ignore=shutil.ignore_patterns(*NOT_SHIPPED))
    venv = tmp / "venv"
    made = sh([sys.executable, "-m", "venv", "--without-pip", venv], tmp, dict(os.environ))
    assert made.returncode == 0, made.stderr
    py = venv / "bin" / "python"
    purelib = sh([py, "-c", "import sysconfig; print(sysconfig.get_path('purelib'))"], tmp, {})
    target = Path(purelib.stdout.strip())
    # the dependencies (and pip, setuptools) of this environment, not its copy of the project
    (target / "_deps.pth").write_text("\n".join(site.getsitepackages()) + "\n")
    env = {
        "PATH": f"{venv / 'bin'}:{os.environ.get('PATH', '')}",
        "HOME": str(tmp / "home"),
        "LANG": "C.UTF-8",
    }
    pip = [py, "-m", "pip", "install", "--quiet", "--no-deps", "--no-build-isolation"]
    done = sh([*pip, "--ignore-installed", src], tmp, env)
    assert done.returncode == 0, done.stdout + done.stderr
    return {"tmp": tmp, "venv": venv, "site": target, "env": env, "bin": venv / "bin"}


def test_the_package_holds_the_code_and_its_data_files(installed):
    site_dir = installed["site"]
    for data in (
        "deploy/graph.yaml",
        "shared/data/lexicon.yaml",
        "shared/data/furniture_kinds.yaml",
        "scenarios/two_room_home.yaml",
        "scenarios/corpus/fetch_corpus.jsonl",
        "scenarios/homes/bungalow.yaml",
        "scenarios/homes/data/home_parts.yaml",
        "services/cli/main.py",
    ):
        assert (site_dir / data).is_file(), data
    assert not (site_dir / "tests").exists() and not (site_dir / "bench").exists()
    py = installed["venv"] / "bin" / "python"
    where = sh(
        [py, "-c", "import shared; print(shared.__file__)"], installed["tmp"], installed["env"]
    )
    assert where.stdout.strip().startswith(str(site_dir)), where.stdout + where.stderr
    scripts = (installed["bin"] / "fetch-robot").read_text()
    assert "services.cli.main" in scripts


def test_the_installed_command_runs_a_fetch_in_one_process(installed):
    out = installed["tmp"] / "inproc"
    done = sh(
        [installed["bin"] / "fetch-robot", "experiment", "--text", MUG, "--scenario", "mug"]
        + ["--mode", "verified", "--in-process", "--out", out],
        installed["tmp"],
        installed["env"],
    )
    assert done.returncode == 0, done.stdout + done.stderr
    assert "mug: succeeded (success)" in done.stdout
    assert json.loads((out / "trials.jsonl").read_text())["status"] == "succeeded"


def test_the_installed_command_starts_a_mesh_and_fetches_through_it(installed):
    exe, cwd, env = installed["bin"] / "fetch-robot", installed["tmp"], installed["env"]
    state = Path(env["HOME"]) / ".local" / "state" / "fetch-robot"
    up = sh([exe, "mesh", "up", "--port", free_port(), "--scenario", "mug"], cwd, env)
    try:
        assert up.returncode == 0, up.stdout + up.stderr
        assert (state / "mesh.json").is_file()  # the run folder: never in site-packages
        assert not (installed["site"] / ".run").exists()
        status = sh([exe, "mesh", "status"], cwd, env)
        assert status.returncode == 0 and "runs scenario mug" in status.stdout, status.stdout
        out = cwd / "mesh-fetch"
        done = sh([exe, "fetch", MUG, "--mode", "verified", "--out", out], cwd, env)
        assert done.returncode == 0, done.stdout + done.stderr
        assert "mug: succeeded (success)" in done.stdout
        recording = done.stdout.split("recording:", 1)[1].split()[0]
        assert Path(recording).is_file() and Path(recording).is_relative_to(state)
    finally:
        down = sh([exe, "mesh", "down"], cwd, env)
        assert down.returncode == 0, down.stdout + down.stderr
