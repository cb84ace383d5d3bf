"""Loads the phrase dictionary (``phrases.yaml``) and matches phrases in chunk text.

The dictionary maps phrases to RDT parts; the words it reads (directions, verbs, distance
units, counts, ordinals, negations) are the shared lexicon's (``shared/data/lexicon.yaml``),
so the parser and the reasoner read them alike."""

from __future__ import annotations

import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path

import yaml

from shared.lexicon import Lexicon, load_lexicon

DEFAULT_PHRASES = Path(__file__).with_name("phrases.yaml")
PARTS = ("head", "foot", "far_end", "near_end")  # relations naming a part of the item
_COUNT_TOKEN = re.compile(r"\d+(?:\.\d+)?|[a-z]+")
_WORD = re.compile(r"[a-z]+(?:-[a-z]+)?")


def words(text: str) -> list[str]:
    return _WORD.findall(text.lower().replace("\u2019", "'"))


def contains(ws: list[str], phrase: tuple[str, ...] | list[str]) -> int:
    """Index of the first occurrence of ``phrase`` in ``ws``, or -1."""
    n = len(phrase)
    for i in range(len(ws) - n + 1):
        if tuple(ws[i : i + n]) == tuple(phrase):
            return i
    return -1


def _expand(lex: Lexicon, ws: list[str]) -> list[str]:
    """Words of a phrase-file list, an "@family" standing for the lexicon's family."""
    out: list[str] = []
    for w in ws:
        out += sorted(lex.family(w[1:])) if w.startswith("@") else [w]
    return out


def _by_length(pairs: Iterable[tuple[tuple[str, ...], str]]) -> list[tuple[tuple[str, ...], str]]:
    return sorted(pairs, key=lambda x: -len(x[0]))


