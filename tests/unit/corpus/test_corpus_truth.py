"""The truth conditions the corpus is checked against, on cases worked out by hand.

The couch's seat faces south, away from the living-room door; the sofa table stands along
its back (north), the coffee table at its front (south), the end table at its east end.
"""

import copy
import math

import pytest

from scenarios.corpus import truth as T
from scenarios.corpus.records import CORPUS, preorder, read_jsonl
from shared.world import load_world
from tests.unit.corpus.corpus_checks import record_problems

W = load_world()
F = {f.id: f for f in W.furniture}
GRID = T.corpus_grid(W)
DOOR_VIEW = W.entry_pose("living_room")  # (7.9, 4.5) facing east
BED_VIEW = W.entry_pose("bedroom")  # (4.1, 6.0) facing west


def test_entry_poses_and_room_sides():
    assert (DOOR_VIEW.x_m, DOOR_VIEW.y_m, DOOR_VIEW.yaw_rad) == (7.9, 4.5, 0.0)
    assert (BED_VIEW.x_m, BED_VIEW.y_m) == (4.1, 6.0) and math.isclose(BED_VIEW.yaw_rad, math.pi)
    assert T.room_side(W, "living_room") == "right" and T.room_side(W, "bedroom") == "left"


@pytest.mark.parametrize(
    "figure,rel,ground,intrinsic,relative",
    [
        # the paper's ambiguous case: from the door the sofa table is in front of the couch
        ("sofa_table", "behind", "couch", True, False),
        ("sofa_table", "front", "couch", False, True),
        ("coffee_table", "front", "couch", True, False),
        ("coffee_table", "behind", "couch", False, True),
        # the end table at the couch's east end: its own left, beyond it from the door
        ("end_table", "left", "couch", True, False),
        ("end_table", "behind", "couch", False, True),
        # the armchair faces west, toward the door: left and right swap
        ("side_table", "right", "armchair", True, False),
        ("side_table", "left", "armchair", False, True),
    ],
)
def test_living_room_relations_in_both_frames(figure, rel, ground, intrinsic, relative):
    assert T.furniture_readings(rel, F[figure], F[ground], DOOR_VIEW) == {
        "intrinsic": intrinsic,
        "relative": relative,
    }


def test_bedroom_relations_in_both_frames():
    # the desk chair faces the desk: the desk is in its front, but beyond it from the door
    assert T.furniture_readings("front", F["desk"], F["desk_chair"], BED_VIEW) == {
        "intrinsic": True,
        "relative": False,
    }
    assert T.relative_holds("behind", F["desk"], F["desk_chair"], BED_VIEW)
    # the bed's foot faces east; its own left is north (the mug's nightstand)
    assert T.intrinsic_holds("left", F["nightstand_north"], F["bed"])
    assert T.relative_holds("right", F["nightstand_north"], F["bed"], BED_VIEW)
    assert T.relative_holds("left", F["bedroom_table"], F["bed"], BED_VIEW)
    assert not T.intrinsic_holds("left", F["bedroom_table"], F["bed"])


def test_far_apart_items_are_in_no_relation():
    assert T.box_gap(F["bookshelf"].box, F["couch"].box) > T.MAX_PROJECTIVE_GAP_M
    for rel in T.PROJECTIVE:
        assert T.furniture_readings(rel, F["bookshelf"], F["couch"], DOOR_VIEW) == {
            "intrinsic": False,
            "relative": False,
        }
    assert T.frame_free_holds("next_to", F["end_table"], F["couch"])
    assert not T.frame_free_holds("next_to", F["side_table"], F["couch"])


