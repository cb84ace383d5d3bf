"""A chunk's words read once, by the one lexicon, into its typed phrase
(:class:`shared.schema.Phrase`).

``PhraseReader(world).read("behind the settee", "FURRP")`` is, in a home whose couch the
world file names [couch, sofa], ``Phrase(head_kind="furniture", head="couch",
relation="back", ...)``. The parser reads every chunk it emits with it (the chunk's
``phrase``); the reasoner reads those fields and calls it only for words it has no typed
phrase of (a gold chunk, or words it rewrote). Every word family and phrase table is the
lexicon's (``shared/data/lexicon.yaml``); the home's names are ``shared.home_names``.
"""

from __future__ import annotations

from collections.abc import Iterable

from shared.home_names import home_names
from shared.lexicon import Lexicon, Name, contains, load_lexicon, words
from shared.phrase_moves import distance, turn_around
from shared.schema import Phrase
from shared.world import World

NameTable = tuple[tuple[Name, str], ...]
PARTS = ("head", "foot", "far_end", "near_end")  # relations naming a part of the item
SIDES = ("left", "right")
PROJECTIVE = ("left", "right", "front", "back")
# what a chunk of each type is about
HEAD_KINDS = {
    "ORMTP": "room",
    "FURTP": "furniture",
    "FURRP": "furniture",
    "OBTP": "object",
    "OBRP": "object",
}
CACHE_SIZE = 4096  # phrases kept per home (a phrase is read once however often it is asked)


def _longest_first(table: dict[Name, str]) -> NameTable:
    return tuple(sorted(table.items(), key=lambda x: -len(x[0])))


def find_spans(ws: list[str], table: NameTable) -> list[tuple[int, int, str]]:
    """(start, end, canonical name) of every name of ``table`` in ``ws``, longest match."""
    found, i = [], 0
    while i < len(ws):
        for name, canon in table:
            if tuple(ws[i : i + len(name)]) == name:
                found.append((i, i + len(name), canon))
                i += len(name) - 1
                break
        i += 1
    return found


