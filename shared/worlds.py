"""The homes a mesh knows: its default world file plus every world file of a folder.

A world's id is its file's stem (``scenarios/two_room_home.yaml`` -> ``two_room_home``); a
trial start names the id of its home, and every node looks it up here. Files are loaded on
first use and kept; a broken file is refused with its :class:`~shared.errors.WorldFileError`
when a trial asks for it, and an id no file has raises :class:`~shared.errors.UnknownWorld`.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

from shared.errors import UnknownWorld, WorldFileError
from shared.world import DEFAULT_WORLD, World, load_world


def world_id(path: str | Path) -> str:
    return Path(path).stem


class Worlds:
    """``homes``: a folder of world files, or several joined with ``os.pathsep`` (``a:b``)."""

    def __init__(self, default: str | Path = DEFAULT_WORLD, homes: str | Path | None = None):
        self.paths: dict[str, Path] = {}
        for folder in str(homes or "").split(os.pathsep):
            if folder:
                for p in sorted(Path(folder).glob("*.yaml")):
                    self.paths.setdefault(world_id(p), p)
        self.default = world_id(default)
        self.paths[self.default] = Path(default)
        self._loaded: dict[str, World] = {}

    @classmethod
    def of(cls, *worlds: World, default: str | None = None) -> Worlds:
        """A registry of worlds already loaded (tests, one-process runs)."""
        reg = cls.__new__(cls)
        reg.paths = {}
        reg._loaded = {w.name: w for w in worlds}
        reg.default = default or worlds[0].name
        return reg

    def ids(self) -> list[str]:
        return sorted(set(self.paths) | set(self._loaded))

    def get(self, wid: str = "") -> World:
        wid = wid or self.default
        world = self._loaded.get(wid)
        if world is None:
            path = self.paths.get(wid)
            if path is None:
                raise UnknownWorld(wid, self.ids()[:20])
            world = self._loaded[wid] = load_world(path)
        return world

    def load_default(self) -> World:
        """The default world now (a command line refuses to start on a broken one)."""
        return self.get(self.default)


def add_world_arguments(parser) -> None:
    """``--world FILE`` (the default home) and ``--homes DIR`` (more homes, by file stem)."""
    parser.add_argument("--world", default=str(DEFAULT_WORLD), help="the default home's world file")
    parser.add_argument(
        "--homes",
        default="",
        help="folders of more world files a trial may name by stem (joined with ':')",
    )


def worlds_or_exit(args, prog: str) -> Worlds:
    """The registry of a command line's ``--world``/``--homes``; exit 2 with the loader's
    message (never a traceback) when the default world is broken."""
    worlds = Worlds(args.world, args.homes or None)
    try:
        worlds.load_default()
    except WorldFileError as exc:
        print(f"{prog}: error: {exc}", file=sys.stderr)
        raise SystemExit(2) from None
    return worlds