def test_viewer_relations_and_regions():
    assert T.viewer_holds("right", F["sofa_table"], DOOR_VIEW)  # Figure 1's "to the right side"
    assert not T.viewer_holds("left", F["sofa_table"], DOOR_VIEW)
    assert T.viewer_holds("left", F["side_table"], DOOR_VIEW)
    assert T.viewer_holds("front", F["nightstand_north"], BED_VIEW)
    lr, br = W.room("living_room"), W.room("bedroom")
    assert T.region_holds("far", F["end_table"], lr, DOOR_VIEW)
    assert not T.region_holds("far", F["sofa_table"], lr, DOOR_VIEW)
    assert T.region_holds("middle", F["sofa_table"], lr, DOOR_VIEW)
    assert T.region_holds("far_left_corner", F["side_table"], lr, DOOR_VIEW)
    assert not T.region_holds("far_left_corner", F["end_table"], lr, DOOR_VIEW)
    assert T.region_holds("far_wall", F["nightstand_north"], br, BED_VIEW)
    assert T.region_holds("right_wall", F["desk"], br, BED_VIEW)
    assert T.region_holds("near", F["bedroom_table"], br, BED_VIEW)


@pytest.mark.parametrize(
    "phrase,steps",
    [
        (
            "Take a right through the door",
            [T.Step(kind="turn", side="right"), T.Step(kind="enter")],
        ),
        (
            "go through the door on your left",
            [T.Step(kind="turn", side="left"), T.Step(kind="enter")],
        ),
        ("Walk straight down the hall", [T.Step(kind="forward")]),
        ("go forward all the way to the wall", [T.Step(kind="forward", to_wall=True)]),
        ("take a couple of steps forward", [T.Step(kind="forward", distance_m=1.0)]),
        ("walk to the middle of the room", [T.Step(kind="halfway")]),
        ("go halfway into the room", [T.Step(kind="halfway")]),  # no door is entered
        ("turn to your right", [T.Step(kind="turn", side="right")]),
        ("into the living room", [T.Step(kind="enter")]),
    ],
)
def test_move_phrases(phrase, steps):
    assert T.steps_of(phrase) == steps


@pytest.mark.parametrize("phrase", ["you'll find the fork", "turn left and right"])
def test_a_phrase_that_is_no_single_move_is_refused(phrase):
    with pytest.raises(ValueError):
        T.steps_of(phrase)


def walk(*phrases):
    return T.walk([s for p in phrases for s in T.steps_of(p)], W, GRID)


def test_the_papers_glasses_case_routes():
    for route in (
        ("walk straight", "take a right", "go forward", "turn right"),
        ("take a right through the door", "go forward", "turn right"),
    ):
        w = walk(*route)
        assert w.ok, w.reason
        assert w.rooms == ("hallway", "living_room")
        end = w.final
        assert math.isclose(end.x_m, 11.75, abs_tol=0.05) and math.isclose(
            end.y_m, 4.5, abs_tol=1e-6
        )
        assert T.goal_in_view(end, F["end_table"]) and not T.goal_in_view(end, F["side_table"])


def test_routes_that_are_false_fail():
    w = walk("go forward", "go forward")  # the end of the hall, then nowhere to go
    assert not w.ok and "blocked at once" in w.reason
    w = walk(
        "take a right through the door",
        "go halfway into the room",
        "turn right",
        "go forward to the wall",
    )
    assert not w.ok and "furniture, not a wall" in w.reason  # the sofa table stops it
    w = walk(
        "take a right through the door",
        "go halfway into the room",
        "turn right",
        "take a few steps forward",
    )
    assert not w.ok and "collision" in w.reason  # into the sofa table
    w = walk("take a right through the door", "take a left through the door")
    assert not w.ok and "no door" in w.reason
    w = walk("take a right through the door", "go forward", "turn left")
    assert w.ok and not T.goal_in_view(w.final, F["end_table"])


def test_the_grid_holds_the_outer_walls():
    # obstacles drawn on a grid whose last column is the east wall would lose that wall
    assert not GRID.free(11.9, 4.5) and not GRID.free(9.0, 7.9) and GRID.free(11.6, 4.5)


def _meaning(**kw):
    return {"kind": "furniture", "frame": "intrinsic", "viewpoint": T.pose_list(DOOR_VIEW), **kw}