class PhraseReader:
    """The lexicon's readings of words in one home (its names, families and phrase tables)."""

    def __init__(self, world: World, lexicon: Lexicon | None = None) -> None:
        self.lex = lex = lexicon or load_lexicon()
        names = home_names(world, lex)
        self.room_names = _longest_first(dict(names.rooms))
        self.furniture_names = _longest_first(dict(names.furniture))
        self.object_names = _longest_first(dict(names.objects))
        self.missing_rooms = names.missing_rooms
        fam = lex.family
        taken = {n[0] for n in names.furniture if len(n) == 1} | lex.directions.keys()
        taken |= fam("ordinals") | fam("sides") | lex.numbers.keys()
        self.room_words = {
            w: room for w, room in _room_words(names.rooms.items()).items() if w not in taken
        }
        self.turn_verbs, self.move_verbs = fam("turn_verbs"), fam("travel_verbs")
        self.sides, self.doors = fam("sides"), fam("doors")
        self._read: dict[tuple[str, str], Phrase] = {}  # (words, chunk type) -> its phrase

    # --- names ---------------------------------------------------------------------------

    def rooms_in(self, text: str) -> list[str]:
        return [c for _, _, c in find_spans(words(text), self.room_names)]

    def furniture_in(self, text: str) -> list[str]:
        return [c for _, _, c in find_spans(words(text), self.furniture_names)]

    def objects_in(self, text: str) -> list[str]:
        return [c for _, _, c in find_spans(words(text), self.object_names)]

    def missing_room(self, text: str) -> str:
        """A kind of room the words name that this home does not have ("the kitchen"), or ""."""
        ws = words(text)
        return next((n for n in self.missing_rooms if contains(ws, n.split()) >= 0), "")

    # --- whole phrases -------------------------------------------------------------------

    def relation(self, ws: list[str]) -> tuple[str, Name] | None:
        """(family, matched words) of the earliest, longest furniture relation; a named part
        of the item wins over a plain "next to" ("next to the head of the bed": head)."""
        best = None
        for phrase, family in self.lex.furniture_relations:
            i = contains(ws, phrase)
            if i >= 0 and (best is None or (family not in PARTS, i) < best[0]):
                best = ((family not in PARTS, i), family, phrase)
        return (best[1], best[2]) if best else None

    def stated_frame(self, text: str) -> str:
        """The frame the words state for furniture relations ("" if none, or if both)."""
        ws = words(text)
        for phrase, _ in self.lex.region_phrases:  # "across from the door" is a place
            i = contains(ws, phrase)
            while i >= 0:
                ws = ws[:i] + ["|"] + ws[i + len(phrase) :]
                i = contains(ws, phrase)
        found = {frame for phrase, frame in self.lex.frame_cues if contains(ws, phrase) >= 0}
        return found.pop() if len(found) == 1 else ""

    def _directions(self, ws: list[str]) -> list[str]:
        out: list[str] = []
        for w in ws:
            d = self.lex.directions.get(w)
            if d and d not in out:
                out.append(d)
        return out

    def _region(self, ws: list[str], directions: list[str]) -> tuple[str, list[str], bool]:
        """(reference, directions, whole region phrase) of a room region: "halfway to the end
        wall" is the middle, not the wall; "right of the middle" the side alone."""
        reference = next(
            (ref for ref, cue in self.lex.region_references if not cue or cue & set(ws)), "ROBOT"
        )
        whole = next((d for p, d in self.lex.region_phrases if contains(ws, p) >= 0), "")
        found = directions
        if reference in ("ROOM", "WALL"):
            undirected = self.lex.undirected_regions or {}
            found = [whole] if whole else directions
            found = found or [d for w in ws if (d := undirected.get(w))][:1]
        if "halfway" in ws and reference == "WALL":
            reference = "ROOM"
            found = ["middle"] + [x for x in found if x in SIDES]
        sides = [x for x in found if x in PROJECTIVE]
        if "middle" in found and sides and contains(ws, ("of", "the")) >= 0:
            found = sides  # "left of the middle", "to the right of center"
        return reference, found, bool(whole)

    def _doors_passed(self, ws: list[str]) -> bool:
        """Whether every door the words name is passed, not counted from ("past all the
        doors", "you'll pass two doorways"; not "past the first door": the one after it)."""
        fam = self.lex.family
        passing = fam("passing") | fam("passing_verbs")
        doors = [i for i, w in enumerate(ws) if w in self.doors]
        if not doors:
            return False
        for i in doors:
            before = ws[max(0, i - 3) : i]
            if not set(before) & passing or set(ws[max(0, i - 2) : i]) & fam("ordinals"):
                return False
        return True

    def _ordinal(self, ws: list[str], furniture: dict[int, str]) -> tuple[int | None, str]:
        """(place, what it counts): a door ("past the first door": the one after it), "one",
        or an item; the first ordinal counting a door wins."""
        passing, item = self.lex.family("passing_a_door"), (None, "")
        for i, w in enumerate(ws):
            place = self.lex.ordinal_places.get(w, 0)
            if place == 0:
                continue
            nxt = ws[i + 1 : i + 3]
            if set(nxt) & self.doors:
                passed = any(p in passing for p in ws[max(0, i - 3) : i])
                return (place + 1 if passed and place > 0 else place), "door"
            if item[0] is None:
                at = [furniture[j] for j in (i + 1, i + 2) if j in furniture]
                counted = "one" if "one" in nxt else at[0] if at else ""
                item = (place, counted) if counted else item
        return item

    # --- the typed phrase ----------------------------------------------------------------

    def read(self, text: str, chunk_type: str = "") -> Phrase:
        """The typed phrase of ``text`` (a chunk's words) in this home; ``chunk_type`` says
        what the chunk is about (a room for ORMTP, furniture for FURTP and FURRP, ...)."""
        got = self._read.get((text, chunk_type))
        if got is None:
            if len(self._read) > CACHE_SIZE:
                self._read.clear()
            got = self._read[(text, chunk_type)] = self._typed(text, chunk_type)
        return got

    def _typed(self, text: str, chunk_type: str) -> Phrase:
        ws = words(text)
        rooms = find_spans(ws, self.room_names)
        furniture = find_spans(ws, self.furniture_names)
        objects = find_spans(ws, self.object_names)
        inside = {j for s, e, _ in (*rooms, *furniture, *objects) for j in range(s, e)}
        if not rooms:  # "the guest bed", "the spare room's nightstand": the item's room
            rooms = [
                (s - 1, s, self.room_words[ws[s - 1]])
                for s, _, _ in furniture[:1]
                if s and ws[s - 1] in self.room_words
            ]
        named = {
            "room": [c for *_, c in rooms],
            "furniture": [c for *_, c in furniture],
            "object": [c for *_, c in objects],
        }
        kind = HEAD_KINDS.get(chunk_type, "")
        if not named.get(kind):
            kind = next((k for k in ("furniture", "room", "object") if named[k]), "")
        rel = self.relation(ws)
        own = set(rel[1]) if rel else set()
        negations = self.lex.family("negation_stems")
        directions = self._directions(ws)
        reference, region, whole = self._region(ws, directions)
        ordinal, counted = self._ordinal(ws, {s: c for s, _, c in furniture})
        metres, until, is_counted = distance(self.lex, text, ws)
        modifiers = self.lex.family("modifiers")
        return Phrase(
            head_kind=kind,
            head=named[kind][0] if kind else "",
            rooms=named["room"],
            furniture=named["furniture"],
            objects=named["object"],
            modifiers=[w for j, w in enumerate(ws) if w in modifiers and j not in inside],
            directions=directions,
            side=self._side(ws),
            region=region,
            reference=reference,
            relation=rel[0] if rel else "",
            ordinal=ordinal,
            counted=counted,
            distance_m=metres,
            counted_distance=is_counted,
            until=until,
            frame=self.stated_frame(text),
            negated=bool(set(ws) & negations),
            relation_negated=any(w in negations and w not in own for w in ws),
            room_place=whole,
            height_m=self._height(ws),
            room_wall=_room_wall(ws, rooms, self.lex.family("room_side_words")),
            **self._roles(ws, directions, ordinal - 1 if counted == "door" and ordinal else 0),
        )

    def _to_end(self, ws: list[str]) -> bool:
        """A walk to the far end before any door the phrase names ("all the way down, the
        last door"), or a door at the end ("the door on the right at the end")."""
        if any(contains(ws, t) >= 0 for t in self.lex.phrase_family("at_the_end")):
            return True
        door = next((i for i, w in enumerate(ws) if w in self.doors), len(ws))
        walks = (contains(ws, t) for t in self.lex.phrase_family("to_the_end"))
        return any(0 <= i < door for i in walks)

    def _height(self, ws: list[str]) -> float | None:
        """Metres of a height the body gives ("about waist high", "knee height"), or None."""
        heights, after = self.lex.body_heights, self.lex.family("height_words")
        for w, nxt in zip(ws, ws[1:], strict=False):
            if w in heights and nxt in after:
                return heights[w]
        return None

    def _side(self, ws: list[str]) -> str:
        """The side a phrase gives a door: the left/right word nearest a door word ("take a
        right through the door", "until there's a door on your right"), else its first."""
        sides = [(i, w) for i, w in enumerate(ws) if w in self.sides]
        doors = [i for i, w in enumerate(ws) if w in self.doors]
        if not sides or not doors:
            return sides[0][1] if sides else ""
        return min(sides, key=lambda s: min(abs(s[0] - d) for d in doors))[1]

    def _bare_side(self, ws: list[str], sided: bool) -> bool:
        """A side said alone: "on your left", "to the right-hand side of you", also after a
        lead ("off to your left", "just to your right")."""
        fam = self.lex.family
        while len(ws) > 1 and ws[0] in fam("side_leads"):
            ws = ws[1:]
        return len(ws) <= 4 and sided and not set(ws) - fam("bare_side_words")

    def _roles(self, ws: list[str], directions: list[str], door_place: int) -> dict[str, bool]:
        """The roles of the words in a route or a description (the ``Phrase`` flags)."""
        fam, wset = self.lex.family, set(ws)
        first = ws[0] if ws else ""
        sided = bool(self.sides & wset)
        counts_one = "one" in wset and bool(wset & fam("ordinals"))
        moving = self.move_verbs | fam("entering_only")
        keep = "keep" in wset and "your" in wset and sided and "going" not in wset
        # "you'll see the bed"; "the sofa's": a copula's subject
        seen = bool(wset & fam("introducing_verbs")) or (
            bool(ws) and ws[-1] in fam("subject_verbs")
        )
        after_room = set(ws[ws.index("room") :]) if "room" in wset else set()
        motion = any(w in self.turn_verbs | self.move_verbs for w in ws[:3])
        around = turn_around(self.lex, ws)
        pairs = list(zip(ws, ws[1:], strict=False))
        # "round" as a preposition ("go round the table"), not a shape ("the round one")
        going_round = (
            motion
            and not around
            and any(w in fam("going_round") and n in fam("determiners") for w, n in pairs)
        )
        return {
            "motion": motion,
            "turn": directions[:1] in (["left"], ["right"])
            and (first in self.turn_verbs or "turn" in wset),
            "toward": bool(wset & fam("toward_words")),
            "entering": bool(wset & fam("into_words")) and all(w in moving for w in ws),
            "way_in": bool(wset & self.doors or counts_one)
            and (sided or door_place > 0 or bool(wset & fam("door_picks"))),
            "door": bool(wset & self.doors),
            "door_count": bool(wset & (self.doors | fam("door_counts"))),
            "counts_one": counts_one,
            "passing": going_round
            or bool(wset & (fam("passing") | fam("passing_verbs") | fam("leaving_words"))),
            "doors_passed": self._doors_passed(ws),
            "through": bool(wset & fam("through_words")),
            "into": bool(wset & fam("going_into")),
            "path": bool(wset & fam("path_prepositions")),
            "forward": bool(wset & fam("forward_words")),
            "behind": bool(wset & fam("behind_words")),
            "turn_around": around,
            "to_end": self._to_end(ws),
            "ends_move": first in fam("until_words"),
            "keeping": bool(wset & fam("keeping_words")) or keep,
            "bare_side": self._bare_side(ws, sided),
            "introduces": bool(ws) and (first == "there" or seen),
            "names_room": bool(fam("room_holding") & after_room),
            "named_part": _names_part(ws, fam("named_sides")),
            "of_part": any(w in fam("place_parts") and n == "of" for w, n in pairs),
            "from_item": first == "from",
            "seat": first in fam("seat_prepositions"),
            "slight": any(tuple(ws[: len(s)]) == s for s in self.lex.phrase_family("slight")),
        }


