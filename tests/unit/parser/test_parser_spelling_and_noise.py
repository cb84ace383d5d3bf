"""The chunker's rules on noise, each on natural, noisy sentences of our own (in neither
corpus): misspellings, false starts, self-repairs, words whose role differs from their
spelling, a terse note's short words and left-out verbs; and that the chunker never raises
on word salad.
"""

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from services.parser import vocabulary as V
from services.parser.chunker import chunk_text
from services.parser.tokens import clean, lexicon, tokenize
from tests.unit.parser.chunkutil import NAMES, chunks, tree

# 8. misspellings ----------------------------------------------------------------------------


def test_misspelled_words_in_names_and_function_words():
    assert chunks("the mug is on the nightstand behnid the bed in the bedrom") == [
        ("OBTP", "the mug is on"),
        ("FURTP", "the nightstand"),
        ("FURRP", "behnid the bed"),
        ("ORMTP", "in the bedrom"),
    ]
    assert chunks("the cup is on the coffe table infront of the sofa in the livin room") == [
        ("OBTP", "the cup is on"),
        ("FURTP", "the coffe table"),
        ("FURRP", "infront of the sofa"),
        ("ORMTP", "in the livin room"),
    ]
    assert chunks("go stright down the hall and take a rihgt, its on the endtable") == [
        ("ORMRP", "go stright down the hall"),
        ("ORMRP", "take a rihgt"),
        ("FURTP", "on the endtable"),
    ]


@pytest.mark.parametrize(
    "typo,word",
    [
        ("behnid", "behind"),
        ("rigth", "right"),
        ("riht", "right"),
        ("lfet", "left"),
        ("frnt", "front"),
        ("throught", "through"),
        ("foward", "forward"),
        ("coutch", "couch"),
        ("armchiar", "armchair"),
        ("livin", "living"),
        ("nighstand", "nightstand"),
    ],
)
def test_one_edit_corrects_to_a_spatial_word(typo, word):
    assert lexicon(NAMES).correct(typo) == word


@pytest.mark.parametrize(
    "word",
    [
        "walk",
        "wall",
        "will",
        "well",
        "lift",
        "loft",
        "lent",
        "black",
        "though",
        "tablet",
        "closet",
        "bear",
        "near",
        "hand",
        "form",
        "might",
        "alone",
        "cough",
        "stands",
        "faces",
        "sofas",
    ],
)
def test_real_words_and_short_words_are_not_corrected(word):
    fixed = lexicon(NAMES).correct(word)
    assert fixed == word or fixed + "s" == word  # a plural may become its name


def test_run_together_and_untyped_apostrophes():
    words = [t.norm for t in clean(tokenize("its infront of the livingroom thru ur door"), NAMES)]
    assert words == [
        "it",
        "'s",
        "in",
        "front",
        "of",
        "the",
        "living",
        "room",
        "through",
        "your",
        "door",
    ]


# noise: false starts, repairs, words whose role differs -------------------------------------


@pytest.mark.parametrize(
    "text,expect",
    [
        ("the- the mug is on the desk", ("OBTP", "the mug is on")),
        ("the cup the cup is in the bedroom", ("OBTP", "the cup is in")),
        ("the book's on the- on the dresser", ("FURTP", "the dresser")),
        ("um, go- go into the bed- bedroom", ("ORMTP", "go into the bed- bedroom")),
        ("you'll find the, uh, the fork on the table", ("OBTP", "you'll find the, uh, the fork")),
    ],
)
def test_false_starts_at_an_edge_are_outside_and_inside_are_inside(text, expect):
    assert expect in chunks(text)


def test_self_repair_replaces_the_phrase_before():
    assert chunks("it's on the couch, I mean on the armchair") == [("FURTP", "on the armchair")]
    assert chunks("the mug, sorry, the cup is on the desk") == [
        ("OBTP", "the cup is on"),
        ("FURTP", "the desk"),
    ]


