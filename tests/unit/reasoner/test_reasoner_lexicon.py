"""The parser and the reasoner read every word of the shared lexicon alike, and the
synonyms of each family resolve end to end (parse, then translate to an RDT chain naming
the right furniture or room of the paper's home)."""

from __future__ import annotations

import pytest

from services.parser import vocabulary as V
from services.parser.chunker import chunk_text
from services.parser.tokens import clean, mark_mentions, tokenize
from services.parser.vocabulary import Names
from services.reasoner.translator import Translation, Translator, preorder
from shared.grounding import GENERIC_TARGET, UNNAMED_TARGET, matches
from shared.home_names import home_names
from shared.lexicon import load_lexicon
from shared.schema import Status
from shared.world import load_world

WORLD = load_world()
LEX = load_lexicon()
HOME = home_names(WORLD, LEX)
NAMES = Names.from_world(WORLD)
T = Translator(WORLD)
START = WORLD.room_at(WORLD.robot.start_x_m, WORLD.robot.start_y_m).id


def _run(text: str) -> tuple[list[tuple[str, str]], Translation]:
    r = chunk_text(text, NAMES)
    assert r.ok, (text, r.message)
    return [(c.type, c.text) for c in preorder(r.chunks)], T.translate(r.chunks, text)


def _mention(text: str) -> tuple[str, str] | None:
    """The parser's reading of a name: the first mention it finds, (kind, canonical)."""
    toks = clean(tokenize(text), NAMES)
    mark_mentions(toks, NAMES)
    return next((t.mention for t in toks if t.mention), None)


def _words(families) -> list[str]:
    return sorted({w for names in families.values() for w in names})


# --- every name: the parser's mention is the reasoner's lookup -------------------------


@pytest.mark.parametrize("word", _words(LEX.furniture))
def test_furniture_words_read_alike(word):
    parsed = _mention(f"the {word}")
    found = T.furniture_in(f"the {word}")
    if parsed is None or parsed[0] != "furniture":
        assert not found or len(found[0].split()) < len(word.split()), (word, found)
        return
    if parsed[1] in LEX.generic_furniture and not found:
        # a word for any item ("the cabinet" in a home without one): furniture to the
        # parser, any table-like item ("the dinner table") or any item with a top ("the
        # cabinet") to the reasoner
        expected = GENERIC_TARGET if parsed[1] == GENERIC_TARGET else UNNAMED_TARGET
        assert found == [] and _run(f"the fork is on the {word}")[1].target == expected
        return
    assert found[:1] == [parsed[1]], word
    assert found[0] == HOME.furniture.get(tuple(word.split()), found[0])
    if tuple(word.split()) in HOME.furniture:  # its kind is in this home: a name of its items
        assert T.rooms_holding(found[0]), word


@pytest.mark.parametrize("word", _words(LEX.rooms))
def test_room_words_read_alike(word):
    parsed = _mention(f"the {word}")
    found = T.rooms_in(f"the {word}")
    room = HOME.rooms.get(tuple(word.split()))
    if room is None:
        assert word in HOME.missing_rooms
        head = HOME.rooms.get(tuple(word.split()[-1:]))
        if head is None or head == START:
            assert found == [] and (parsed is None or parsed[0] != "room"), word
        else:  # "the spare bedroom" in a home with one bedroom: both read its head noun
            assert parsed == ("room", head) and found == [head], word
    elif room == START:
        assert parsed is None and found == [START], word  # the start room is the way
    else:
        assert parsed == ("room", room) and found == [room], word


# --- every closed-class family: the parser's chunk and the reasoner's reading ----------


@pytest.mark.parametrize("word", sorted(LEX.family("passing")))
def test_passing_words_pass_the_room_in_both(word):
    for text in (
        f"walk {word} the bedroom and into the den, the fork is on the table",
        f"go down the hall {word} the bedroom and into the den, the fork is on the table",
    ):
        chunks, t = _run(text)
        assert ("ORMTP", "into the den") in chunks, chunks
        assert t.room == "living_room", (text, t.message)


