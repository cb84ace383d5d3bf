"""Grounding in both reference frames, with perfect perception of a room's furniture."""

import math

import pytest

from services.experiment.grounding_eval import percepts_of
from services.reasoner.grounding import ground
from services.reasoner.relations import hof_degree
from shared.geometry import Box
from shared.grounding import candidate_order, from_reply, to_reply
from shared.schema import Pose, RdtNode
from shared.world import load_world

WORLD = load_world()
ENTRY = Pose(x_m=7.9, y_m=4.5, yaw_rad=0.0)  # just inside the living-room door, facing east


LIVING = percepts_of(WORLD, "living_room")  # perfect perception of the room
ROOM = WORLD.room("living_room")


def rank(direction, ref="couch", target="table", nodes=None):
    nodes = nodes or [
        RdtNode(reference="FURNITURE", direction=direction, target=target, reference_object=ref)
    ]
    return ground(target, nodes, LIVING, ENTRY, ROOM.bounds)


def test_hof_degree_directions():
    ref = Box(0, 0, 1, 1)
    east, north = Box(2, 0, 3, 1), Box(0, 2, 1, 3)
    assert hof_degree(east, ref, 0.0) > 0.9 and hof_degree(east, ref, math.pi) == 0.0
    assert hof_degree(north, ref, math.pi / 2) > 0.9
    assert hof_degree(north, ref, 0.0) < 0.1


def test_in_front_of_the_couch_is_frame_ambiguous_seen_from_the_door():
    g = rank("front")
    assert g.ranked("intrinsic")[0].id == "coffee_table"  # the seating side (south)
    assert g.ranked("relative")[0].id == "sofa_table"  # the side facing the robot
    assert g.ambiguous and g.frame_sensitive


def test_behind_the_couch_figure_1_intrinsic():
    g = rank("back")
    assert g.ranked("intrinsic")[0].id == "sofa_table"
    assert g.ambiguous  # from the door, "behind" in the relative frame is the far side


def test_next_to_does_not_depend_on_the_frame():
    g = rank("side")
    assert g.ranked("intrinsic")[0].id == g.ranked("relative")[0].id == "end_table"
    assert not g.ambiguous and not g.frame_sensitive


def test_a_description_that_fits_two_items_is_a_tie():
    bedroom = percepts_of(WORLD, "bedroom")
    door = Pose(x_m=4.1, y_m=6.0, yaw_rad=math.pi)
    beside_bed = [
        RdtNode(reference="FURNITURE", direction="side", target="table", reference_object="bed")
    ]
    g = ground("table", beside_bed, bedroom, door, WORLD.room("bedroom").bounds)
    assert set(g.tied()) == {"nightstand_north", "nightstand_south"}
    assert "fits about equally" in to_reply(g, "r", "t", 0.0).message
    # a relation that picks one item is no tie
    assert rank("side").tied() == ["end_table"]


def test_robot_and_room_references():
    right = ground(
        "table",
        [RdtNode(reference="ROBOT", direction="right", target="table")],
        LIVING,
        ENTRY,
        ROOM.bounds,
    )
    top = right.ranked("intrinsic")[0].id
    f = WORLD.furniture_by_id(top)
    assert f.center_m[1] < ENTRY.y_m  # south = the robot's right when facing east
    back = ground(
        "table",
        [RdtNode(reference="ROOM", direction="back", target="table")],
        LIVING,
        ENTRY,
        ROOM.bounds,
    )
    assert back.ranked("intrinsic")[0].id in ("end_table", "side_table")  # the far side


def test_unseen_reference_and_named_target():
    no_couch = [p for p in LIVING if p.id != "couch"]
    g = ground(
        "table",
        [
            RdtNode(
                reference="FURNITURE", direction="back", target="table", reference_object="couch"
            )
        ],
        no_couch,
        ENTRY,
        ROOM.bounds,
    )
    assert not g.references_seen
    named = rank("side", ref="armchair", target="side table")
    assert named.ranked("intrinsic")[0].id == "side_table" and named.ranked("intrinsic")[0].named


def test_candidate_order_per_mode():
    g = rank("front")
    pos = {p.id: (p.center_x_m, p.center_y_m) for p in LIVING}
    paper = candidate_order(g, "paper", ENTRY, pos)
    assert [c.id for c in paper] == ["coffee_table"]  # the paper's robot: intrinsic only
    verified = [c.id for c in candidate_order(g, "verified", ENTRY, pos)]
    assert verified[:2] == ["sofa_table", "coffee_table"]  # both frames, nearer first
    assert set(verified) == {p.id for p in LIVING if p.table_like}


def test_tied_candidates_are_visited_nearest_first():
    bedroom = percepts_of(WORLD, "bedroom")
    door = Pose(x_m=4.1, y_m=6.0, yaw_rad=math.pi)
    far_wall = [RdtNode(reference="WALL", direction="back", target="table")]
    g = ground("table", far_wall, bedroom, door, WORLD.room("bedroom").bounds)
    assert set(g.tied()) == {"nightstand_north", "nightstand_south"}
    pos = {p.id: (p.center_x_m, p.center_y_m) for p in bedroom}
    for mode in ("paper", "verified"):
        assert candidate_order(g, mode, door, pos)[0].id == "nightstand_north"  # the nearer
    away = Pose(x_m=1.0, y_m=1.8, yaw_rad=math.pi / 2)  # standing by the south nightstand
    assert candidate_order(g, "paper", away, pos)[0].id == "nightstand_south"


