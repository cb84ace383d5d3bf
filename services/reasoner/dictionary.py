"""Loads the phrase dictionary (``phrases.yaml``) and matches phrases in chunk text."""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

import yaml

DEFAULT_PHRASES = Path(__file__).with_name("phrases.yaml")
ORDINALS = {"first": 0, "1st": 0, "second": 1, "2nd": 1, "third": 2, "3rd": 2, "next": 0}
# counted distances; vague counts ("a couple of steps", "a few feet") are in the phrase table
NUMBERS = {
    "a": 1.0,
    "an": 1.0,
    "one": 1.0,
    "two": 2.0,
    "three": 3.0,
    "four": 4.0,
    "five": 5.0,
    "six": 6.0,
    "seven": 7.0,
    "eight": 8.0,
    "nine": 9.0,
    "ten": 10.0,
    "half": 0.5,
}
PARTS = ("head", "foot", "far_end", "near_end")  # relations naming a part of the item
VAGUE_COUNTS = {"few": 2.5, "couple": 2.0, "several": 3.0}  # of metres or yards only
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


@dataclass(frozen=True)
class Dictionary:
    furniture_relations: list[tuple[tuple[str, ...], str]]  # longest first
    directions: dict[str, str]  # word -> direction
    region_references: list[tuple[str, frozenset[str]]]
    turn_verbs: frozenset[str]
    move_verbs: frozenset[str]
    distances: list[tuple[tuple[str, ...], float, str]]  # (words, metres, until)
    # a region phrase that names no direction: word -> the direction it stands for
    undirected_regions: dict[str, str] = field(default_factory=dict)
    distance_units: dict[str, float] = field(default_factory=dict)  # unit -> metres
    negations: frozenset[str] = frozenset()
    toward_words: frozenset[str] = frozenset()
    frame_cues: list[tuple[tuple[str, ...], str]] = field(default_factory=list)  # longest first
    region_phrases: list[tuple[tuple[str, ...], str]] = field(default_factory=list)
    other_rooms: tuple[str, ...] = ()  # kinds of room a home may lack ("kitchen"), longest first

    @classmethod
    def load(cls, path: Path = DEFAULT_PHRASES) -> Dictionary:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
        if not isinstance(data, dict) or data.get("format") != "fetch-phrases/1":
            raise ValueError(f"{path}: not a fetch-phrases/1 file")
        rel = [(tuple(words(p)), d) for d, ps in data["furniture_relations"].items() for p in ps]
        rel.sort(key=lambda x: -len(x[0]))
        dirs = {w: d for d, ws in data["directions"].items() for w in ws}
        regions = [(r["reference"], frozenset(r["words"])) for r in data["region_references"]]
        dist = [
            (tuple(words(w)), float(e["metres"]), str(e.get("until", "")))
            for e in data["distances"]
            for w in e["words"]
        ]
        dist.sort(key=lambda x: -len(x[0]))
        return cls(
            rel,
            dirs,
            regions,
            frozenset(data["turn_verbs"]),
            frozenset(data["move_verbs"]),
            dist,
            dict(data.get("undirected_regions") or {}),
            {str(k): float(v) for k, v in (data.get("distance_units") or {}).items()},
            frozenset(data.get("negations") or ()),
            frozenset(w for p in data.get("toward_words") or () for w in words(p)),
            sorted(
                (
                    (tuple(words(p)), frame)
                    for frame, ps in (data.get("frame_cues") or {}).items()
                    for p in ps
                ),
                key=lambda x: -len(x[0]),
            ),
            sorted(
                (
                    (tuple(words(p)), d)
                    for d, ps in (data.get("region_phrases") or {}).items()
                    for p in ps
                ),
                key=lambda x: -len(x[0]),
            ),
            tuple(sorted(data.get("other_rooms") or (), key=lambda r: -len(r))),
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
        for i, w in enumerate(ws):
            n = ORDINALS.get(w)
            if n is not None and "door" in ws[i + 1 : i + 3]:
                passed = any(
                    p in ws[max(0, i - 3) : i]
                    for p in ("past", "pass", "passing", "after", "beyond")
                )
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
            n = NUMBERS.get(count)
            if count in ("a", "an") and self.distance_units[unit] < 1.0:
                continue  # "a step", "a foot": a short move of the phrase table, not counted
            if n is None and count in VAGUE_COUNTS and self.distance_units[unit] >= 0.9:
                n = VAGUE_COUNTS[count]  # "a few meters"; "a few steps" is in the table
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
