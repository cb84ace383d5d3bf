"""discourse.py: what a description says across its phrases: which item "it" is, a viewer
imagined in a seat, a relation seen from another item; the typed phrase's parts and rooms."""

import pytest

from services.reasoner.discourse import imagined_viewer, reading, resolve_pronouns, seen_from
from services.reasoner.home import Home
from shared.schema import Chunk, RdtNode
from shared.world import load_world
from tests.factories import rdt_node

HOME = Home(load_world())
furniture_in = HOME.furniture_in


def typed(nodes: list[RdtNode]) -> dict:
    """The typed phrase of each node's words, as the translator hands them on."""
    return {n.phrase: HOME.reader.read(n.phrase) for n in nodes}


def chunks(text: str, *spans: tuple[str, str]) -> list[Chunk]:
    """Chunks of ``text``: (type, phrase) in order of appearance."""
    out, at = [], 0
    for kind, phrase in spans:
        start = text.index(phrase, at)
        out.append(Chunk(type=kind, text=phrase, start=start, end=start + len(phrase)))
        at = start + len(phrase)
    return out


def test_it_is_the_furniture_named_last_before_it():
    text = "the table is next to the couch, right behind it"
    seq = chunks(
        text, ("FURTP", "the table"), ("FURRP", "next to the couch"), ("IRMRP", "right behind it")
    )
    out = resolve_pronouns(seq, "table", HOME)
    assert [c.type for c in out] == ["FURTP", "FURRP", "FURRP"]
    assert out[2].norm == "right behind the couch" and out[2].text == "right behind it"
    assert out[:2] == seq[:2]


def test_its_names_a_side_of_the_last_furniture():
    text = "there is a bed, and the table is on its left-hand side"
    seq = chunks(
        text, ("FURRP", "a bed"), ("FURTP", "the table"), ("IRMRP", "on its left-hand side")
    )
    out = resolve_pronouns(seq, "table", HOME)
    assert out[2].type == "FURRP" and "of the bed" in out[2].norm
    assert out[2].phrase.relation == "left"  # the rewritten words are read again
    assert out[2].phrase.furniture == ["bed"]


def test_it_never_means_the_target_nor_resolves_without_a_furniture_before_it():
    text = "the table with the lamp on it"
    seq = chunks(text, ("FURTP", "the table"), ("FURRP", "on it"))
    assert resolve_pronouns(seq, "table", HOME) == seq  # only the target before it
    lone = chunks("behind it", ("FURRP", "behind it"))
    assert resolve_pronouns(lone, "table", HOME) == lone
    # "it's" is no pronoun of a relation
    text = "near the couch, it's behind"
    seq = chunks(text, ("FURRP", "near the couch"), ("IRMRP", "it's behind"))
    assert resolve_pronouns(seq, "table", HOME) == seq


def test_reading_prefers_the_parsers_cleaned_words():
    c = Chunk(type="FURRP", text="behinnd uh the coich", start=0, end=20)
    assert reading(c) == "behinnd uh the coich"
    assert reading(Chunk(type="FURRP", text=c.text, start=0, end=20, norm="behind the couch")) == (
        "behind the couch"
    )


@pytest.mark.parametrize(
    ("phrase", "part"),
    [
        ("at the back of the couch", True),
        ("along the front of the dresser", True),
        ("in back of the couch", False),
        ("in front of the couch", False),
        ("behind the couch", False),
    ],
)
def test_a_named_side_of_an_item_is_a_part_not_a_projective_relation(phrase, part):
    assert HOME.reader.read(phrase, "FURRP").named_part is part


def test_furniture_that_names_the_room():
    room = lambda t: HOME.reader.read(t, "FURRP").names_room  # noqa: E731
    assert room("go in the room with the tv") and room("the room that has the bed")
    assert not room("the table with the lamp") and not room("in the room, by the bed")


def test_a_viewer_imagined_in_a_seat_turns_your_right_into_the_seats_right():
    text = "If you sat in the recliner, the statue would be on the table at your right hand"
    nodes = [
        rdt_node("FURNITURE", "side", reference_object="recliner", phrase="in the recliner"),
        rdt_node("ROBOT", "right", phrase="at your right hand"),
        rdt_node("ROOM", "back", phrase="in the back"),
    ]
    out, seat = imagined_viewer(nodes, text, furniture_in, typed(nodes))
    assert seat == "recliner"
    assert [(n.reference, n.direction) for n in out] == [("FURNITURE", "right"), ("ROOM", "back")]
    assert out[0].reference_object == "recliner" and out[0].frame == "intrinsic"


def test_no_imagined_viewer_leaves_the_nodes_alone():
    nodes = [rdt_node("ROBOT", "right", phrase="on your right")]
    assert imagined_viewer(nodes, "the table on your right", furniture_in, typed(nodes)) == (
        nodes,
        "",
    )
    # "if you sat" with no furniture named: nobody is imagined anywhere
    said = "if you sat down, on your right"
    assert imagined_viewer(nodes, said, furniture_in, typed(nodes)) == (nodes, "")


def test_a_relation_seen_from_another_item():
    nodes = [
        rdt_node(
            "FURNITURE", "back", reference_object="bed", phrase="on the other side of the bed"
        ),
        rdt_node("FURNITURE", "front", reference_object="dresser", phrase="from the dresser"),
    ]
    (out,) = seen_from(nodes, typed(nodes))
    assert (out.reference_object, out.frame, out.viewer_object) == ("bed", "relative", "dresser")


def test_from_is_a_viewpoint_only_after_a_projective_furniture_relation():
    side = [
        rdt_node("FURNITURE", "side", reference_object="bed", phrase="next to the bed"),
        rdt_node("FURNITURE", "front", reference_object="dresser", phrase="from the dresser"),
    ]
    assert seen_from(side, typed(side)) == side
    after_room = [
        rdt_node("ROOM", "back", phrase="in the back"),
        rdt_node("FURNITURE", "front", reference_object="dresser", phrase="from the dresser"),
    ]
    assert seen_from(after_room, typed(after_room)) == after_room
    assert seen_from(after_room[1:], typed(after_room)) == after_room[1:]  # nothing before it
