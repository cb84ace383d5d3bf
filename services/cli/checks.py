"""What ``fetch-robot`` checks before it starts anything, each failure one line naming the
cause and the fix (:class:`CliError`): the router reachable, the port free, the files
readable, the output folder writable, the scenario known. No Zenoh session stays open."""

from __future__ import annotations

import errno
import json
import os
import socket
import tempfile
from dataclasses import dataclass
from pathlib import Path

from shared.bus import DEFAULT_ROUTER, ENV_ROUTER, open_client
from shared.errors import FetchError
from shared.world import DEFAULT_WORLD
from shared.worlds import Worlds

SCENARIOS = Path(DEFAULT_WORLD).parent  # the installed (or checked-out) scenarios/ folder
DEFAULT_HOMES = os.pathsep.join(str(SCENARIOS / d) for d in ("homes", "homes/generated"))
DEFAULT_CORPUS = SCENARIOS / "corpus" / "fetch_corpus.jsonl"
START_MESH = "start the mesh with 'make up' (or 'fetch-robot mesh up')"


class CliError(FetchError):
    """A mistake a user can make, as one line: what is wrong and how to fix it."""


@dataclass(frozen=True, kw_only=True)
class MeshInfo:
    """What a background mesh was started with (its pid file), or the defaults."""

    router: str
    world: str
    homes: str
    scenario: str
    up: bool


def mesh_info(pid_file: Path) -> MeshInfo:
    try:
        info = json.loads(pid_file.read_text())
        return MeshInfo(
            router=str(info["router"]),
            world=str(info.get("world") or DEFAULT_WORLD),
            homes=str(info.get("homes") or ""),
            scenario=str(info.get("scenario") or ""),
            up=True,
        )
    except (OSError, ValueError, KeyError, TypeError):
        router = os.environ.get(ENV_ROUTER) or DEFAULT_ROUTER
        return MeshInfo(router=router, world=str(DEFAULT_WORLD), homes="", scenario="", up=False)


def zenoh_reason(exc: BaseException) -> str:
    """A Zenoh error's text without the Rust source location it ends with."""
    text = str(exc).strip()
    return text.split("  at /", 1)[0].split(" at /root/", 1)[0].rstrip(". ") or type(exc).__name__


def reach_router(router: str) -> None:
    """Open and close a client session, or explain that no router answers at ``router``."""
    try:
        session = open_client(router=router)
    except Exception as exc:  # zenoh raises ZError (and ValueError for a bad endpoint)
        raise CliError(
            f"cannot reach the Zenoh router at {router} ({zenoh_reason(exc)}): {START_MESH}, "
            "or name a running one with --router (make ... PORT=/ROUTER=)"
        ) from None
    session.close()


def port_free(port: int, host: str = "127.0.0.1") -> None:
    """Refuse a port that something already listens on (a router would not bind it)."""
    if not 0 < port < 65536:
        raise CliError(f"port {port} is not a TCP port: choose one from 1 to 65535 (--port/PORT=)")
    with socket.socket() as s:
        s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)  # TIME_WAIT is no listener
        try:
            s.bind((host, port))
        except OSError as exc:
            if exc.errno == errno.EADDRINUSE:
                raise CliError(
                    f"port {port} on {host} is in use (another mesh or program listens there):"
                    f" stop it ('make down') or choose another port with --port (make up PORT=)"
                ) from None
            raise CliError(
                f"cannot listen on {host}:{port} ({exc.strerror}): choose another port with"
                " --port (make up PORT=)"
            ) from None


def readable_file(path: str | Path, what: str, flag: str) -> Path:
    p = Path(path).expanduser()
    if not p.is_file():
        why = "is a folder" if p.is_dir() else "does not exist"
        raise CliError(f"{what} {p} {why}: give the path of an existing file with {flag}")
    try:
        with open(p, "rb"):
            pass
    except OSError as exc:
        raise CliError(f"cannot read {what} {p} ({exc.strerror}): check its permissions") from None
    return p.resolve()


def homes_folders(homes: str, flag: str = "--homes") -> str:
    """``homes`` (folders joined with ':') with every folder made absolute, or a CliError."""
    out = []
    for folder in str(homes or "").split(os.pathsep):
        if not folder:
            continue
        p = Path(folder).expanduser()
        if not p.is_dir():
            raise CliError(
                f"homes folder {p} does not exist: give existing folders of world files with"
                f" {flag} (joined with ':')"
            )
        out.append(str(p.resolve()))
    return os.pathsep.join(out)


def writable_folder(path: str | Path, flag: str = "--out") -> Path:
    """``path`` made absolute once a file could be written in it (or, when it does not exist
    yet, in the nearest folder above it that does); creates nothing. A CliError otherwise."""
    p = Path(path).expanduser().absolute()
    probe = p
    while not probe.exists() and probe != probe.parent:
        probe = probe.parent
    try:
        if not probe.is_dir():
            raise NotADirectoryError(errno.ENOTDIR, "Not a directory", str(probe))
        with tempfile.NamedTemporaryFile(dir=probe, prefix=".write-check-"):
            pass
    except OSError as exc:
        reason = exc.strerror or type(exc).__name__
        raise CliError(
            f"cannot write to {p} ({reason}): choose a folder you can write to with {flag}"
        ) from None
    return p


def writable_file(path: str | Path, flag: str = "--out") -> Path:
    p = Path(path).expanduser()
    if p.is_dir():
        raise CliError(f"{p} is a folder: give a file name with {flag}")
    writable_folder(p.parent, flag)
    return p.absolute()


def load_worlds(world: str | Path, homes: str) -> Worlds:
    """The registry of a home file and homes folders; a broken or missing file is a
    CliError naming it."""
    readable_file(world, "world file", "--world (make ... WORLD=)")
    worlds = Worlds(Path(world).expanduser().resolve(), homes_folders(homes) or None)
    try:
        worlds.load_default()
    except FetchError as exc:
        raise CliError(f"{exc}: fix the file or choose another with --world") from None
    return worlds


def known_scenario(worlds: Worlds, scenario: str) -> str:
    """``scenario`` when the default home has it, else a CliError listing the valid ones."""
    world = worlds.load_default()
    ids = [s.id for s in world.scenarios]
    if scenario not in ids:
        raise CliError(
            f"unknown scenario {scenario!r} in the home {worlds.default}: choose one of"
            f" {', '.join(ids)} (--scenario, make ... SCENARIO=)"
        )
    return scenario
