"""Two cues people give without naming anything: a small offset ("slightly to the right",
"a little to your left") and a height the body gives ("about waist high", "knee height").
From the words (parser and typed phrase) to the RDT node and the degree it gives."""

from __future__ import annotations

import math

import pytest

from services.parser.chunker import chunk_text
from services.parser.vocabulary import Names
from services.reasoner.grounding import ground
from services.reasoner.relations import robot_degree
from services.reasoner.sizes import size_degree
from services.reasoner.translator import Translator
from shared.schema import FurniturePercept, Pose
from shared.world import load_world

WORLD = load_world()
NAMES = Names.from_world(WORLD)
T = Translator(WORLD)


def _flat(text: str):
    result = chunk_text(text, NAMES)
    assert result.ok, result.message
    return [c for top in result.chunks for c in (top, *top.children)]


def _nodes(text: str):
    result = chunk_text(text, NAMES)
    return T.translate(result.chunks, text).nodes


def _item(fid: str, x: float, y: float, h: float = 0.6) -> FurniturePercept:
    return FurniturePercept(
        id=fid,
        category="table",
        names=["table"],
        table_like=True,
        center_x_m=x,
        center_y_m=y,
        size_x_m=0.5,
        size_y_m=0.5,
        height_m=h,
        front_yaw_rad=0.0,
        bearing_rad=0.0,
        range_m=1.0,
    )


@pytest.mark.parametrize(
    "said", ["slightly to the right", "a little to the right", "a bit to your right", "a tad right"]
)
def test_a_degree_opens_the_phrase_of_its_direction(said):
    text = f"the fork is in the living room, {said}"
    sided = [c for c in _flat(text) if "right" in c.text]
    assert len(sided) == 1 and sided[0].text.endswith(said.split()[-1])
    assert sided[0].text.split()[0] == said.split()[0]  # the degree is in the chunk
    assert sided[0].phrase.slight and sided[0].phrase.directions == ["right"]


def test_a_plain_side_is_not_slight():
    sided = [c for c in _flat("the fork is in the living room, to the right") if "right" in c.text]
    assert len(sided) == 1 and not sided[0].phrase.slight


def test_a_slight_side_stays_the_view_inside_after_an_arrival_clause():
    # "..., slightly to the right as you come in": the view inside the room (IRMRP)
    text = "the fork is in the living room, slightly to the right as you come in"
    (node,) = [n for n in _nodes(text) if n.reference == "ROBOT"]
    assert node.direction == "right" and node.slight


def test_slightly_right_prefers_ahead_and_a_bit_right_to_square_right():
    pose = Pose(x_m=0.0, y_m=0.0, yaw_rad=0.0)  # facing +x: right is -y
    a_bit = _item("a_bit", 3.0, -1.0)  # 18 degrees to the right
    square = _item("square", 1.0, -3.0)  # 72 degrees to the right
    assert robot_degree(square, "right", pose) > robot_degree(a_bit, "right", pose)
    assert robot_degree(a_bit, "right", pose, slight=True) > robot_degree(
        square, "right", pose, slight=True
    )
    # left stays left: a slight right never points left
    left = _item("left", 3.0, 1.0)
    assert robot_degree(left, "right", pose, slight=True) < robot_degree(
        a_bit, "right", pose, slight=True
    )


@pytest.mark.parametrize(
    ("said", "metres"),
    [
        ("about waist high", 0.85),
        ("about waste high", 0.85),  # heard for "waist"
        ("at knee height", 0.5),
        ("roughly chest level", 1.2),
    ],
)
def test_a_height_the_body_gives_is_read_as_metres(said, metres):
    text = f"the fork is in the living room, {said}"
    (c,) = [c for c in _flat(text) if c.phrase and c.phrase.height_m is not None]
    assert c.type == "IRMRP" and c.phrase.height_m == pytest.approx(metres)
    (node,) = [n for n in _nodes(text) if n.reference == "SIZE"]
    assert node.direction == "height" and node.height_m == pytest.approx(metres)


def test_a_height_is_no_note_of_words_ignored():
    text = "the fork is in the living room, on the one about waist high"
    result = chunk_text(text, NAMES)
    t = T.translate(result.chunks, text)
    assert not any("not understood" in n for n in t.notes), t.notes


def test_a_reference_height_or_a_negated_one_gives_no_height_node():
    assert not any(n.reference == "SIZE" for n in _nodes("the fork is in the living room"))
    text = "the fork is in the living room, not the one about knee high"
    assert not any(n.direction == "height" for n in _nodes(text))


def test_the_height_degree_prefers_the_top_nearest_that_height():
    low, waist, tall = _item("low", 0, 0, 0.45), _item("waist", 1, 0, 0.8), _item("tall", 2, 0, 1.3)
    cands = [low, waist, tall]
    degrees = [size_degree(c, "height", cands, 0.85) for c in cands]
    assert degrees[1] == max(degrees) and degrees[1] == pytest.approx(math.exp(-0.05 / 0.15))
    assert degrees[0] < 0.1 and degrees[2] < 0.1


def test_a_waist_high_table_is_chosen_over_a_low_one_in_the_paper_home():
    text = "the fork is in the living room, on the table about waist high"
    nodes = _nodes(text)
    seen = [
        _item("coffee_table", 9.8, 1.95, 0.45),
        _item("sofa_table", 9.8, 3.65, 0.75),
    ]
    entry = Pose(x_m=7.5, y_m=4.5, yaw_rad=0.0)
    g = ground("table", nodes, seen, entry, WORLD.room("living_room").bounds)
    assert [c.id for c in g.ranked("intrinsic")] == ["sofa_table", "coffee_table"]