def test_left_as_a_verb_and_right_as_an_intensifier():
    assert chunks("I left it on the table by the bed") == [
        ("FURTP", "on the table"),
        ("FURRP", "by the bed"),
    ]
    assert chunks("the cup's on the nightstand right by the bed") == [
        ("OBTP", "the cup's on"),
        ("FURTP", "the nightstand"),
        ("FURRP", "by the bed"),
    ]


def test_a_room_passed_on_the_way_is_not_the_goal():
    got = chunks("go down the hall past the living room and into the bedroom")
    assert ("ORMTP", "into the bedroom") in got
    assert ("ORMTP", "past the living room") not in got


# never raises, on any sequence of the words the rules read ----------------------------------

_WORDS = sorted(
    V.PHRASE_STARTERS
    | V.MOTION_VERBS
    | V.SUBJECTS
    | V.AUXILIARIES
    | V.SUBORDINATORS
    | V.DETERMINERS
    | V.COPULAS
    | V.FILLERS
    | set(V.SPLIT_CONTRACTIONS)
    | set(V.SHORTHANDS)
    | {w for tab in (NAMES.rooms, NAMES.furniture, NAMES.objects) for k in tab for w in k}
    | {",", ".", "-", "...", "?", "'s", "i mean", "as soon as", "infront", "its", "lfet"}
)


@settings(max_examples=400, deadline=None)
@given(st.lists(st.sampled_from(_WORDS), max_size=40), st.sampled_from([str, str.upper, str.title]))
def test_never_raises_on_word_salad(words, case):
    text = case(" ".join(words))
    r = chunk_text(text, NAMES)
    assert "fault" not in r.message
    stack = list(r.chunks)
    while stack:
        c = stack.pop()
        assert text[c.start : c.end] == c.text and c.start < c.end
        stack.extend(c.children)


def test_a_door_with_a_side_before_entering_is_the_rooms_side():
    got = tree(
        "so basically you go down the hall and its the first door on the right, the fork's there"
    )
    assert (0, "ORMRP", "its the first door on the right") in got
    # a door as a place ("by the door") is no way in
    assert ("IRMRP", "on the left") in chunks("the mug is on the table by the door on the left")


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("last door on R = dining rm", ["last", "door", "on", "right", "dining", "room"]),
        ("small table at L end of settee", ["small", "table", "at", "left", "end", "of", "settee"]),
        ("bedside tbl, the L one", ["bedside", "table", "the", "left", "one"]),
        ("the R end of it", ["the", "right", "end", "of", "it"]),
        ("main bdrm approx 4m", ["main", "bedroom", "about", "4", "m"]),
        ("the L shaped room", ["the", "l", "shaped", "room"]),  # a letter that is no side
    ],
)
def test_a_notes_short_words_and_side_letters(text, expected):
    assert [t.norm for t in clean(tokenize(text), NAMES) if not t.punct] == expected


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("Left, through the door", ["turn", "left", ",", "go", "through", "the", "door"]),
        (
            "Turn left. Through the doorway",
            ["turn", "left", ".", "go", "through", "the", "doorway"],
        ),  # fmt: skip
        ("Right, so go in", ["right", ",", "go", "in"]),  # "Right, so ...": no turn
        ("go through the door", ["go", "through", "the", "door"]),
    ],
)
def test_the_verbs_a_terse_route_leaves_out(text, expected):
    toks = clean(tokenize(text), NAMES)
    assert [t.norm for t in toks] == expected
    assert all(t.start <= t.end for t in toks)


def test_a_pause_and_a_noun_of_a_motion_verb_are_no_move():
    """ "hang on" is a pause, and "head of bed" a part of the bed: neither a turn nor a move."""
    got = chunks("mug - bedside tbl, hang on... nearest door (by head of bed, door side)")
    assert not [c for c in got if c[0] == "ORMRP"], got
    assert ("FURRP", "head of bed") in got
    assert ("ORMRP", "head for the bed") in chunks("head for the bed, then turn left")
