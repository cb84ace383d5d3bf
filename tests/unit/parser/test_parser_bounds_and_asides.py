"""Words around a route that are not the route: an overshoot that bounds the walk, an aside
about a person ("she's right"), what is said of a denied item, a litotes by the door, a
restated item ("the tall skinny one"), doors and rooms passed and not taken, halves of a
unit, the speaker's story of where they sat, and words heard for sound-alikes."""

from __future__ import annotations

from pathlib import Path

import pytest

from services.parser.vocabulary import Names
from shared.schema import Chunk
from shared.world import load_world
from tests.unit.parser.chunkutil import chunk_objects

NAMES = Names.from_world(load_world())


def _chunks(text: str) -> list[Chunk]:
    return chunk_objects(text, NAMES)


def _said(text: str) -> str:
    return " | ".join(c.norm for c in _chunks(text))


@pytest.mark.parametrize(
    "text",
    [
        "go into the bedroom and turn left, the monitor is ahead on your right, "
        "if you hit the wall at the bottom you went way too far",
        "go into the bedroom, the monitor is on the table. If you reach the wall you've "
        "gone too far.",
    ],
)
def test_an_overshoot_and_its_condition_say_nothing_of_the_place(text):
    assert "wall" not in _said(text) and "far" not in _said(text)


def test_not_too_far_is_no_overshoot():
    text = "the monitor is in the bedroom, when you walk in, not too far from the door"
    assert "not too far from the door" in _said(text)


def test_a_person_being_right_is_no_side():
    said = _said("the mug is in the bedroom on the desk, my daughter says so and she's right")
    assert "right" not in said


def test_what_is_said_of_a_denied_item_is_not_said_of_the_target():
    said = _said(
        "the mug is in the bedroom on the nightstand, not the one by the window, "
        "that's the near one"
    )
    assert "near one" not in said


def test_a_litotes_by_the_door_is_the_rooms_near_side():
    (c,) = [
        c
        for c in _chunks("the mug is in the bedroom, not too far from the door")
        if c.type == "IRMRP"
    ]
    assert c.phrase.region == ["front"] and c.norm == "not too far from the door"


def test_an_item_restated_by_its_looks_joins_the_support():
    (furtp,) = [
        c
        for c in _chunks("the fork's on the table there, the tall skinny one")
        if c.type == "FURTP"
    ]
    assert {"tall", "skinny"} <= set(furtp.phrase.modifiers)


def test_before_an_item_is_a_relation_to_it():
    text = "go into the bedroom, stop at the small table before the dresser, the monitor's on it"
    (furrp,) = [c for c in _chunks(text) if c.type == "FURRP"]
    assert (furrp.phrase.relation, furrp.phrase.furniture) == ("front", ["dresser"])


@pytest.mark.parametrize(
    ("words", "passed"),
    [
        ("go all the way down the hall, past all the doors", True),
        ("you'll pass two doorways on your left", True),
        ("go past the first door, take the next one", False),
        ("take the door on your right", False),
    ],
)
def test_doors_passed_are_told_from_doors_taken(words, passed):
    phrases = [c.phrase for c in _chunks(f"{words}, the mug is on the table") if c.phrase.door]
    assert phrases and phrases[0].doors_passed is passed


@pytest.mark.parametrize(
    ("text", "metres"),
    [
        ("go down a metre and a half", 1.5),
        ("walk two metres and a half", 2.5),
        ("walk four and a half metres", 4.5),
    ],
)
def test_halves_of_a_unit(text, metres):
    (c,) = [c for c in _chunks(f"{text}, the mug is on the table") if c.phrase.distance_m]
    assert c.phrase.distance_m == pytest.approx(metres)


GUEST_HOME = Names.from_world(  # a home with a guest room and night stands
    load_world(
        Path(__file__).resolve().parents[3] / "scenarios/homes/heldout/generated12/home_12_0.yaml"
    )
)


def test_a_word_heard_for_one_that_sounds_alike_makes_the_homes_name():
    chunks = chunk_objects("the remote is in the guessed room on the knight stand", GUEST_HOME)
    said = " | ".join(c.norm for c in chunks)
    assert "guest room" in said and "night stand" in said


@pytest.mark.parametrize(
    ("a", "b", "alike"),
    [
        ("guessed", "guest", True),
        ("knight", "night", True),
        ("sighed", "side", True),
        ("best", "guest", False),
        ("little", "side", False),
    ],
)
def test_sounds_like(a, b, alike):
    from services.parser.spelling import sounds_like

    assert (sounds_like(a) == sounds_like(b)) is alike


def test_the_speakers_story_of_where_they_sat_is_no_place_but_its_room_is():
    said = _said(
        "I was sitting at the desk in the bedroom when I remembered, the mug is on the nightstand"
    )
    assert "desk" not in said and "bedroom" in said and "nightstand" in said


def test_a_posture_verb_that_places_the_object_is_no_story():
    assert "on the bed" in _said("I laid the mug down on the bed")


def test_rooms_listed_after_a_verb_of_passing_are_passed():
    kinds = {
        c.norm: c.type
        for c in _chunks(
            "go down the hall, you'll pass two doors, the bedroom and the living room, the mug "
            "is on the table at the end"
        )
    }
    assert "ORMTP" not in {kinds[k] for k in kinds if "room" in k}


def test_an_item_named_after_and_shares_the_relation_before_it():
    (furrp,) = [
        c
        for c in _chunks("the mug is on the nightstand opposite the desk and the chair")
        if c.type == "FURRP"
    ]
    assert furrp.phrase.relation == "front" and furrp.phrase.furniture[0] == "desk"
    assert len(furrp.phrase.furniture) == 2


def test_the_door_end_is_the_rooms_near_side():
    (c,) = [c for c in _chunks("the mug is on the desk, towards the door end") if c.type == "IRMRP"]
    assert c.phrase.region == ["front"]


def test_a_notes_side_letter_after_far():
    assert "far right corner" in _said("the mug is on the nightstand in the far R corner")
