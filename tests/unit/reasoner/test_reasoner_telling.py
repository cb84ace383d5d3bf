"""Items told apart by what lies on them: an object seen on an item makes it the one "with"
the object, and not the one a negated cue names; an object never seen tells nothing. A
query carrying more cues than the reasoner takes, or an object off the home's map, is
refused."""

from __future__ import annotations

import pytest

from services.reasoner.grounding import ground
from services.reasoner.node import MAX_PLACE_CUES, ReasonerNode
from services.reasoner.telling import telling_degree
from shared.errors import OutOfBounds
from shared.geometry import Box
from shared.schema import ObjectPercept, PlaceCue, Pose, TellingCue
from shared.worlds import Worlds
from tests.factories import furniture, grounding_query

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


def test_a_query_with_too_many_cues_or_an_object_off_the_map_is_refused():
    node = ReasonerNode(Worlds())
    many = [TellingCue(object="lamp")] * (MAX_PLACE_CUES + 1)
    with pytest.raises(OutOfBounds, match="telling"):
        node.answer_ground(grounding_query(telling=many))
    with pytest.raises(OutOfBounds, match="place"):
        node.answer_ground(grounding_query(place=[PlaceCue(toward="left")] * (MAX_PLACE_CUES + 1)))
    with pytest.raises(OutOfBounds, match="objects"):
        node.answer_ground(grounding_query(objects=[lamp_at(500.0, 2.0)]))
    assert node.answer_ground(grounding_query(objects=[lamp_at(1.0, 2.0)])).status == "ok"
