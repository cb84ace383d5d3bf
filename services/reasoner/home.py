"""What the translator reads a description against: one home's names, through the shared
lexicon (``shared.lexicon.home_names``), the phrase dictionary and the lexicon's word
families.

``Home.furniture_in("the fork is behind the settee")`` is ``["couch"]`` in a home whose
couch the world file names [couch, sofa]: a synonym reaches an item through its kind.
"""

from __future__ import annotations

from services.reasoner.dictionary import Dictionary, words
from shared.lexicon import Lexicon, Name, home_names
from shared.world import Room, World

NameTable = tuple[tuple[Name, str], ...]


def _longest_first(table: dict[Name, str]) -> NameTable:
    return tuple(sorted(table.items(), key=lambda x: -len(x[0])))


def find(text: str, table: NameTable) -> list[str]:
    """The canonical names of every name of ``table`` in ``text``, in order (longest match)."""
    ws = words(text)
    found, i = [], 0
    while i < len(ws):
        for name, canon in table:
            if tuple(ws[i : i + len(name)]) == name:
                found.append(canon)
                i += len(name) - 1
                break
        i += 1
    return found


class Home:
    """A world read through the lexicon: its names, the dictionary and the word families."""

    def __init__(self, world: World, dictionary: Dictionary) -> None:
        self.world = world
        self.d = dictionary
        self.lex: Lexicon = dictionary.lexicon
        names = home_names(world, self.lex)
        self.room_names = _longest_first(dict(names.rooms))
        self.furniture_names = _longest_first(dict(names.furniture))
        self.object_names = _longest_first(dict(names.objects))
        self.missing_rooms = names.missing_rooms
        r = world.robot
        self.start: Room | None = world.room_at(r.start_x_m, r.start_y_m)

    def family(self, name: str) -> frozenset[str]:
        return self.lex.family(name)

    def rooms_in(self, text: str) -> list[str]:
        return find(text, self.room_names)

    def furniture_in(self, text: str) -> list[str]:
        return find(text, self.furniture_names)

    def objects_in(self, text: str) -> list[str]:
        return find(text, self.object_names)

    def rooms_holding(self, furniture_name: str) -> set[str]:
        return {
            f.room
            for f in self.world.furniture
            if furniture_name in {n.lower() for n in (*f.names, f.category)}
        }
