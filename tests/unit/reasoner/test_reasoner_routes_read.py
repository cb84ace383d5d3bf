"""Routes read from chunk trees: the room a route goes into, guidance that is not where the
object is, the turn in at a counted door, the first step counted from the door, a room the
home lacks, and the support named again."""

import pytest

from shared.schema import Status
from tests.unit.reasoner.translating import translate


@pytest.mark.parametrize(
    "text,room",
    [
        # the side nearest the word "door", not the first direction of the phrase
        (
            "Go straight up the hallway until there's a door on your right. The fork is ahead.",
            "living_room",
        ),
        ("go straight until you can turn left through a door, the mug is on the table", "bedroom"),
        # no door phrase: the first side said before going in
        ("straight up the hall, on your left, go in, and the mug's on the table", "bedroom"),
        # turned around at the end of the hall, "on your right" is the bedroom's side
        (
            "go to the end of the hall and turn around, the door is ahead on your right, go"
            " through it, the mug is on the table",
            "bedroom",
        ),
    ],
)
def test_the_room_a_route_goes_into(text, room):
    assert translate(text).room == room


def test_walking_guidance_is_not_where_the_object_is():
    t = translate(
        "go into the bedroom, walk straight across, keeping the bed on your left, until you"
        " reach the wall, turn left and the mug is on the nightstand next to the head of the bed"
    )
    assert [(n.reference, n.direction, n.frame) for n in t.nodes if n.reference != "NONE"] == [
        ("FURNITURE", "head", ""),  # a named part beats "next to"
        # the walk keeps the bed on its left: it passes on the bed's right, as the walker
        # sees it, and leads there
        ("FURNITURE", "right", "relative"),
    ]
    assert any("how to walk" in n for n in t.notes)


def test_the_turn_in_at_a_counted_door_is_not_a_move_inside():
    t = translate(
        "go up the hall past the first door and take the second one, on your left, walk in"
        " three metres and the laptop is straight ahead"
    )
    assert t.room == "bedroom"
    assert [(n.reference, n.direction) for n in t.nodes][0] == ("NONE", "front")


def test_a_counted_first_step_counts_from_the_door():
    from shared.world import ENTRY_DEPTH_M

    t = translate(
        "take the door on the right, walk on about three metres, the fork is on your right"
    )
    assert t.nodes[0].distance_m == pytest.approx(3.0 - ENTRY_DEPTH_M)
    # a vague nudge ("a few steps") is from where the robot stands; later steps are as said
    t = translate("take the door on the right, go a few steps, turn right, walk two metres")
    assert [n.distance_m for n in t.nodes if n.direction == "front"] == [1.0, 2.0]


def test_a_room_this_home_lacks_is_said():
    t = translate("the fork is in the kitchen on the counter")
    assert t.status == Status.UNGROUNDED
    assert t.message.startswith("this home has no kitchen") and "living room" in t.message


def test_the_support_named_again_is_no_relation():
    t = translate("the mug is in the bedroom on the table. it's in middle of table")
    assert [n for n in t.nodes if n.reference == "FURNITURE"] == []
    assert "'in middle of table' names the support again: no relation" in t.notes
