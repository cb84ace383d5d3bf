"""Chunk trees to room, object and RDT chain (paper section III.D)."""

import pytest

from services.parser.chunker import chunk_text
from services.parser.vocabulary import Names
from services.reasoner.translator import Translator
from shared.schema import Chunk, Status
from tests.unit.reasoner.translating import PAPER_HOME, translate

WORLD = PAPER_HOME
NAMES = Names.from_world(WORLD)
T = Translator(WORLD)


def test_figure_1():
    t = translate(
        "the fork is in the living room on the right on the table to the right side "
        "behind the couch"
    )
    assert (t.status, t.room, t.object, t.instruction_kind) == (
        Status.RUNNING,
        "living_room",
        "fork",
        "static",
    )
    first = t.nodes[0]
    assert (first.reference, first.direction, first.target) == ("ROBOT", "right", "table")
    second = t.nodes[1]
    assert (second.reference, second.direction, second.reference_object) == (
        "FURNITURE",
        "back",
        "couch",
    )
    assert "FURRP: behind the couch" in t.sources and first.phrase == "to the right side"


def test_dynamic_room_from_the_side_of_its_door():
    t = translate(
        "Walk straight and take a right. Go forward and turn right and you'll find the glasses case"
    )
    assert (t.room, t.object, t.instruction_kind) == ("living_room", "glasses case", "dynamic")
    assert [(n.reference, n.direction) for n in t.nodes] == [("NONE", "front"), ("NONE", "right")]
    left = translate("Go forward, turn left, go straight, and you'll find the target.")
    assert left.room == "bedroom" and left.object == ""


def test_room_inferred_from_furniture_only_one_room_has():
    t = translate("the mug is on the nightstand by the head of the bed")
    assert t.room == "bedroom" and t.nodes[0].reference_object == "bed"
    assert t.nodes[0].direction == "head"  # the end opposite its foot (a bed's front)


@pytest.mark.parametrize(
    "phrase,direction",
    [
        ("in front of the couch", "front"),
        ("behind the couch", "back"),
        ("in back of the couch", "back"),
        ("next to the couch", "side"),
        ("beside the couch", "side"),
        ("across from the couch", "front"),
        ("to the left of the couch", "left"),
        ("to the right of the couch", "right"),
    ],
)
def test_furniture_relations_from_the_dictionary(phrase, direction):
    t = translate(f"the glasses case is in the living room on the table {phrase}")
    assert t.nodes[-1].direction == direction and t.nodes[-1].reference_object == "couch"


def test_between_two_references():
    t = translate("the monitor is in the bedroom on the table between the bed and the dresser")
    n = t.nodes[-1]
    assert (n.direction, n.reference_object, n.second_reference_object) == (
        "between",
        "bed",
        "dresser",
    )


def test_impossible_reference_is_a_status_not_an_exception():
    t = translate("the fork is in the bedroom on the table behind the couch")
    assert t.status == Status.UNGROUNDED and "couch" in t.message
    t = translate("the mug is on the table")
    assert t.status == Status.UNGROUNDED and "room" in t.message


def test_empty_and_unknown_chunks():
    assert T.translate([]).status == Status.UNPARSEABLE
    weird = T.translate([Chunk(type="IRMRP", text="zzz", start=0, end=3)])
    assert weird.status == Status.UNGROUNDED


def test_side_wall_is_a_wall_reference_on_either_side():
    t = translate("the laptop is in the bedroom on the table against the side wall")
    assert [(n.reference, n.direction) for n in t.nodes] == [("WALL", "side")]


@pytest.mark.parametrize(
    "text,room",
    [
        (
            "take the first door on the right, the fork is on the table behind the couch",
            "living_room",
        ),
        ("go past the first door and take the next one, the mug is on the nightstand", "bedroom"),
        ("take the second door, the laptop is on the desk", "bedroom"),
    ],
)
def test_doors_counted_along_the_way(text, room):
    t = translate(text)
    assert t.status == "running" and t.room == room, t.message


def test_phrases_read_loosely_or_ignored_are_noted():
    t = translate("the mug is in the bedroom on the table kitty-corner from the bed")
    assert t.status == Status.RUNNING
    assert t.nodes[-1].direction == "side" and t.nodes[-1].reference_object == "bed"
    assert any("relation not in the dictionary" in n for n in t.notes)
    assert "read as near" in t.message and t.chain("r", "t").notes == t.notes
    # a chunk the dictionary cannot read at all is ignored, and said so
    weird = T.translate(
        [
            Chunk(type="ORMTP", text="the bedroom", start=0, end=11),
            Chunk(type="IRMRP", text="zzz", start=12, end=15),
        ]
    )
    assert weird.status == Status.RUNNING and weird.notes == ["'zzz' not understood: ignored"]
    assert translate("The fork is in the living room on the table behind the couch.").notes == []