def test_wire_form_round_trip():
    g = rank("front")
    back = from_reply(to_reply(g, "r1", "t", 0.0))
    assert back.ambiguous == g.ambiguous
    for frame in ("intrinsic", "relative"):
        assert [c.id for c in back.ranked(frame)] == [c.id for c in g.ranked(frame)]
        assert [c.score for c in back.ranked(frame)] == pytest.approx(
            [c.score for c in g.ranked(frame)]
        )


def test_in_the_corner_prefers_items_in_a_corner():
    corner = [RdtNode(reference="ROOM", direction="corner", target="table")]
    g = ground("table", corner, LIVING, ENTRY, ROOM.bounds)
    # the side table stands in the far left (north-east) corner; the sofa table mid-room
    scores = {c.id: c.score for c in g.ranked("intrinsic")}
    assert g.ranked("intrinsic")[0].id == "side_table"
    assert scores["side_table"] > 2 * scores["sofa_table"]


def test_not_the_one_in_the_corner_prefers_items_out_of_it():
    denied = [RdtNode(reference="ROOM", direction="corner", target="table", negated=True)]
    g = ground("table", denied, LIVING, ENTRY, ROOM.bounds)
    scores = {c.id: c.score for c in g.ranked("intrinsic")}
    assert scores["sofa_table"] > 2 * scores["side_table"]
    assert any(r.startswith("not corner") for r in g.ranked("intrinsic")[0].reasons)
    # an unseen place in the corner promises less than one mid-room
    side = next(f for f in LIVING if f.id == "side_table")
    sofa = next(f for f in LIVING if f.id == "sofa_table")
    probes = [[side.center_x_m, side.center_y_m], [sofa.center_x_m, sofa.center_y_m]]
    low = ground("table", denied, [], ENTRY, ROOM.bounds, probes=probes)
    assert low.probe_scores[1] > 2 * low.probe_scores[0]


def test_against_the_wall_is_any_wall():
    wall = [RdtNode(reference="WALL", direction="any", target="table")]
    g = ground("table", wall, LIVING, ENTRY, ROOM.bounds)
    order = [c.id for c in g.ranked("intrinsic")]
    # the side and end tables stand by the east wall; the coffee and sofa tables mid-room
    assert set(order[:2]) == {"side_table", "end_table"}


def test_a_stated_frame_settles_the_ambiguity():
    front = RdtNode(
        reference="FURNITURE", direction="front", target="table", reference_object="couch"
    )
    g = ground("table", [front], LIVING, ENTRY, ROOM.bounds)
    assert g.ambiguous
    for frame, top in (("intrinsic", "coffee_table"), ("relative", "sofa_table")):
        stated = RdtNode(
            reference="FURNITURE",
            direction="front",
            target="table",
            reference_object="couch",
            frame=frame,
        )
        g = ground("table", [stated], LIVING, ENTRY, ROOM.bounds)
        assert not g.ambiguous
        assert g.ranked("intrinsic")[0].id == g.ranked("relative")[0].id == top


def test_the_far_side_of_the_bed_from_the_dresser():
    bedroom = percepts_of(WORLD, "bedroom")
    door = Pose(x_m=4.1, y_m=6.0, yaw_rad=math.pi)
    node = RdtNode(
        reference="FURNITURE",
        direction="back",
        target="nightstand",
        reference_object="bed",
        frame="relative",
        viewer_object="dresser",
    )
    g = ground("nightstand", [node], bedroom, door, WORLD.room("bedroom").bounds)
    assert g.ranked("intrinsic")[0].id == "nightstand_north"  # the dresser is to the south
    # until the dresser is seen the relation cannot be judged
    unseen = [f for f in bedroom if f.id != "dresser"]
    g = ground("nightstand", [node], unseen, door, WORLD.room("bedroom").bounds)
    assert not g.references_seen


def test_the_far_end_of_the_couch_seen_from_the_door():
    far = RdtNode(
        reference="FURNITURE", direction="far_end", target="table", reference_object="couch"
    )
    near = RdtNode(
        reference="FURNITURE", direction="near_end", target="table", reference_object="couch"
    )
    # from the door (west) the couch's far end is its east end: the end table
    assert (
        ground("table", [far], LIVING, ENTRY, ROOM.bounds).ranked("intrinsic")[0].id == "end_table"
    )
    g = ground("table", [near], LIVING, ENTRY, ROOM.bounds)
    assert g.ranked("intrinsic")[0].id != "end_table" and not g.frame_sensitive


def test_grounding_past_its_deadline_gives_up_rather_than_answer_late():
    import time

    from shared.errors import GroundingRefused

    nodes = [RdtNode(reference="FURNITURE", direction="behind", target="table",
                     reference_object="couch")]  # fmt: skip
    assert ground("table", nodes, LIVING, ENTRY, ROOM.bounds, deadline=time.monotonic() + 60)
    with pytest.raises(GroundingRefused, match="deadline"):
        ground("table", nodes, LIVING, ENTRY, ROOM.bounds, deadline=time.monotonic() - 1.0)


def test_the_other_one_of_the_targets_kind_is_seen_only_once_two_are():
    from tests.factories import furniture

    node = RdtNode(
        reference="FURNITURE", direction="side", target="counter", reference_object="counter"
    )
    one = [furniture("counter", id="counter_1", x_m=1.0, y_m=1.0, size_x_m=1.2, size_y_m=0.6)]
    two = one + [furniture("counter", id="counter_2", x_m=2.3, y_m=1.0, size_x_m=1.2, size_y_m=0.6)]
    room = Box(0.0, 0.0, 4.0, 4.0)
    # "next to the other counter": one counter seen cannot be both the target and its reference
    assert not ground("counter", [node], one, ENTRY, room).references_seen
    assert ground("counter", [node], two, ENTRY, room).references_seen
