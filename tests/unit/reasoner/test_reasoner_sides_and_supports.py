"""Two conventions of everyday descriptions: the sides of a bed are called as seen from its
foot (its kind's ``sides: facing``), and a description that names no support means any item
whose top can hold the object, a bed or a dresser as well as a table."""

from __future__ import annotations

from pathlib import Path

from services.experiment.grounding_eval import percepts_of
from services.parser.chunker import chunk_text
from services.parser.vocabulary import Names
from services.reasoner.grounding import ground
from services.reasoner.translator import Translator
from shared.grounding import UNNAMED_TARGET, matches
from shared.schema import FurniturePercept, Pose
from shared.world import World, load_world

WORLD = load_world()
GENERATED = Path(__file__).resolve().parents[3] / "scenarios" / "homes" / "generated"
NAMES = Names.from_world(WORLD)
T = Translator(WORLD)


def _translate(text: str):
    return T.translate(chunk_text(text, NAMES).chunks, text)


def _seen(world: World, room: str) -> list[FurniturePercept]:
    return percepts_of(world, room)  # perfect perception of the room


# the paper home's bedroom: the bed's foot faces east, toward the door; the north
# nightstand is on the bed's own left, so on its left as seen standing at its foot is south
BEDROOM_ENTRY = Pose(x_m=4.5, y_m=6.0, yaw_rad=3.14159)


ROOMS = {r.id: r.bounds for r in WORLD.rooms}


def _best(text: str) -> str:
    t = _translate(text)
    bedroom = WORLD.room("bedroom").bounds
    g = ground(t.target, t.nodes, _seen(WORLD, "bedroom"), BEDROOM_ENTRY, bedroom, rooms=ROOMS)
    return g.ranked("intrinsic")[0].id


def test_the_left_side_of_a_bed_is_its_left_as_seen_from_its_foot():
    t = _translate("the mug is in the bedroom on the nightstand on the left of the bed")
    (node,) = [n for n in t.nodes if n.reference == "FURNITURE"]
    assert (node.direction, node.frame) == ("right", "intrinsic")  # the bed's own right
    assert _best("the mug is in the bedroom on the nightstand on the left of the bed") == (
        "nightstand_south"
    )
    assert _best("the mug is in the bedroom on the nightstand to the right of the bed") == (
        "nightstand_north"
    )


def test_a_stated_frame_overrides_the_kinds_convention():
    text = "the mug is in the bedroom on the nightstand on the left of the bed as you face it"
    (node,) = [n for n in _translate(text).nodes if n.reference == "FURNITURE"]
    assert (node.direction, node.frame) == ("left", "relative")


def test_a_couchs_sides_stay_its_own():
    text = "the fork is in the living room on the table to the left of the couch"
    (node,) = [n for n in _translate(text).nodes if n.reference == "FURNITURE"]
    assert (node.direction, node.frame) == ("left", "")


def test_a_description_naming_no_support_means_any_item_with_a_top():
    t = _translate("the mug is in the bedroom, straight ahead as you go in")
    assert t.target == UNNAMED_TARGET
    seen = {f.id: f for f in _seen(WORLD, "bedroom")}
    assert matches(seen["bed"], UNNAMED_TARGET) and matches(seen["dresser"], UNNAMED_TARGET)
    assert not matches(seen["desk_chair"], UNNAMED_TARGET)  # a chair holds nothing
    g = ground(t.target, t.nodes, list(seen.values()), BEDROOM_ENTRY, WORLD.room("bedroom").bounds)
    ranked = [c.id for c in g.ranked("intrinsic")]
    assert "bed" in ranked and "desk_chair" not in ranked
    # straight ahead from the door, across the room: the bed, not a table off to the side
    assert ranked[0] == "bed"


def test_the_table_still_means_a_table():
    t = _translate("the mug is in the bedroom on the table straight ahead as you go in")
    assert t.target == "table"
    g = ground(
        t.target, t.nodes, _seen(WORLD, "bedroom"), BEDROOM_ENTRY, WORLD.room("bedroom").bounds
    )
    assert all(c.id != "bed" for c in g.ranked("intrinsic"))


def test_lying_in_it_states_the_beds_own_frame():
    text = "the mug's on the nightstand on the left side of the bed, left if you're lying in it"
    (node,) = [n for n in _translate(text).nodes if n.reference == "FURNITURE"]
    assert (node.direction, node.frame) == ("left", "intrinsic")
    assert _best("the mug is in the bedroom, " + text) == "nightstand_north"


def test_a_room_named_for_a_side_is_a_wall_of_this_room_not_a_room_to_go_to():
    # a generated home: the bedroom has the kitchen to its north, the lounge to its south, a
    # bedside table on each side of the bed
    home = load_world(GENERATED / "home_1_9.yaml")
    names, t9 = Names.from_world(home), Translator(home)
    rooms = {r.id: r.bounds for r in home.rooms}
    entry = Pose(x_m=-0.5, y_m=7.1, yaw_rad=3.14159)
    for said, best in (
        ("on the kitchen side of the bed", "bedroom_nightstand_1"),
        ("near the lounge wall", "bedroom_nightstand_2"),
    ):
        text = f"the keys are in the bedroom on the bedside table {said}"
        t = t9.translate(chunk_text(text, names).chunks, text)
        assert t.room == "bedroom", t.message
        (node,) = [n for n in t.nodes if n.reference == "WALL"]
        assert node.direction == "shared" and "bedroom" not in node.reference_object
        bedroom = home.room("bedroom").bounds
        g = ground(t.target, t.nodes, _seen(home, "bedroom"), entry, bedroom, rooms=rooms)
        assert g.ranked("intrinsic")[0].id == best, said


def test_the_wall_between_two_rooms_is_the_one_they_share():
    text = "the monitor is in the bedroom, close to the wall between the bedroom and the hall"
    t = _translate(text)
    walls = [(n.direction, n.reference_object, n.second_reference_object) for n in t.nodes]
    assert walls == [("shared", "bedroom", "hallway")]  # "the wall" is that wall, not any
    # the small table near the hall wall, not the dresser against the south wall
    assert _best(text) == "bedroom_table"


def test_a_shared_wall_is_where_the_two_rooms_touch():
    from services.reasoner.room_walls import shared_wall

    bedroom, hall = WORLD.room("bedroom").bounds, WORLD.room("hallway").bounds
    assert shared_wall(bedroom, hall) == ("x", 5.0, 1.0, 8.0)
    # a room that does not touch: the side facing it
    living = WORLD.room("living_room").bounds
    assert shared_wall(bedroom, living)[:2] == ("x", 5.0)