@pytest.mark.parametrize("word", sorted(LEX.family("passing_verbs")))
def test_verbs_of_passing_pass_the_room(word):
    chunks, t = _run(f"after you {word} the bedroom, go into the den, the fork is on the table")
    assert t.room == "living_room", (chunks, t.message)


@pytest.mark.parametrize("word", sorted(LEX.family("doors")))
@pytest.mark.parametrize(("side", "room"), [("right", "living_room"), ("left", "bedroom")])
def test_door_words_take_the_door_on_that_side(word, side, room):
    chunks, t = _run(f"go down the hall and through the {word} on the {side}, the fork is on it")
    assert any(k in ("ORMRP", "IRMRP") and word in text for k, text in chunks), chunks
    assert t.room == room, (chunks, t.message)


@pytest.mark.parametrize("word", sorted(w for w, p in LEX.ordinal_places.items() if p >= 1))
def test_ordinals_count_doors_in_both(word):
    assert word in V.ORDINALS
    chunks, t = _run(f"go down the hall and take the {word} door on the right, the fork is on it")
    assert t.room == "living_room", (chunks, t.message)
    assert f"door {LEX.ordinal_places[word]}" in t.message, t.message


@pytest.mark.parametrize("verb", sorted(LEX.family("travel_verbs")))
def test_travel_verbs_are_a_move_and_a_step(verb):
    assert verb in V.MOTION_VERBS
    text = (
        f"go into the living room and {verb} forward two meters, then turn right, the fork is on it"
    )
    chunks, t = _run(text)
    assert any(k == "IRMRP" and c.lower().startswith(verb) for k, c in chunks), chunks
    steps = [n for n in t.nodes if n.reference == "NONE" and n.phrase.lower().startswith(verb)]
    assert steps and steps[0].direction == "front", [(n.reference, n.phrase) for n in t.nodes]


@pytest.mark.parametrize("verb", sorted(LEX.family("turn_verbs")))
def test_turn_verbs_are_a_move_and_a_turn(verb):
    assert verb in V.MOTION_VERBS
    chunks, t = _run(f"go into the living room, walk forward, then {verb} left, the fork is on it")
    assert any(k == "IRMRP" and c.lower().startswith(verb) for k, c in chunks), chunks
    assert ("NONE", "left") in [(n.reference, n.direction) for n in t.nodes], chunks


@pytest.mark.parametrize("verb", sorted(LEX.family("other_motion_verbs")))
def test_other_motion_verbs_open_a_move_but_take_no_step(verb):
    assert verb in V.MOTION_VERBS
    assert verb not in T.reader.move_verbs | T.reader.turn_verbs


@pytest.mark.parametrize("word", sorted(LEX.directions))
def test_direction_words_are_directions_in_both(word):
    assert word.split("-")[0] in V.DIRECTION_WORDS, word  # "left-hand": left, -, hand
    assert T.reader.read(f"on the {word}").directions[:1] == [LEX.directions[word]]


@pytest.mark.parametrize("filler", sorted(LEX.family("fillers")))
def test_fillers_change_nothing(filler):
    base = "the fork is on the table behind the couch in the living room"
    _, plain = _run(base)
    chunks, t = _run(base.replace("is on", f"is {filler} on"))
    assert (t.room, t.target) == (plain.room, plain.target), chunks
    key = [(n.reference, n.direction, n.reference_object) for n in plain.nodes]
    assert [(n.reference, n.direction, n.reference_object) for n in t.nodes] == key, chunks


