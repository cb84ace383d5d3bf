"""The reasoner reads a chunk's typed phrase, not its words: words only when a chunk has no
phrase (``Home.phrase``, the one fallback), and then through the same reader."""

from __future__ import annotations

from dataclasses import replace

from services.parser.chunker import chunk_text
from services.parser.vocabulary import Names
from services.reasoner.translator import Translator
from shared.schema import Chunk, Phrase
from shared.world import load_world

WORLD = load_world()
T = Translator(WORLD)


def _chunk(kind: str, text: str, start: int, phrase: Phrase | None = None, norm: str = "") -> Chunk:
    return Chunk(type=kind, text=text, start=start, end=start + len(text), norm=norm, phrase=phrase)


def _on_the_table() -> Chunk:
    return _chunk(
        "FURTP", "on the table", 0, Phrase(head_kind="furniture", head="table", furniture=["table"])
    )


def _living_room(phrase: bool) -> Chunk:
    p = Phrase(head_kind="room", head="living_room", rooms=["living_room"]) if phrase else None
    return _chunk("ORMTP", "in the living room", 40, p)


def test_a_relation_is_read_from_the_phrase_not_the_words():
    # the words say "behind"; the typed phrase says in front of the armchair: the phrase wins
    typed = Phrase(head_kind="furniture", head="armchair", furniture=["armchair"], relation="front")
    chunks = [
        _on_the_table(),
        _chunk("FURRP", "behind the couch", 13, typed),
        _living_room(True),
    ]
    t = T.translate(chunks, "on the table behind the couch in the living room")
    furniture = [n for n in t.nodes if n.reference == "FURNITURE"]
    assert [(n.direction, n.reference_object) for n in furniture] == [("front", "armchair")]
    assert t.room == "living_room"
    # without a phrase, the same chunk is read from its words: behind the couch
    untyped = [replace(c, phrase=None) for c in chunks]
    t = T.translate(untyped, "on the table behind the couch in the living room")
    furniture = [n for n in t.nodes if n.reference == "FURNITURE"]
    assert [(n.direction, n.reference_object) for n in furniture] == [("back", "couch")]


def test_words_the_parser_could_not_read_are_grounded_by_their_phrase():
    # misspelled beyond any reading, with no norm: only the typed phrase names the couch
    typed = Phrase(head_kind="furniture", head="couch", furniture=["couch"], relation="back")
    chunks = [
        _on_the_table(),
        _chunk("FURRP", "bhnd teh cooch", 13, typed),
        _living_room(True),
    ]
    t = T.translate(chunks, "on the table bhnd teh cooch in the living room")
    assert [(n.direction, n.reference_object) for n in t.nodes] == [("back", "couch")]
    assert T.translate([replace(c, phrase=None) for c in chunks]).nodes == []


def test_a_step_length_and_the_room_come_from_the_phrases():
    room = Phrase(head_kind="room", head="bedroom", rooms=["bedroom"])
    step = Phrase(directions=["front"], distance_m=2.0, motion=True, forward=True)
    chunks = [
        _chunk("ORMTP", "go into the living room", 0, room),  # the phrase says the bedroom
        _chunk("IRMRP", "walk forward a few steps", 25, step),
    ]
    t = T.translate(chunks, "go into the living room, walk forward a few steps")
    assert t.room == "bedroom" and t.instruction_kind == "dynamic"
    (move,) = t.nodes
    # the words alone would give "a few steps", 1 m
    assert (move.reference, move.direction, move.distance_m) == ("NONE", "front", 2.0)


def test_the_parsers_phrases_ground_like_the_words_they_were_read_from():
    text = "take the door on the right, the fork is on the table behind the settee"
    chunks = chunk_text(text, Names.from_world(WORLD)).chunks
    typed = T.translate(chunks, text)

    def strip(cs: list[Chunk]) -> list[Chunk]:
        return [replace(c, phrase=None, children=strip(c.children)) for c in cs]

    assert typed == T.translate(strip(chunks), text)
    assert ("back", "couch") in [(n.direction, n.reference_object) for n in typed.nodes]
