"""The chunker's rules, each on natural, noisy sentences of our own (in neither corpus).

One test per rule: path phrases that join their direction, perspective clauses, viewer
phrases split off, conditional moves, commas and adjectives inside phrases, moves without
"and" or punctuation and the room's side before the object (noise:
``test_parser_spelling_and_noise.py``).
"""

import pytest

from services.parser import vocabulary as V
from services.parser.chunker import chunk_text
from shared.world import load_world

NAMES = V.Names.from_world(load_world())


def flat(chunks, depth=0):
    out = []
    for c in chunks:
        out.append((depth, c.type, c.text))
        out.extend(flat(c.children, depth + 1))
    return out


def chunks(text):
    r = chunk_text(text, NAMES)
    assert r.ok, r.message
    return [(t, x) for _, t, x in flat(r.chunks)]


def tree(text):
    return flat(chunk_text(text, NAMES).chunks)


def moves(text):
    """Motion chunks the reasoner would walk: ORMRP/IRMRP opening with a motion verb."""
    return [
        x
        for t, x in chunks(text)
        if t in ("ORMRP", "IRMRP") and x.split()[0].lower() in V.MOTION_VERBS
    ]


# 1. a path phrase without a direction joins the direction after it --------------------------


@pytest.mark.parametrize(
    "text,ormrp",
    [
        (
            "uh the book's in the bedroom through that door on the left, on the dresser",
            "through that door on the left",
        ),
        ("the remote is in the den down the hall on your right", "down the hall on your right"),
        (
            "the cup's in the bedroom past the um the closet on your left",
            "past the um the closet on your left",
        ),
    ],
)
def test_path_phrase_joins_the_room_side(text, ormrp):
    got = tree(text)
    room = next(d for d, t, _ in got if t == "ORMTP")
    assert (room + 1, "ORMRP", ormrp) in got


# 2. perspective clauses are no chunk and no move --------------------------------------------


def test_perspective_clause_with_a_self_repair():
    text = (
        "so um when you go in there it's uh on the little table by the window... "
        "I mean by the armchair"
    )
    assert tree(text) == [(0, "FURTP", "on the little table"), (1, "FURRP", "by the armchair")]


@pytest.mark.parametrize(
    "text,expect",
    [
        (
            "the mug is in the bedroom. once you get there it's on the nightstand on your left",
            [
                ("OBTP", "the mug is in"),
                ("ORMTP", "the bedroom"),
                ("FURTP", "on the nightstand"),
                ("IRMRP", "on your left"),
            ],
        ),
        (
            "as you come in the statue is on the shelf to your left",
            [("OBTP", "the statue is on"), ("FURTP", "the shelf"), ("IRMRP", "to your left")],
        ),
        (
            "when u walk in the glasses case is on the end tabel to the left of the sofa",
            [
                ("OBTP", "the glasses case is on"),
                ("FURTP", "the end tabel"),
                ("FURRP", "to the left of the sofa"),
            ],
        ),
        (
            "the lamp's on the night stand to the right of the bed as you face it",
            [
                ("OBTP", "the lamp's on"),
                ("FURTP", "the night stand"),
                ("FURRP", "to the right of the bed"),
            ],
        ),
        (
            "My mug's in the bedroom on the left. When you walk in, look along the far wall, "
            "on your right.",
            [
                ("OBTP", "My mug's in"),
                ("ORMTP", "the bedroom"),
                ("ORMRP", "on the left"),
                ("IRMRP", "look along the far wall"),
                ("IRMRP", "on your right"),
            ],
        ),
    ],
)
def test_perspective_clause_leaves_a_static_description_static(text, expect):
    assert chunks(text) == expect
    assert not [m for m in moves(text) if m.lower().startswith(("walk", "come", "get", "go"))]


def test_perspective_clause_after_a_door_puts_later_moves_inside():
    got = chunks("after you go through the door turn right and walk to the window")
    assert got == [("IRMRP", "turn right"), ("IRMRP", "walk to the window")]


# 3. viewer phrases split off the object and the furniture -----------------------------------