def test_in_the_corner_is_any_corner_of_the_room():
    t = translate("the statue is in the living room on the table in the corner")
    assert [(n.reference, n.direction) for n in t.nodes] == [("ROOM", "corner")]
    assert t.notes == []
    named = translate("the statue is in the living room in the back left corner")
    assert [(n.reference, n.direction) for n in named.nodes] == [("ROOM", "back"), ("ROOM", "left")]


@pytest.mark.parametrize(
    "phrase,metres",
    [
        ("go forward about three meters", 3.0),
        ("walk 2 m", 2.0),
        ("take five steps forward", 3.0),
        ("walk two feet", 0.6),
        ("go 1.5 metres ahead", 1.5),
        ("step in", 1.0),
        ("take a step forward", 1.0),
        ("go forward", -1.0),
    ],
)
def test_counted_and_short_distances(phrase, metres):
    assert _step(phrase)[0] == pytest.approx(metres)


def _step(phrase: str) -> tuple[float, str]:
    """(metres, until) of a step's typed phrase; -1 when the words give no length."""
    p = T.reader.read(phrase, "IRMRP")
    return (-1.0 if p.distance_m is None else p.distance_m), p.until


def test_a_negated_region_and_a_negated_relation_are_denied():
    t = T.translate(
        [
            Chunk(type="ORMTP", text="the bedroom", start=0, end=11),
            Chunk(type="IRMRP", text="not against the wall", start=12, end=33),
            Chunk(type="FURRP", text="not by the bed", start=34, end=48),
        ]
    )
    assert t.status == Status.RUNNING
    assert [(n.reference, n.direction, n.negated) for n in t.nodes] == [
        ("WALL", "any", True),
        ("FURNITURE", "side", True),  # away from the bed
    ]
    assert [n for n in t.notes if "negated" in n] == [
        "'not against the wall' is negated: read as away from it",
        "'not by the bed' is negated: read as away from it",
    ]
    near = translate("the mug is in the bedroom on the table not far from the bed")
    assert [(n.reference, n.direction, n.reference_object) for n in near.nodes] == [
        ("FURNITURE", "side", "bed")
    ]


def test_a_move_toward_furniture_names_its_landmark():
    t = translate("go in the bedroom and walk towards the dresser, the mug is on the table")
    assert [(n.reference, n.direction, n.reference_object) for n in t.nodes] == [
        ("NONE", "toward", "dresser")
    ]
    t = translate("go into the living room, head over to the couch and turn left")
    assert [(n.direction, n.reference_object) for n in t.nodes] == [
        ("toward", "couch"),
        ("left", ""),
    ]
    # a landmark the room does not have is a clear status
    t = translate("go in the bedroom and walk towards the couch, the mug is on the table")
    assert t.status == Status.UNGROUNDED and "couch" in t.message


def test_stepping_in_is_the_entering_itself():
    t = translate("go into the bedroom, step in and turn left, the mug is ahead of you")
    assert [(n.reference, n.direction) for n in t.nodes][:1] == [("NONE", "left")]


@pytest.mark.parametrize(
    "text,relation",
    [
        ("you'll see the bed, the mug is on the little table next to it", ("side", "bed")),
        ("there's a couch and the fork is on the table right behind it", ("back", "couch")),
        (
            "walk over to the sofa, the glasses case is on the little table on its left-hand side",
            ("left", "sofa"),
        ),
    ],
)
def test_it_is_the_furniture_named_before(text, relation):
    t = translate("in the living room " + text if "sofa" in text or "couch" in text else text)
    furniture = [(n.direction, n.reference_object) for n in t.nodes if n.reference == "FURNITURE"]
    assert furniture == [relation]
    # an item only introduced ("there's a couch", "you'll see the bed") is no relation
    assert not any("read as near" in n for n in t.notes)


@pytest.mark.parametrize(
    "phrase,metres,until",
    [
        ("keep going straight a few meters", 2.5, ""),
        ("walk about halfway across the room", -1.0, "middle"),
        ("go over to the far side of the room", -1.0, "wall"),
        # a step to any wall, named as the speaker likes
        ("walk straight over to the opposite wall", -1.0, "wall"),
        ("keep on till you reach the window wall", -1.0, "wall"),
        ("go on along the wall", -1.0, ""),  # along it: no end
    ],
)
def test_vague_and_room_scale_distances(phrase, metres, until):
    assert _step(phrase) == (pytest.approx(metres), until)


@pytest.mark.parametrize(
    "text,frame",
    [
        ("the mug is on the nightstand to the right of the bed as you're facing it", "relative"),
        ("the mug is on the nightstand to the right of the bed from the door", "relative"),
        (
            "the mug is on the nightstand to the right of the bed if you were lying in it",
            "intrinsic",
        ),
    ],
)
def test_a_frame_stated_in_words_outside_the_chunks(text, frame):
    r = chunk_text(text, NAMES)
    t = T.translate(r.chunks, text)
    node = next(n for n in t.nodes if n.reference == "FURNITURE")
    assert (node.direction, node.frame) == ("right", frame)


