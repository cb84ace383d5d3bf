"""Where the project's files are, in a source checkout and in an installed package.

The data files the code reads at run time (world files and corpora under ``scenarios/``,
``shared/data/*.yaml``, ``deploy/graph.yaml``) ship inside the package, so every lookup
relative to a module's own file works the same in both. What differs is where a mesh
started in the background keeps its pid file, logs and recordings (the *run folder*):

- ``$FETCH_RUN_DIR`` when set;
- else ``.run/`` of the checkout (``make up``, as always);
- else, installed, ``$XDG_STATE_HOME/fetch-robot`` (``~/.local/state/fetch-robot``): never
  inside ``site-packages``.
"""

from __future__ import annotations

import os
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent  # the checkout, or site-packages when installed
ENV_RUN_DIR = "FETCH_RUN_DIR"


def is_checkout() -> bool:
    """True when running from a source checkout (its ``pyproject.toml`` is beside us)."""
    return (ROOT / "pyproject.toml").is_file()


def run_dir() -> Path:
    """The run folder of a background mesh (see the module docstring)."""
    env = os.environ.get(ENV_RUN_DIR)
    if env:
        return Path(env).expanduser().resolve()
    if is_checkout():
        return ROOT / ".run"
    state = os.environ.get("XDG_STATE_HOME") or str(Path.home() / ".local" / "state")
    return Path(state) / "fetch-robot"
