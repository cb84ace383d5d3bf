"""What lies on the target item, read to tell it apart from others of its kind: an object
of the home after "with" or "has", negated by "not ... with", "without" and "the other one
has"; the lexicon's words of an object's kind reach it ("the tissues": a tissue box)."""

from __future__ import annotations

from pathlib import Path

import pytest

from services.parser.chunker import chunk_text
from services.parser.vocabulary import Names
from shared.world import load_world

# bungalow: a lamp on the south nightstand, a fruit bowl on the kitchen table, a vase on the
# telly stand, a jewellery box on the dresser
BUNGALOW = load_world(Path(__file__).resolve().parents[3] / "scenarios" / "homes" / "bungalow.yaml")
NAMES = Names.from_world(BUNGALOW)


def cues(text: str) -> list[tuple[str, bool]]:
    return [(c.object, c.negated) for c in chunk_text(text, NAMES).telling]


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("the keys are on the table with the fruit bowl on it", [("fruit bowl", False)]),
        ("the keys are on the table with the bowl of fruit", [("fruit bowl", False)]),
        ("it's on the bedside table, not the one with the lamp on it", [("lamp", True)]),
        ("glasses on the nightstand, NOT the one w the lamp", [("lamp", True)]),
        ("it's on the little table without the reading lamp", [("lamp", True)]),
        ("the glasses are on a bedside table. the other one has a lamp on it", [("lamp", True)]),
        (
            "the pills are on the chest of drawers, the one with the trinket box",
            [("jewellery box", False)],
        ),
    ],
)
def test_an_object_on_the_item_tells_it_apart(text, expected):
    assert cues(text) == expected


@pytest.mark.parametrize(
    "text",
    [
        "the glasses are on the bedside table",
        "it's on the table with four legs",  # no object of the home
        "go with the flow, it's by the lamp. on the table",  # the object follows a mark
    ],
)
def test_no_cue_without_an_object_after_the_telling_word(text):
    assert cues(text) == []


def test_what_lies_on_another_item_named_just_before_tells_that_item():
    text = "go past the coffee table with the lamp on it, the glasses are on the little table"
    assert cues(text) == []
    assert cues("the glasses are on the table with the lamp on it") == [("lamp", False)]