@dataclass(frozen=True, kw_only=True)
class Dictionary:
    """The phrase dictionary (``phrases.yaml``: phrases -> RDT parts) and the word families
    of the shared lexicon it reads (directions, verbs of moving and turning, distances)."""

    lexicon: Lexicon
    furniture_relations: list[tuple[tuple[str, ...], str]]  # longest first
    directions: Mapping[str, str]  # word -> direction
    region_references: list[tuple[str, frozenset[str]]]
    turn_verbs: frozenset[str]
    move_verbs: frozenset[str]
    distances: list[tuple[tuple[str, ...], float, str]]  # (words, metres, until)
    # a region phrase that names no direction: word -> the direction it stands for
    undirected_regions: Mapping[str, str] = field(default_factory=dict)
    distance_units: Mapping[str, float] = field(default_factory=dict)  # unit -> metres
    negations: frozenset[str] = frozenset()
    toward_words: frozenset[str] = frozenset()
    frame_cues: list[tuple[tuple[str, ...], str]] = field(default_factory=list)  # longest first
    region_phrases: list[tuple[tuple[str, ...], str]] = field(default_factory=list)

    @classmethod
    def load(cls, path: Path = DEFAULT_PHRASES, lexicon: Lexicon | None = None) -> Dictionary:
        lex = lexicon or load_lexicon()
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
        if not isinstance(data, dict) or data.get("format") != "fetch-phrases/1":
            raise ValueError(f"{path}: not a fetch-phrases/1 file")
        rel = [(tuple(words(p)), d) for d, ps in data["furniture_relations"].items() for p in ps]
        regions = [
            (r["reference"], frozenset(_expand(lex, r["words"]))) for r in data["region_references"]
        ]
        dist = [
            (tuple(words(w)), float(e["metres"]), str(e.get("until", "")))
            for e in data["distances"]
            for w in e["words"]
        ]
        dist.sort(key=lambda x: -len(x[0]))
        undirected = {
            w: str(d)
            for k, d in (data.get("undirected_regions") or {}).items()
            for w in _expand(lex, [str(k)])
        }
        cues = (data.get("frame_cues") or {}).items()
        region_phrases = (data.get("region_phrases") or {}).items()
        return cls(
            lexicon=lex,
            furniture_relations=_by_length(rel),
            directions=lex.directions,
            region_references=regions,
            turn_verbs=lex.family("turn_verbs"),
            move_verbs=lex.family("travel_verbs"),
            distances=dist,
            undirected_regions=undirected,
            distance_units=lex.distance_units,
            negations=lex.family("negation_stems"),
            toward_words=lex.family("toward_words"),
            frame_cues=_by_length((tuple(words(p)), f) for f, ps in cues for p in ps),
            region_phrases=_by_length((tuple(words(p)), d) for d, ps in region_phrases for p in ps),
        )

    def furniture_relation(self, text: str) -> tuple[str, str] | None:
        """(direction, matched phrase) of the earliest, longest relation in ``text``; a named
        part of the item wins over a plain "next to" ("next to the head of the bed": head)."""
        ws = words(text)
        best = None
        for phrase, direction in self.furniture_relations:
            i = contains(ws, phrase)
            if i < 0:
                continue
            key = (direction not in PARTS, i)
            if best is None or key < best[0]:
                best = (key, direction, " ".join(phrase))
        return (best[1], best[2]) if best else None

    def region_directions(self, text: str) -> list[str]:
        """The directions of a region phrase ("the back right corner": back, right), or the
        one its words stand for when it names none ("in the corner": any corner); a whole
        region phrase first ("across from the door": the back)."""
        ws = words(text)
        for phrase, d in self.region_phrases:
            if contains(ws, phrase) >= 0:
                return [d]
        found = self.directions_in(text)
        if found:
            return found
        return [d for w in words(text) if (d := self.undirected_regions.get(w))][:1]

    def direction(self, text: str) -> str:
        """The first direction word in ``text`` ('' when none)."""
        for w in words(text):
            if w in self.directions:
                return self.directions[w]
        return ""

    def directions_in(self, text: str) -> list[str]:
        """Every distinct direction named in ``text``, in order."""
        out: list[str] = []
        for w in words(text):
            d = self.directions.get(w)
            if d and d not in out:
                out.append(d)
        return out

    def door_ordinal(self, text: str) -> int:
        """Which door a route means, counted from the nearest: 0 for "the first door" or
        none said; "the second door" 1; "past the first door" 1 (the one after it)."""
        ws = words(text)
        doors = self.lexicon.family("doors")
        passing = self.lexicon.family("passing_a_door")
        for i, w in enumerate(ws):
            n = self.lexicon.ordinal_places.get(w, 0) - 1
            if n >= 0 and set(ws[i + 1 : i + 3]) & doors:
                passed = any(p in passing for p in ws[max(0, i - 3) : i])
                return n + (1 if passed else 0)
        return 0

    def region_reference(self, text: str) -> str:
        ws = set(words(text))
        for reference, cue in self.region_references:
            if not cue or cue & ws:
                return reference
        return "ROBOT"

    def stated_frame(self, text: str) -> str:
        """The frame a description states for its furniture relations ("" if none, or if it
        states both)."""
        ws = words(text)
        for phrase, _ in self.region_phrases:  # "across from the door" is a place, not a view
            i = contains(ws, phrase)
            while i >= 0:
                ws = ws[:i] + ["|"] + ws[i + len(phrase) :]
                i = contains(ws, phrase)
        found = {frame for phrase, frame in self.frame_cues if contains(ws, phrase) >= 0}
        return found.pop() if len(found) == 1 else ""

    def region_phrase(self, text: str) -> str:
        """The direction of a whole region phrase in ``text`` ("across from the door"), or ""."""
        ws = words(text)
        return next((d for phrase, d in self.region_phrases if contains(ws, phrase) >= 0), "")

    def toward(self, text: str) -> bool:
        """A move's words say it goes toward something ("walk over to", "head towards")."""
        return any(w in self.toward_words for w in words(text))

    def negated(self, text: str, phrase: str = "") -> bool:
        """``text`` is under a negation ("not against the wall"), unless the word belongs
        to the matched relation ``phrase`` itself ("not far from the couch")."""
        own = set(words(phrase))
        return any(w in self.negations and w not in own for w in words(text))

    def counted_distance(self, text: str) -> float:
        """Metres of a counted distance ("about three meters", "2 m", "five steps"), or -1."""
        toks = _COUNT_TOKEN.findall(text.lower())
        for i, unit in enumerate(toks):
            if unit not in self.distance_units or i == 0:
                continue
            count = toks[i - 2] if toks[i - 1] == "of" and i >= 2 else toks[i - 1]
            n = self.lexicon.numbers.get(count)
            if count in self.lexicon.family("articles") and self.distance_units[unit] < 1.0:
                continue  # "a step", "a foot": a short move of the phrase table, not counted
            vague = self.lexicon.vague_counts
            if n is None and count in vague and self.distance_units[unit] >= 0.9:
                n = vague[count]  # "a few meters"; "a few steps" is in the table
            if n is None:
                try:
                    n = float(count)
                except ValueError:
                    continue
            return n * self.distance_units[unit]
        return -1.0

    def distance(self, text: str) -> tuple[float, str]:
        """(metres, until) of a dynamic step: (-1, '') = until the next cue or an obstacle."""
        counted = self.counted_distance(text)
        if counted > 0:
            return counted, ""
        ws = words(text)
        best: tuple[int, int, float, str] | None = None  # the earliest, then longest, cue
        for phrase, metres, until in self.distances:
            i = contains(ws, phrase)
            if i >= 0 and (best is None or (i, -len(phrase)) < best[:2]):
                best = (i, -len(phrase), metres, until)
        return (best[2], best[3]) if best else (-1.0, "")
