"""The lexicon's names in one home (``home_names(world)``): every name the world file gives
a room, furniture item or object, plus every synonym of the lexicon
(``shared/data/lexicon.yaml``) that reaches the home through a kind: "the settee" is the
home's couch when an item's category or one of its names is a word of the kind ``couch``,
whatever the world file calls it. The parser reads every name through it once
(``shared.phrase_reader``), so the two services read every name alike.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

from shared.lexicon import Lexicon, Name, load_lexicon
from shared.world import World


@dataclass(frozen=True, kw_only=True)
class HomeNames:
    """Every name that reaches a room, furniture item or object of one home, as word tuples.

    ``rooms`` maps to room ids; ``furniture`` to a name the world file gives the items it
    means (their category or one of their names, which grounding matches); ``objects`` to
    the object's name. ``missing_rooms`` are the names of the kinds of room the lexicon
    knows and this home lacks ("kitchen"), longest first."""

    rooms: Mapping[Name, str]
    furniture: Mapping[Name, str]
    objects: Mapping[Name, str]
    missing_rooms: tuple[str, ...]


def _key(name: str) -> Name:
    return tuple(name.lower().split())


def _furniture(world: World, lex: Lexicon) -> dict[Name, str]:
    """World names first (each its own canonical name), then the lexicon's synonyms of the
    kinds the home's items belong to: a synonym maps to the name all items of its kind
    share, the kind's own name when they all have it."""
    out: dict[Name, str] = {}
    items: dict[str, list[tuple[str, ...]]] = {}  # kind -> the names of each item of it
    for f in world.furniture:
        names = tuple(n.lower() for n in (*f.names, f.category))
        for n in names:
            out.setdefault(_key(n), n)
        kinds = {lex.furniture_kind(n) or (n if n == f.category.lower() else "") for n in names}
        for kind in kinds - {""}:
            items.setdefault(kind, []).append(names)
    for kind, of_kind in items.items():
        shared = [n for n in of_kind[0] if all(n in names for names in of_kind)]
        if not shared:
            continue  # items of one kind with no name in common: no synonym reaches them
        canon = kind if kind in shared else shared[0]
        for word in lex.furniture.get(kind, ()):
            out.setdefault(_key(word), canon)
    return out


def _rooms(world: World, lex: Lexicon) -> tuple[dict[Name, str], tuple[str, ...]]:
    out: dict[Name, str] = {}
    of_kind: dict[str, list[str]] = {}
    for room in world.rooms:
        for n in room.names:
            out.setdefault(_key(n), room.id)
        for kind in {lex.room_kind(n) for n in (*room.names, room.id.replace("_", " "))} - {""}:
            of_kind.setdefault(kind, []).append(room.id)
    missing: list[str] = []
    for kind, names in lex.rooms.items():
        rooms = of_kind.get(kind, [])
        if len(rooms) > 1:  # several rooms of one kind: the one the kind's own name names
            rooms = [r for r in rooms if out.get(_key(kind)) == r]
        if len(rooms) == 1:
            for n in names:
                out.setdefault(_key(n), rooms[0])
        elif not of_kind.get(kind):
            missing += [n for n in names if _key(n) not in out]
    return out, tuple(sorted(missing, key=lambda n: (-len(n), n)))


def _objects(world: World, lex: Lexicon) -> dict[Name, str]:
    """Every object's names, then the lexicon's words of its kind ("tissues" for a tissue
    box) that no other object of the home is called by."""
    out: dict[Name, str] = {}
    for s in world.scenarios:
        for n in (*s.target.names, s.target.object):
            out[_key(n)] = s.target.object
    for d in world.distractors:
        out.setdefault(_key(d.object), d.object)
    for name, canon in list(out.items()):
        for word in lex.objects.get(lex.object_kind(" ".join(name)), ()):
            out.setdefault(_key(word), canon)
    return out


_HOMES: dict[tuple[int, int], tuple[World, Lexicon, HomeNames]] = {}


def home_names(world: World, lexicon: Lexicon | None = None) -> HomeNames:
    """The lexicon's names in ``world`` (cached per world and lexicon)."""
    lex = lexicon or load_lexicon()
    got = _HOMES.get((id(world), id(lex)))
    if got is not None and got[0] is world and got[1] is lex:
        return got[2]
    rooms, missing = _rooms(world, lex)
    names = HomeNames(
        rooms=rooms,
        furniture=_furniture(world, lex),
        objects=_objects(world, lex),
        missing_rooms=missing,
    )
    if len(_HOMES) > 16:
        _HOMES.clear()
    _HOMES[(id(world), id(lex))] = (world, lex, names)
    return names
