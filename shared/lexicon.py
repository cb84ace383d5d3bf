"""The one lexicon of the language services (``shared/data/lexicon.yaml``) and its names in
one home.

``load_lexicon()`` reads the data file once (cached) and refuses a broken one with
:class:`~shared.errors.LexiconError` naming the file, the entry and what is wrong.
``shared.home_names.home_names(world)`` applies it to one home; ``words(text)`` is how
its phrases are matched in text.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

import yaml

from shared.errors import LexiconError

FORMAT = "fetch-lexicon/1"
DEFAULT_LEXICON = Path(__file__).resolve().parent / "data" / "lexicon.yaml"
Name = tuple[str, ...]
_WORD = re.compile(r"\d+(?:st|nd|rd|th)\b|[a-z]+(?:-[a-z]+)?")


def words(text: str) -> list[str]:
    """The words of ``text`` as the lexicon's phrases are matched: lower case letters and
    hyphens ("left-hand"), an apostrophe splitting ("you're": you, re), and ordinals in
    figures ("3rd")."""
    return _WORD.findall(text.lower().replace("\u2019", "'"))


def contains(ws: list[str], phrase: Name | list[str]) -> int:
    """Index of the first occurrence of ``phrase`` in ``ws``, or -1."""
    n, target = len(phrase), tuple(phrase)
    return next((i for i in range(len(ws) - n + 1) if tuple(ws[i : i + n]) == target), -1)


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
    objects: Mapping[str, tuple[str, ...]]  # small object kind -> names
    rooms: Mapping[str, tuple[str, ...]]  # room kind -> names
    generic_furniture: tuple[str, ...]
    generic_objects: tuple[str, ...]
    continuers: Mapping[str, frozenset[str] | None]  # None: continues after any word
    shorthands: Mapping[str, str]
    clipped: Mapping[str, str]
    split_contractions: Mapping[str, tuple[str, ...]]
    contraction_splits: Mapping[str, str]
    confusions: tuple[Confusion, ...]
    split_before: Mapping[str, tuple[tuple[str, str], frozenset[str]]]
    directions: Mapping[str, str]  # word -> direction
    ordinal_places: Mapping[str, int]
    distance_units: Mapping[str, float]
    numbers: Mapping[str, float]
    vague_counts: Mapping[str, float]
    body_heights: Mapping[str, float]  # "waist" (high): metres above the floor
    # phrases read whole (longest first): relation -> direction, frame cues, region phrases,
    # distance cues (words, metres, until); the region reference of a phrase's words
    furniture_relations: tuple[tuple[Name, str], ...] = ()
    frame_cues: tuple[tuple[Name, str], ...] = ()
    region_phrases: tuple[tuple[Name, str], ...] = ()
    distances: tuple[tuple[Name, float, str], ...] = ()
    region_references: tuple[tuple[str, frozenset[str]], ...] = ()
    undirected_regions: Mapping[str, str] | None = None  # word -> the direction it stands for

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

    def object_kind(self, name: str) -> str:
        """The kind a small object's name belongs to ("tissues": tissue box), or ""."""
        return _kind_of(name.lower(), self.objects)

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


def _phrase_table(r: _Reader, key: str) -> tuple[tuple[Name, str], ...]:
    """``key: {value: [phrases]}`` as (words, value) pairs, longest phrase first."""
    pairs = [
        (tuple(words(p)), str(v))
        for v, ps in r.section(key, dict).items()
        for p in r.strings(f"{key}: {v}", ps)
    ]
    return tuple(sorted(pairs, key=lambda x: -len(x[0])))


def _distances(r: _Reader) -> tuple[tuple[Name, float, str], ...]:
    out = []
    for k, e in enumerate(r.section("distances", list)):
        entry = f"distances: entry {k + 1}"
        metres = e.get("metres") if isinstance(e, dict) else None
        if isinstance(metres, bool) or not isinstance(metres, int | float):
            raise r.fail(entry, "needs 'words' and a number 'metres'")
        until = str(e.get("until", ""))
        out += [(tuple(words(w)), float(metres), until) for w in r.strings(entry, e.get("words"))]
    return tuple(sorted(out, key=lambda x: -len(x[0])))


def _region_references(
    r: _Reader, fams: Mapping[str, frozenset[str]]
) -> tuple[tuple[str, frozenset[str]], ...]:
    out = []
    for k, e in enumerate(r.section("region_references", list)):
        entry = f"region_references: entry {k + 1}"
        if not isinstance(e, dict) or not isinstance(e.get("reference"), str):
            raise r.fail(entry, "needs 'reference' and 'words'")
        out.append((e["reference"], frozenset(_resolve(r, fams, entry, e.get("words")))))
    return tuple(out)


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
        objects=_kinds(r, "objects"),
        rooms=_kinds(r, "rooms"),
        generic_furniture=tuple(r.strings("generic_furniture", data.get("generic_furniture"))),
        generic_objects=tuple(r.strings("generic_objects", data.get("generic_objects"))),
        continuers=continuers,
        shorthands={str(k): str(v) for k, v in r.section("shorthands", dict).items()},
        clipped={str(k): str(v) for k, v in r.section("clipped", dict).items()},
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
        body_heights=r.numbers("body_heights", float),
        furniture_relations=_phrase_table(r, "furniture_relations"),
        frame_cues=_phrase_table(r, "frame_cues"),
        region_phrases=_phrase_table(r, "region_phrases"),
        distances=_distances(r),
        region_references=_region_references(r, fams),
        undirected_regions={
            w: str(d)
            for k, d in r.section("undirected_regions", dict).items()
            for w in _resolve(r, fams, f"undirected_regions: {k}", [str(k)])
        },
    )
