"""The chunker on the paper's examples and on noisy, untemplated speech."""

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from services.parser.chunker import chunk_text
from services.parser.vocabulary import Names
from shared.schema import Instruction
from shared.world import load_world

NAMES = Names.from_world(load_world())
FIG1 = "the fork is in the living room on the right on the table to the right side behind the couch"


def flat(chunks, depth=0):
    out = []
    for c in chunks:
        out.append((depth, c.type, c.text))
        out.extend(flat(c.children, depth + 1))
    return out


def test_figure_1_exactly_as_the_paper_chunks_it():
    r = chunk_text(FIG1, NAMES)
    assert r.ok
    assert [(t, x) for _, t, x in flat(r.chunks)] == [
        ("OBTP", "the fork is in"),
        ("ORMTP", "the living room"),
        ("ORMRP", "on the right"),
        ("FURTP", "on the table"),
        ("IRMRP", "to the right side"),
        ("FURRP", "behind the couch"),
    ]
    # references nest under the targets they qualify
    assert [d for d, _, _ in flat(r.chunks)] == [0, 0, 1, 0, 1, 1]


def test_spans_cut_the_text_exactly():
    for text in (
        FIG1,
        "Take a right through the door. Go forward and turn right and you'll "
        "find the glasses case on the table next to the couch.",
    ):
        for c in (c for _, _, _ in [(0, 0, 0)] for c in _all(chunk_text(text, NAMES).chunks)):
            assert text[c.start : c.end] == c.text


def _all(chunks):
    for c in chunks:
        yield c
        yield from _all(c.children)


def test_dynamic_description_older_adult():
    r = chunk_text(
        "Take a right through the door. Go forward and turn right and you'll find "
        "the glasses case on the table next to the couch.",
        NAMES,
    )
    assert [(t, x) for _, t, x in flat(r.chunks)] == [
        ("ORMRP", "Take a right through the door"),
        ("IRMRP", "Go forward"),
        ("IRMRP", "turn right"),
        ("OBTP", "you'll find the glasses case"),
        ("FURTP", "on the table"),
        ("FURRP", "next to the couch"),
    ]


def test_withheld_object_form():
    r = chunk_text("Go forward, turn left, go straight, and you'll find the target.", NAMES)
    types = [t for _, t, _ in flat(r.chunks)]
    assert types == ["ORMRP", "ORMRP", "IRMRP", "OBTP"]


@pytest.mark.parametrize(
    "text,expect",
    [
        ("um, the mug, it's uh on the night stand", [("OBTP", "mug"), ("FURTP", "night stand")]),
        (
            "THE LAPTOP IS IN THE BEDROOM ON THE DESK",
            [("OBTP", "LAPTOP"), ("ORMTP", "BEDROOM"), ("FURTP", "DESK")],
        ),
        (
            "in the bedroom the the monitor is on the table between the bed and the dresser",
            [
                ("ORMTP", "bedroom"),
                ("OBTP", "monitor"),
                ("FURTP", "table"),
                ("FURRP", "between the bed and the dresser"),
            ],
        ),
        (
            "I think the statue's in the living room on the little table by the armchair",
            [
                ("OBTP", "statue"),
                ("ORMTP", "living room"),
                ("FURTP", "little table"),
                ("FURRP", "armchair"),
            ],
        ),
        (
            "the glasses are on the table next to the coutch in the den",
            [("OBTP", "glasses"), ("FURTP", "table"), ("FURRP", "coutch"), ("ORMTP", "den")],
        ),
    ],
)
def test_noisy_speech(text, expect):
    r = chunk_text(text, NAMES)
    got = [(t, x) for _, t, x in flat(r.chunks)]
    assert len(got) == len(expect), got
    for (t, x), (et, ex) in zip(got, expect, strict=True):
        assert t == et and ex in x, got


@pytest.mark.parametrize("text", ["", "   ", "asdf qwerty", "hello there how are you", "!!!"])
def test_no_chunk_is_a_clear_status(text):
    r = chunk_text(text, NAMES)
    assert not r.ok and r.chunks == [] and "no spatial chunk" in r.message


def test_oversized_input_is_rejected_clearly():
    r = chunk_text("the fork is on the table " * 200, NAMES)
    assert not r.ok and "exceeds" in r.message and str(Instruction.MAX_TEXT_CHARS) in r.message


@settings(max_examples=400, deadline=None)
@given(st.text(max_size=300))
def test_never_raises_on_arbitrary_unicode(text):
    r = chunk_text(text, NAMES)
    assert r.ok or r.message
    for c in _all(r.chunks):
        assert text[c.start : c.end] == c.text


@pytest.mark.parametrize(
    "text",
    [
        "the fork is in the living room, not the bedroom \u2014 on the table behind the couch",
        "the fork is in the living room, not the bedroom \u2013 on the table behind the couch",
        "Fork: living room (not the bedroom) on the table behind the couch",
    ],
)
def test_dashes_brackets_and_colons_set_an_aside_apart(text):
    # "not the bedroom" is an aside: the support after it is still the fork's
    got = [(t, x) for _, t, x in flat(chunk_text(text, NAMES).chunks)]
    assert ("FURTP", "on the table") in got, got