def test_referents_are_every_item_the_whole_description_fits():
    behind_couch = _meaning(relation="behind", ground="couch")
    assert T.referents([behind_couch], W, "living_room") == ["sofa_table"]
    # read from the door (relative frame), "behind the couch" is beyond it: the coffee table
    # and, past the couch's east end, the end table
    assert T.referents([behind_couch], W, "living_room", "relative") == [
        "coffee_table",
        "end_table",
    ]
    # both nightstands are beside the bed: its truth conditions cannot choose
    beside_bed = _meaning(relation="next_to", ground="bed", viewpoint=T.pose_list(BED_VIEW))
    assert T.referents([beside_bed], W, "bedroom") == ["nightstand_north", "nightstand_south"]
    # a support name narrows the items; a region narrows them further
    bedside = {"kind": "support", "name": "bedside table"}
    far_wall = {
        "kind": "region",
        "region": "far_wall",
        "room": "living_room",
        "viewpoint": T.pose_list(DOOR_VIEW),
    }
    assert T.referents([{"kind": "support", "name": "desk"}], W, "bedroom") == ["desk"]
    assert set(T.referents([bedside], W, "bedroom")) == {"nightstand_north", "nightstand_south"}
    assert T.referents([far_wall], W, "living_room") == ["end_table", "side_table"]
    # moves and room names say nothing about which item: every table-like item fits
    tables = [f.id for f in W.furniture if f.room == "living_room" and f.table_like]
    assert T.referents([{"kind": "move"}], W, "living_room") == tables


# --- the record checks catch broken records ----------------------------------------------

RECORD = next(r for r in read_jsonl(CORPUS) if r["id"] == "glasses_case-how-path-older-robot")


def broken(edit):
    r = copy.deepcopy(RECORD)
    edit(r)
    return record_problems(r, W, GRID)


def test_the_sample_record_passes():
    assert record_problems(RECORD, W, GRID) == []


def test_checks_catch_a_shifted_span():
    def edit(r):
        r["gold"]["chunks"][0]["start"] += 1

    assert any("does not cut" in p for p in broken(edit))


def test_checks_catch_the_object_left_in_the_withheld_text():
    def edit(r):
        r["withheld"] = r["text"]

    assert any("names the object" in p or "no 'target'" in p for p in broken(edit))


def test_checks_catch_a_wrong_turn():
    def edit(r):
        for key in ("chunks", "withheld_chunks"):
            c = r["gold"][key][2]
            c["text"] = c["text"].replace("right", "left")
        r["text"] = r["text"].replace("turn right", "turn left")
        r["gold"]["meaning"][2]["phrase"] = "turn left"

    assert any("without the end_table" in p for p in broken(edit))


def test_checks_catch_a_false_relation():
    def edit(r):
        m = next(m for m in r["gold"]["meaning"] if m["kind"] == "furniture")
        m.update(
            relation="behind", frame="intrinsic", readings={"intrinsic": True, "relative": False}
        )

    problems = broken(edit)
    assert any("does not say behind" in p for p in problems)
    assert any("false in the intrinsic frame" in p for p in problems)


def test_checks_catch_a_wrong_room_and_nesting():
    def edit(r):
        r["gold"]["room"] = "bedroom"
        furtp = next(c for c in r["gold"]["chunks"] if c["type"] == "FURTP")
        furtp["type"] = "ORMTP"

    problems = broken(edit)
    assert any("not the scenario's" in p for p in problems)
    assert any("FURRP under ORMTP" in p for p in problems)


def test_every_path_record_names_another_item():
    for r in read_jsonl(CORPUS):
        if r["landmark"] == "path":
            assert any(c["type"] == "FURRP" for c in preorder(r["gold"]["chunks"])), r["id"]


def test_checks_catch_wrong_referents():
    def edit(r):
        r["gold"]["referents"] = [r["gold"]["furniture"]]

    assert any("the truth conditions fit" in p for p in broken(edit))
