"""Items told apart by what lies on them: an object seen on an item makes it the one "with"
the object, and not the one a negated cue names; an object never seen tells nothing."""

from __future__ import annotations

from services.reasoner.grounding import ground
from services.reasoner.telling import telling_degree
from shared.geometry import Box
from shared.schema import ObjectPercept, Pose, TellingCue
from tests.factories import furniture

WEST = furniture("side table", id="west", x_m=1.0, y_m=2.0, size_x_m=0.5, size_y_m=0.5)
EAST = furniture("side table", id="east", x_m=4.0, y_m=2.0, size_x_m=0.5, size_y_m=0.5)
ENTRY = Pose(x_m=2.5, y_m=0.5, yaw_rad=1.5708)
ROOM = Box(0.0, 0.0, 5.0, 4.0)


def lamp_at(x: float, y: float) -> ObjectPercept:
    return ObjectPercept(name="lamp", x_m=x, y_m=y, z_m=0.8, bearing_rad=0.0, range_m=2.0)


def test_the_degree_of_an_object_on_an_item_or_not():
    lamp, with_lamp = [lamp_at(1.1, 2.05)], TellingCue(object="lamp")
    without = TellingCue(object="lamp", negated=True)
    assert telling_degree(WEST, with_lamp, lamp) == 1.0
    assert telling_degree(EAST, with_lamp, lamp) < 1.0
    assert telling_degree(WEST, without, lamp) == 0.0
    assert telling_degree(EAST, without, lamp) == 1.0
    assert telling_degree(WEST, without, []) == telling_degree(EAST, without, []) == 1.0


def test_not_the_one_with_the_lamp_is_the_other_one():
    cue = [TellingCue(object="lamp", negated=True, phrase="not the one with the lamp")]
    for lamp, best in ((lamp_at(1.1, 2.05), "east"), (lamp_at(3.9, 1.9), "west")):
        g = ground("side table", [], [WEST, EAST], ENTRY, ROOM, telling=cue, objects=[lamp])
        assert g.ranked("intrinsic")[0].id == best
        assert g.ranked("intrinsic")[1].score < 0.1 * g.ranked("intrinsic")[0].score