def _room_words(rooms: Iterable[tuple[Name, str]]) -> dict[str, str]:
    """The first word of a room's name of several words ("guest" of "guest room", "spare"
    of "spare bedroom") that no other room's name shares and that is no room's name by
    itself: before an item's name it tells the item's room ("the guest bed"). The reader
    drops words that mean something else there (directions, ordinals, an item's name)."""
    rooms = list(rooms)
    whole = {n[0] for n, _ in rooms if len(n) == 1}
    seen: dict[str, set[str]] = {}
    for name, room in rooms:
        for w in name[:-1]:
            seen.setdefault(w, set()).add(room)
    return {
        n[0]: room
        for n, room in rooms
        if len(n) > 1 and n[0] not in whole and seen.get(n[0]) == {room}
    }


def _room_wall(ws: list[str], rooms: list, side_words: frozenset[str]) -> bool:
    """A room named for the side or wall facing it: "the kitchen side of the bed", "near
    the lounge wall", "the wall between the bedroom and the hall"."""
    if any(e < len(ws) and ws[e] in side_words for _, e, _ in rooms):
        return True
    return len(rooms) >= 2 and "between" in ws


def _names_part(ws: list[str], named: frozenset[str]) -> bool:
    """ "at the back of the couch", "along the front of the dresser": a named side of the
    item, its own whatever the viewpoint (not "in back of", "in front of": projective)."""
    for i in range(len(ws) - 2):
        if ws[i] == "the" and ws[i + 1] in named and ws[i + 2] == "of":
            return i == 0 or ws[i - 1] != "in"
    return False