def test_with_no_frame_stated_a_beds_right_is_its_right_as_seen_from_its_foot():
    text = "the mug is on the nightstand to the right of the bed"
    t = T.translate(chunk_text(text, NAMES).chunks, text)
    node = next(n for n in t.nodes if n.reference == "FURNITURE")
    assert (node.direction, node.frame) == ("left", "intrinsic")  # the bed's own left


def test_head_right_is_a_turn():
    t = translate("go into the bedroom, head right and you'll see the mug ahead of you")
    assert [(n.reference, n.direction) for n in t.nodes][0] == ("NONE", "right")


def test_a_relation_seen_from_another_item():
    t = translate("the mug is on the nightstand on the other side of the bed from the dresser")
    assert [(n.direction, n.reference_object, n.frame, n.viewer_object) for n in t.nodes] == [
        ("back", "bed", "relative", "dresser")
    ]
    assert any("seen from there" in n for n in t.notes)


def test_by_the_door_is_the_rooms_near_side():
    t = translate("the monitor is in the bedroom on the table by the door")
    assert [(n.reference, n.direction) for n in t.nodes] == [("ROOM", "front")]


def test_the_back_of_an_item_is_its_own_back():
    named_part = translate(
        "the fork is in the living room on the table along the back of the couch"
    )
    projective = translate("the fork is in the living room on the table in back of the couch")
    assert [(n.direction, n.frame) for n in named_part.nodes] == [("back", "intrinsic")]
    assert [(n.direction, n.frame) for n in projective.nodes] == [("back", "")]


def test_terse_door_phrases_and_doors_that_do_not_exist():
    # a door named anywhere gives the room's side; "past the first door" when there is no
    # second on that side: the first (noted in the message)
    assert translate("Hall, first door right. The fork's on the table.").room == "living_room"
    t = translate("go past the first door on the right, the fork is on the table")
    assert t.room == "living_room" and "no door 2" in t.message


def test_head_for_is_a_move_toward():
    t = translate("go in the living room and head for the couch, the fork is on the table")
    assert [(n.direction, n.reference_object) for n in t.nodes] == [("toward", "couch")]


def test_a_viewer_imagined_in_a_seat():
    text = "in the living room, if you sat in the armchair it would be on the little table on"
    text += " your right"
    chunks = [
        Chunk(type="ORMTP", text="the living room", start=3, end=18),
        Chunk(type="FURRP", text="in the armchair", start=33, end=48),
        Chunk(type="FURTP", text="on the little table", start=61, end=80),
        Chunk(type="IRMRP", text="on your right", start=81, end=94),
    ]
    t = T.translate(chunks, text)
    assert t.target == "little table"
    assert [(n.reference, n.direction, n.reference_object, n.frame) for n in t.nodes] == [
        ("FURNITURE", "right", "armchair", "intrinsic")
    ]
    # without the imagined seat, "your right" is the robot's
    plain = T.translate(chunks, "in the living room it's on the little table on your right")
    assert [(n.reference, n.direction) for n in plain.nodes if n.chunk_type == "IRMRP"] == [
        ("ROBOT", "right")
    ]


def test_halfway_to_a_wall_and_beside_the_middle():
    t = translate("the mug is in the bedroom on the table halfway to the end wall")
    assert [(n.reference, n.direction) for n in t.nodes] == [("ROOM", "middle")]
    t = translate("the mug is in the bedroom on the table to the right of the middle")
    assert [(n.reference, n.direction) for n in t.nodes] == [("ROOM", "right")]


def test_going_through_that_door_is_the_entering_and_a_room_told_by_its_furniture():
    t = translate("there's a door on the right, go through that and the fork is ahead of you")
    assert t.room == "living_room" and not [n for n in t.nodes if n.reference == "NONE"]
    t = translate("go in the room with the tv. the statue is on the small table by the big chair")
    assert t.room == "living_room"
    assert [(n.direction, n.reference_object) for n in t.nodes] == [("side", "chair")]


def test_the_far_end_of_an_item_and_across_from_the_door():
    t = translate("the glasses case is in the living room on the table at the far end of the couch")
    assert [(n.direction, n.reference_object) for n in t.nodes] == [("far_end", "couch")]
    t = translate("the mug is in the bedroom on the table across from the door")
    assert [(n.reference, n.direction) for n in t.nodes] == [("ROOM", "back")]
    assert t.nodes[0].frame == ""  # "from the door" here is a place, not a viewpoint
    # a door counted or sided is the way in, not a region
    t = translate("the mug is in the bedroom, it's the only door on the left, on the table")
    assert t.nodes == [] and t.notes == []
