"""Finishing the recordings a killed recorder left open (no footer), when it starts again.

A recorder killed mid-trial leaves ``.rrd`` files whose data is all there up to about the
last 0.2 s but that have no footer, and perhaps a last message cut short. ``rerun rrd
verify`` refuses such a file. On start the recorder runs rerun's own ``rerun rrd migrate``
(the CLI bundled in rerun-sdk) on each of them: it reads every whole message, drops a cut
one, and writes the file again with its footer (recording and blueprint kept). Migrate
keeps the original as ``<name>.backup.rrd``; once the new file is complete it is removed.

Only a file no recorder is writing may be finished: migrate writes a new file in its place,
and a live file sink would go on writing into the old one, lost. So a recorder holds an
exclusive lock on the folder itself (``flock`` of ``out_dir``, :func:`claim`) for its life and
finishes files only when it got it; the kernel frees the lock of a process that died, so the
recorder that replaces it gets it. A standby recorder claims and finishes only once it takes
over, not while the recorder it stands in for is still writing.
"""

from __future__ import annotations

import fcntl
import logging
import os
import subprocess
from pathlib import Path

import rerun_cli
from rerun import bindings

log = logging.getLogger("fetch.recorder")

MIGRATE_TIMEOUT_S = 120.0

_held: list[int] = []  # the folders this process holds locked (released when it exits)


def rerun_cli_path() -> str:
    """The ``rerun`` binary shipped in the rerun-sdk wheel (the one the venv's CLI runs)."""
    return os.environ.get("RERUN_CLI_PATH") or str(Path(rerun_cli.__file__).parent / "rerun")


def has_footer(path: Path) -> bool:
    try:
        return bool(bindings.check_for_rrd_footer(str(path)))
    except Exception:  # noqa: BLE001 - unreadable: not ours to finish
        return True


def unfinished(out_dir: Path) -> list[Path]:
    """The recordings of ``out_dir`` without a footer (migrate's backups aside)."""
    if not out_dir.is_dir():
        return []
    return sorted(
        p
        for p in out_dir.glob("*.rrd")
        if not p.name.endswith(".backup.rrd") and p.stat().st_size > 0 and not has_footer(p)
    )


def finalise(path: Path) -> bool:
    """Rewrite ``path`` with its footer; False (the file left as it was) when that fails."""
    backup = path.with_name(path.name[: -len(".rrd")] + ".backup.rrd")
    if backup.exists():
        log.warning("not finishing %s: %s exists", path, backup)
        return False
    try:
        done = subprocess.run(
            [rerun_cli_path(), "rrd", "migrate", str(path)],
            capture_output=True,
            text=True,
            timeout=MIGRATE_TIMEOUT_S,
            stdin=subprocess.DEVNULL,
        )
    except (OSError, subprocess.TimeoutExpired) as exc:
        log.warning("could not finish %s: %s", path, exc)
        return False
    if done.returncode != 0 or not has_footer(path):
        log.warning("could not finish %s: %s", path, (done.stderr or done.stdout).strip()[-300:])
        if backup.exists() and not path.exists():
            os.replace(backup, path)
        return False
    backup.unlink(missing_ok=True)
    log.info("finished %s (its recorder had stopped without closing it)", path)
    return True


def claim(out_dir: Path) -> bool:
    """Take ``out_dir``'s recorder lock for the rest of this process's life; False when
    another live recorder holds it (its open files must be left alone)."""
    out_dir.mkdir(parents=True, exist_ok=True)
    fd = os.open(out_dir, os.O_RDONLY | os.O_DIRECTORY)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        os.close(fd)
        return False
    _held.append(fd)
    return True


def finalise_unfinished(out_dir: Path) -> list[Path]:
    """Claim ``out_dir`` and finish every unfinished recording in it; the ones finished.
    Nothing is touched when another recorder holds the directory."""
    if not claim(out_dir):
        log.info(
            "another recorder is writing in %s: the files without a footer there are its own,"
            " left as they are",
            out_dir,
        )
        return []
    return [p for p in unfinished(out_dir) if finalise(p)]
