"""What the translator reads a description against: one home's names and the lexicon's
word families, through the shared phrase reader (``shared.phrase_reader``).

The translator reads each chunk's typed phrase (``Chunk.phrase``, filled once by the
parser). ``Home.phrase(chunk)`` is that phrase, or, for a chunk that has none (a gold chunk,
a chunk tree written by hand, or words the reasoner rewrote: "behind it" read "behind the
couch"), the reader's reading of its words: the one place the reasoner reads words of a
chunk itself.
"""

from __future__ import annotations

import itertools

from shared.lexicon import Lexicon
from shared.phrase_reader import PhraseReader
from shared.schema import Chunk, Phrase
from shared.world import Furniture, Room, World

SIZES = ("small", "large", "long", "narrow")  # the lexicon's size_* families


def reading(c: Chunk) -> str:
    """The words of a chunk as the parser read them (spelling corrected, fillers dropped)
    when it sent them, else the chunk's text."""
    return c.norm or c.text


class Home:
    """A world read through the lexicon: its names and the word families."""

    def __init__(self, world: World, lexicon: Lexicon | None = None) -> None:
        self.world = world
        self.reader = PhraseReader(world, lexicon)
        self.lex: Lexicon = self.reader.lex
        r = world.robot
        self.start: Room | None = world.room_at(r.start_x_m, r.start_y_m)

    def phrase(self, c: Chunk) -> Phrase:
        """The chunk's typed phrase; a chunk without one is read from its words (the
        fallback: gold chunks, hand-written trees, words the reasoner rewrote)."""
        return c.phrase if c.phrase is not None else self.reader.read(reading(c), c.type)

    def rooms_in(self, text: str) -> list[str]:
        return self.reader.rooms_in(text)

    def furniture_in(self, text: str) -> list[str]:
        return self.reader.furniture_in(text)

    def objects_in(self, text: str) -> list[str]:
        return self.reader.objects_in(text)

    def items_named(self, furniture_name: str) -> list[Furniture]:
        """The home's items answering to a furniture name (one of their names or their kind)."""
        return [
            f
            for f in self.world.furniture
            if furniture_name in {n.lower() for n in (*f.names, f.category)}
        ]

    def holds_things(self, furniture_name: str) -> bool:
        """Whether an item of this home answering to the name has a top (a chair has none)."""
        return any(f.has_top for f in self.items_named(furniture_name.lower()))

    def sides_facing(self, furniture_name: str) -> bool:
        """Whether the items answering to the name have their sides called as seen facing
        their front (a bed's left side as seen from its foot; the kind's ``sides``)."""
        items = self.items_named(furniture_name.lower())
        return bool(items) and all(f.sides == "facing" for f in items)

    def rooms_holding(self, furniture_name: str) -> set[str]:
        return {f.room for f in self.items_named(furniture_name)}

    def rooms_answering(self, furniture_name: str) -> set[str]:
        """The rooms holding an item of the name, or of the name said with other words of
        the same size ("little table": the kitchen's table the world file calls the small
        table, as well as the hall's it calls little; the lexicon's ``size_*`` families)."""
        out = self.rooms_holding(furniture_name)
        *said, head = furniture_name.split() or [""]
        if not said:
            return out
        sizes = [self.lex.family(f"size_{size}") for size in SIZES]
        alike = [next((list(f) for f in sizes if w in f), None) for w in said]
        if any(a is None for a in alike):
            return out
        for words in itertools.product(*alike):
            out |= self.rooms_holding(" ".join((*words, head)))
        return out

    def tells_apart(self, c: Chunk, text: str) -> bool:
        """The chunk comes right after "with" ("the table with the fruit bowl on it", "the
        one with the chair in front of it"): what it names tells another item apart."""
        before = text[: c.start].lower().split()[-1:] if text else []
        return bool(before) and before[0].strip(",.;") in self.lex.family("telling_apart")