@pytest.mark.parametrize(("unit", "metres"), sorted(LEX.distance_units.items()))
def test_distance_units_count_in_both(unit, metres):
    singular = any(u != unit and u.startswith(unit) for u in LEX.distance_units) or unit == "foot"
    count, n = ("1", 1.0) if singular else ("3", 3.0)
    text = f"go into the living room and walk forward {count} {unit}, then turn right"
    chunks, t = _run(text + ", the fork is on it")
    assert any(k == "IRMRP" and f"{count} {unit}" in c for k, c in chunks), chunks
    step = next(n for n in t.nodes if n.reference == "NONE" and n.direction == "front")
    assert step.distance_m == pytest.approx(max(0.3, n * metres - 0.9))


@pytest.mark.parametrize("number", sorted(w for w in LEX.numbers if w not in ("a", "an")))
def test_counts_in_words(number):
    _, t = _run(f"go into the living room and walk forward {number} meters, then turn left")
    step = next(n for n in t.nodes if n.reference == "NONE" and n.direction == "front")
    assert step.distance_m == pytest.approx(max(0.3, LEX.numbers[number] - 0.9))


# --- end to end: each family's synonyms ground the same as its own name --------------------


def _items(name: str) -> tuple[str, ...]:
    """The furniture of the paper's home a name in an RDT chain means (as grounding reads
    it: an item's category or one of its names)."""
    return tuple(f.id for f in WORLD.furniture if matches(f, name)) if name else ()


def _chain(text: str) -> tuple[str, tuple[str, ...], list[tuple[str, str, tuple[str, ...]]]]:
    """Room, target items and nodes (reference, direction, items) of a description."""
    _, t = _run(text)
    assert t.status == Status.RUNNING, (text, t.message)
    nodes = [(n.reference, n.direction, _items(n.reference_object)) for n in t.nodes]
    return t.room, _items(t.target), nodes


FIGURE = "the fork is on the table behind the {couch} in the {room}"


@pytest.mark.parametrize("couch", LEX.furniture["couch"])
def test_couch_synonyms_ground_as_the_couch(couch):
    want = _chain(FIGURE.format(couch="couch", room="living room"))
    assert want == ("living_room", _items("table"), [("FURNITURE", "back", ("couch",))])
    assert _chain(FIGURE.format(couch=couch, room="lounge")) == want


@pytest.mark.parametrize("room", LEX.rooms["living room"])
def test_living_room_synonyms_ground_as_the_living_room(room):
    want = _chain(FIGURE.format(couch="couch", room="living room"))
    assert _chain(FIGURE.format(couch="settee", room=room)) == want


@pytest.mark.parametrize(
    ("kind", "room"),
    [
        ("dresser", "bedroom"),
        ("nightstand", "bedroom"),
        ("desk", "bedroom"),
        ("bed", "bedroom"),
        ("tv stand", "living room"),
        ("television", "living room"),
        ("bookshelf", "living room"),
        ("armchair", "living room"),
        ("coffee table", "living room"),
        ("console table", "living room"),
        ("desk chair", "bedroom"),
    ],
)
def test_every_synonym_of_a_kind_grounds_as_its_kind(kind, room):
    canon = HOME.furniture[tuple(kind.split())]
    template = "the mug is in the {room}, on the table next to the {item}"
    want = _chain(template.format(room=room, item=kind))
    assert want[2] == [("FURNITURE", "side", _items(canon))]
    for word in LEX.furniture[kind]:
        assert _chain(template.format(room=room, item=word)) == want, word
    target = _chain(f"the mug is on the {LEX.furniture[kind][-1]} in the {room}")
    assert target[1] == _items(canon)


@pytest.mark.parametrize("word", LEX.rooms["bedroom"])
def test_bedroom_synonyms(word):
    want = ("bedroom", ("nightstand_north", "nightstand_south"))
    assert _chain(f"the mug is in the {word} on the nightstand")[:2] == want


def test_a_room_this_home_lacks_is_said():
    _, t = _run("the fork is in the kitchen on the worktop")
    assert t.status == Status.UNGROUNDED and "this home has no kitchen" in t.message