@pytest.mark.parametrize(
    "text,expect",
    [
        (
            "and then you'll spot the statue on the bookcase straight ahead of you",
            [
                (0, "OBTP", "you'll spot the statue"),
                (0, "FURTP", "on the bookcase"),
                (1, "IRMRP", "straight ahead of you"),
            ],
        ),
        (
            "turn around and you should see the cup straight ahead",
            [
                (0, "ORMRP", "turn around"),
                (0, "OBTP", "you should see the cup"),
                (0, "IRMRP", "straight ahead"),
            ],
        ),
        (
            "you will see the couch in front of you the fork is on the table behind it",
            [
                (0, "OBTP", "the fork is on"),
                (0, "FURTP", "the table"),
                (1, "FURRP", "you will see the couch"),
                (1, "IRMRP", "in front of you"),
                (1, "FURRP", "behind it"),  # a relation to the couch, by a pronoun
            ],
        ),
    ],
)
def test_viewer_phrase_is_its_own_chunk(text, expect):
    assert tree(text) == expect


# 4. a conditional move names the room from its verb -----------------------------------------


@pytest.mark.parametrize(
    "text,room",
    [
        (
            "if you head into the bedroom on your left the laptop's on the desk",
            "head into the bedroom",
        ),
        (
            "as soon as you enter the living room the statue is on the side table",
            "enter the living room",
        ),
        ("um if you you go in the family room it's on the coffee table", "go in the family room"),
    ],
)
def test_conditional_move_starts_the_room_phrase(text, room):
    assert ("ORMTP", room) in chunks(text)
    assert not moves(text)  # it names the room: no move of a dynamic description


# 5. commas and adjectives inside a phrase --------------------------------------------------


def test_comma_separates_a_side_from_the_region_looked_at():
    assert chunks("ok the mug's in the bedroom, look at the far wall, on your right") == [
        ("OBTP", "the mug's in"),
        ("ORMTP", "the bedroom"),
        ("IRMRP", "look at the far wall"),
        ("IRMRP", "on your right"),
    ]


@pytest.mark.parametrize(
    "text,region",
    [
        ("the cup's in the bedroom, on the far side of the room", "on the far side of the room"),
        ("it's on the desk on the near side of the bedroom by the door", "on the near side"),
        ("the statue is on the table against the back wall", "against the back wall"),
    ],
)
def test_a_relation_word_after_a_determiner_is_an_adjective(text, region):
    assert any(region in x for _, x in chunks(text))


# 6. moves without "and" or punctuation ------------------------------------------------------


def test_moves_without_punctuation_are_split_at_each_verb():
    text = (
        "walk down the corridor turn left into the bedroom go forward a couple of steps "
        "make a right turn and uh the mug's on the nightstand"
    )
    assert chunks(text) == [
        ("ORMRP", "walk down the corridor"),
        ("ORMRP", "turn left"),
        ("ORMTP", "into the bedroom"),
        ("IRMRP", "go forward a couple of steps"),
        ("IRMRP", "make a right turn"),
        ("OBTP", "the mug's on"),
        ("FURTP", "the nightstand"),
    ]


@pytest.mark.parametrize(
    "text,expect",
    [
        ("hang a sharp left turn then go straight", ["hang a sharp left turn", "go straight"]),
        ("take the second left go straight", ["take the second left", "go straight"]),
        ("take the door on the left turn right", ["take the door on the left", "turn right"]),
        ("keep going keep going straight", ["keep going", "keep going straight"]),
        ("take a few steps head left", ["take a few steps", "head left"]),
        (
            "go forward until you hit the wall then turn left",
            ["go forward until you hit the wall", "turn left"],
        ),
    ],
)
def test_single_moves_stay_whole(text, expect):
    assert [x for _, x in chunks(text)] == expect


def test_a_subject_starts_a_clause_without_punctuation():
    assert chunks("go through the door on your right you'll see the fork on the coffee table") == [
        ("ORMRP", "go through the door on your right"),
        ("OBTP", "you'll see the fork"),
        ("FURTP", "on the coffee table"),
    ]


def test_a_statement_after_and_is_not_the_object_of_a_move():
    assert chunks("face the window and the statue is on the table to your left") == [
        ("ORMRP", "face the window"),
        ("OBTP", "the statue is on"),
        ("FURTP", "the table"),
        ("IRMRP", "to your left"),
    ]


# 7. the room's side before the object without a comma --------------------------------------


@pytest.mark.parametrize(
    "text",
    [
        "in the den on the left the statue's on the shelf",
        "IN THE DEN TO THE LEFT THE STATUE IS ON THE SHELF",
        "um in in the den on the left uh the statue's on the shelf",
    ],
)
def test_room_side_is_not_swallowed_by_the_object(text):
    got = [(d, t, x.lower()) for d, t, x in tree(text)]
    assert got[0][1:3] == ("ORMTP", "in the den")
    assert got[1][0:2] == (1, "ORMRP") and got[1][2] in ("on the left", "to the left")
    assert got[2][1] == "OBTP" and got[2][2].startswith("the statue")
