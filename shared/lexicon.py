"""The one lexicon of the language services (``shared/data/lexicon.yaml``) and its names in
one home.

``load_lexicon()`` reads the data file once (cached) and refuses a broken one with
:class:`~shared.errors.LexiconError` naming the file, the entry and what is wrong.
``home_names(world)`` applies it to a home: every name the world file gives a room,
furniture item or object, plus every synonym of the lexicon that reaches the home through
a kind: "the settee" is the home's couch when an item's category or one of its names is a
word of the kind ``couch``, whatever the world file calls it. The parser's mentions and the
reasoner's lookups both come from it, so the two services read every name alike.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

import yaml

from shared.errors import LexiconError
from shared.world import World

FORMAT = "fetch-lexicon/1"
DEFAULT_LEXICON = Path(__file__).resolve().parent / "data" / "lexicon.yaml"
Name = tuple[str, ...]


class _Loader(yaml.SafeLoader):
    """YAML without the 1.1 booleans "on", "off", "yes", "no": they are words here."""


_Loader.yaml_implicit_resolvers = {
    k: [(tag, rx) for tag, rx in v if tag != "tag:yaml.org,2002:bool"]
    for k, v in yaml.SafeLoader.yaml_implicit_resolvers.items()
}


@dataclass(frozen=True, kw_only=True)
class Confusion:
    """A real word that is a slip for another where it cannot stand ("though the door")."""

    word: str
    meant: str
    before: frozenset[str] | None  # the words it may follow (None: any)
    after: frozenset[str] | None  # the words it may precede (None: any)


@dataclass(frozen=True, kw_only=True)
class Lexicon:
    """Every word family of the data file, lower case."""

    path: str
    words: Mapping[str, frozenset[str]]  # family -> single words
    phrases: Mapping[str, tuple[Name, ...]]  # family -> multi-word phrases, in file order
    furniture: Mapping[str, tuple[str, ...]]  # kind -> names (the kind's own name first)
    rooms: Mapping[str, tuple[str, ...]]  # room kind -> names
    generic_furniture: tuple[str, ...]
    generic_objects: tuple[str, ...]
    continuers: Mapping[str, frozenset[str] | None]  # None: continues after any word
    shorthands: Mapping[str, str]
    split_contractions: Mapping[str, tuple[str, ...]]
    contraction_splits: Mapping[str, str]
    confusions: tuple[Confusion, ...]
    split_before: Mapping[str, tuple[tuple[str, str], frozenset[str]]]
    directions: Mapping[str, str]  # word -> direction
    ordinal_places: Mapping[str, int]
    distance_units: Mapping[str, float]
    numbers: Mapping[str, float]
    vague_counts: Mapping[str, float]

    def family(self, name: str) -> frozenset[str]:
        """The words of family ``name``; a missing family is a broken file."""
        try:
            return self.words[name]
        except KeyError:
            raise LexiconError(f"{self.path}: words: no family '{name}'") from None

    def phrase_family(self, name: str) -> tuple[Name, ...]:
        try:
            return self.phrases[name]
        except KeyError:
            raise LexiconError(f"{self.path}: phrases: no family '{name}'") from None

    def furniture_kind(self, name: str) -> str:
        """The kind a furniture name belongs to ("settee": couch), or ""."""
        return _kind_of(name.lower(), self.furniture)

    def room_kind(self, name: str) -> str:
        """The kind of room a name belongs to ("lounge": living room), or ""."""
        return _kind_of(name.lower(), self.rooms)


def _kind_of(name: str, families: Mapping[str, tuple[str, ...]]) -> str:
    return next((kind for kind, names in families.items() if name in names), "")


# --- loading ---------------------------------------------------------------------------


class _Reader:
    def __init__(self, path: Path, data: dict[str, Any]) -> None:
        self.path, self.data = path, data

    def fail(self, entry: str, reason: str) -> LexiconError:
        return LexiconError(f"{self.path}: {entry}: {reason}")

    def section(self, key: str, kind: type) -> Any:
        value = self.data.get(key)
        if not isinstance(value, kind):
            raise self.fail(key, f"missing or not a {'mapping' if kind is dict else 'list'}")
        return value

    def strings(self, entry: str, value: Any) -> list[str]:
        if not isinstance(value, list) or not all(isinstance(w, str) for w in value):
            raise self.fail(entry, "must be a list of words")
        return [w.lower() for w in value]

    def numbers(self, key: str, kind: type) -> dict[str, Any]:
        out = {}
        for k, v in self.section(key, dict).items():
            if isinstance(v, bool) or not isinstance(v, int | float):
                raise self.fail(f"{key}: {k}", f"must be a number, got {v!r}")
            out[str(k).lower()] = kind(v)
        return out


def _families(r: _Reader) -> dict[str, frozenset[str]]:
    """The ``words:`` families, with "@family" references expanded (no cycles)."""
    raw = {str(k): r.strings(f"words: {k}", v) for k, v in r.section("words", dict).items()}
    done: dict[str, frozenset[str]] = {}

    def expand(name: str, trail: tuple[str, ...]) -> frozenset[str]:
        if name in done:
            return done[name]
        if name not in raw:
            raise r.fail(f"words: {trail[-1]}", f"refers to no family '@{name}'")
        if name in trail:
            raise r.fail(f"words: {name}", "refers to itself")
        out: set[str] = set()
        for w in raw[name]:
            out |= expand(w[1:], (*trail, name)) if w.startswith("@") else {w}
        done[name] = frozenset(out)
        return done[name]

    for name in raw:
        expand(name, ())
    return done


def _resolve(r: _Reader, fams: Mapping[str, frozenset[str]], entry: str, value: Any) -> set[str]:
    out: set[str] = set()
    for w in r.strings(entry, value):
        if w.startswith("@"):
            if w[1:] not in fams:
                raise r.fail(entry, f"refers to no family '{w}'")
            out |= fams[w[1:]]
        else:
            out.add(w)
    return out


def _confusions(r: _Reader, fams: Mapping[str, frozenset[str]]) -> tuple[Confusion, ...]:
    out = []
    for k, e in enumerate(r.section("confusions", list)):
        entry = f"confusions: entry {k + 1}"
        if not isinstance(e, dict) or not isinstance(e.get("word"), str) or "meant" not in e:
            raise r.fail(entry, "needs 'word' and 'meant'")
        before = e.get("before")
        after = e.get("after")
        out.append(
            Confusion(
                word=e["word"],
                meant=str(e["meant"]),
                before=frozenset(_resolve(r, fams, entry, before)) if before else None,
                after=frozenset(_resolve(r, fams, entry, after)) if after else None,
            )
        )
    return tuple(out)


def _split_before(
    r: _Reader, fams: Mapping[str, frozenset[str]]
) -> dict[str, tuple[tuple[str, str], frozenset[str]]]:
    motion = fams.get("motion_verbs", frozenset())
    ing = {v[:-1] + "ing" if v.endswith("e") else v + "ing" for v in motion}
    out = {}
    for word, e in r.section("split_before", dict).items():
        entry = f"split_before: {word}"
        parts = r.strings(entry, e.get("parts") if isinstance(e, dict) else None)
        if len(parts) != 2:
            raise r.fail(entry, "needs 'parts', two words")
        after = _resolve(r, fams, entry, e.get("after") or [])
        if e.get("ing_of_motion"):
            after |= ing
        after -= set(r.strings(entry, e.get("except") or []))
        out[str(word)] = ((parts[0], parts[1]), frozenset(after))
    return out


def _kinds(r: _Reader, key: str) -> dict[str, tuple[str, ...]]:
    out: dict[str, tuple[str, ...]] = {}
    seen: dict[str, str] = {}
    for kind, names in r.section(key, dict).items():
        words = tuple(" ".join(n.split()) for n in r.strings(f"{key}: {kind}", names))
        for n in words:
            if n in seen and seen[n] != kind:
                raise r.fail(f"{key}: {kind}", f"'{n}' is also a word of '{seen[n]}'")
            seen[n] = str(kind)
        out[str(kind).lower()] = words
    return out


@lru_cache(maxsize=8)
def load_lexicon(path: str | Path = DEFAULT_LEXICON) -> Lexicon:
    """The lexicon of ``path`` (cached); :class:`LexiconError` if the file is broken."""
    path = Path(path)
    try:
        data = yaml.load(path.read_text(encoding="utf-8"), Loader=_Loader)  # noqa: S506
    except OSError as exc:
        raise LexiconError(f"{path}: cannot be read: {exc.strerror or exc}") from None
    except yaml.YAMLError as exc:
        raise LexiconError(f"{path}: not YAML: {exc}") from None
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise LexiconError(f"{path}: not a {FORMAT} file (its 'format' must be {FORMAT})")
    r = _Reader(path, data)
    fams = _families(r)
    phrases = {
        str(k): tuple(tuple(p.split()) for p in r.strings(f"phrases: {k}", v))
        for k, v in r.section("phrases", dict).items()
    }
    continuers = {
        str(k): (frozenset(r.strings(f"continuers: {k}", v)) if v else None)
        for k, v in r.section("continuers", dict).items()
    }
    directions: dict[str, str] = {}
    for d, ws in r.section("directions", dict).items():
        for w in r.strings(f"directions: {d}", ws):
            directions[w] = str(d)
    splits = r.section("split_contractions", dict)
    ordinals = r.numbers("ordinal_places", int)
    if missing := fams.get("ordinals", frozenset()) - ordinals.keys():
        raise r.fail("ordinal_places", f"no place for {', '.join(sorted(missing))}")
    return Lexicon(
        path=str(path),
        words=fams,
        phrases=phrases,
        furniture=_kinds(r, "furniture"),
        rooms=_kinds(r, "rooms"),
        generic_furniture=tuple(r.strings("generic_furniture", data.get("generic_furniture"))),
        generic_objects=tuple(r.strings("generic_objects", data.get("generic_objects"))),
        continuers=continuers,
        shorthands={str(k): str(v) for k, v in r.section("shorthands", dict).items()},
        split_contractions={
            str(k): tuple(r.strings(f"split_contractions: {k}", v)) for k, v in splits.items()
        },
        contraction_splits={
            str(k): str(v) for k, v in r.section("contraction_splits", dict).items()
        },
        confusions=_confusions(r, fams),
        split_before=_split_before(r, fams),
        directions=directions,
        ordinal_places=ordinals,
        distance_units=r.numbers("distance_units", float),
        numbers=r.numbers("numbers", float),
        vague_counts=r.numbers("vague_counts", float),
    )


# --- the lexicon in one home -----------------------------------------------------------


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


def _objects(world: World) -> dict[Name, str]:
    out: dict[Name, str] = {}
    for s in world.scenarios:
        for n in (*s.target.names, s.target.object):
            out[_key(n)] = s.target.object
    for d in world.distractors:
        out.setdefault(_key(d.object), d.object)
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
        objects=_objects(world),
        missing_rooms=missing,
    )
    if len(_HOMES) > 16:
        _HOMES.clear()
    _HOMES[(id(world), id(lex))] = (world, lex, names)
    return names
