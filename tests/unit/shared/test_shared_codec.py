"""The codec validates on decode and raises one error type naming the key and the field."""

import contextlib
import re

import msgpack
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from shared.codec import DecodeError, decode, decode_instruction, encode, to_dict
from shared.schema import (
    BY_SCHEMA,
    Chunk,
    ChunkTree,
    Instruction,
    Odometry,
    Percepts,
    Phrase,
    PlaceCue,
    SensorSnapshot,
    VelocityCommand,
)
from tests.factories import furniture, odometry, percepts

ODOM = odometry(1, 1.0, 2.0, 0.5, v_mps=0.2, w_radps=-0.1, trial="t")


def test_round_trip_nested():
    tree = ChunkTree(
        robot="r1",
        trial="t",
        text="x",
        world="two_room_home",
        chunks=[
            Chunk(
                type="FURTP",
                text="on the table",
                start=0,
                end=12,
                children=[Chunk(type="FURRP", text="behind", start=13, end=19)],
            )
        ],
    )
    assert decode(encode(tree), ChunkTree, "k") == tree
    couch = furniture(
        "couch", names=["sofa"], x_m=1, y_m=2, size_x_m=1, size_y_m=1, height_m=0.8, range_m=2
    )
    p = percepts(3, 1, 2, 0, trial="t", stamp_s=0.0, furniture=[couch])
    assert decode(encode(p), Percepts, "k") == p
    assert decode(encode(ODOM), Odometry) == ODOM


def test_every_schema_is_registered_and_versioned():
    for name, cls in BY_SCHEMA.items():
        assert re.fullmatch(r"fetch\.[A-Z][A-Za-z]+/[1-9][0-9]*", name) and name == cls.SCHEMA


@pytest.mark.parametrize(
    "payload,field,reason",
    [
        (b"\xc1garbage", "", "not msgpack"),
        (msgpack.packb([1, 2]), "", "expected a map"),
        (encode(ODOM), "schema", "expected 'fetch.VelocityCommand/1'"),
        (
            msgpack.packb(
                {
                    "schema": "fetch.VelocityCommand/1",
                    "robot": "r",
                    "trial": "t",
                    "tick": 1,
                    "v_mps": 0.1,
                }
            ),
            "w_radps",
            "missing",
        ),
        (
            msgpack.packb(
                {
                    "schema": "fetch.VelocityCommand/1",
                    "robot": "r",
                    "trial": "t",
                    "tick": "one",
                    "v_mps": 0.1,
                    "w_radps": 0.0,
                }
            ),
            "tick",
            "integer",
        ),
        (
            msgpack.packb(
                {
                    "schema": "fetch.VelocityCommand/1",
                    "robot": "r",
                    "trial": "t",
                    "tick": 1,
                    "v_mps": float("nan"),
                    "w_radps": 0.0,
                }
            ),
            "v_mps",
            "finite",
        ),
        (b"\x00" * (VelocityCommand.MAX_BYTES + 1), "", "exceeds"),
    ],
)
def test_bad_payloads_name_key_and_field(payload, field, reason):
    with pytest.raises(DecodeError) as err:
        decode(payload, VelocityCommand, "fetch/r1/cmd_vel")
    assert err.value.key == "fetch/r1/cmd_vel"
    assert err.value.field == field
    assert reason in err.value.reason


def test_nested_field_path_in_error():
    bad = to_dict(
        ChunkTree(
            robot="r",
            trial="t",
            text="x",
            world="w",
            chunks=[Chunk(type="OBTP", text="a", start=0, end=1)],
        )
    )
    bad["chunks"][0]["start"] = "zero"
    with pytest.raises(DecodeError) as err:
        decode(msgpack.packb(bad), ChunkTree, "k")
    assert err.value.field == "chunks[0].start"


def _typed_tree() -> ChunkTree:
    door = Phrase(
        head_kind="room",
        head="bedroom",
        rooms=["bedroom"],
        directions=["right"],
        side="right",
        ordinal=2,
        counted="door",
        motion=True,
        door=True,
        way_in=True,
    )
    step = Phrase(distance_m=1.0, until="", motion=True, forward=True, modifiers=["small"])
    chunks = [
        Chunk(type="ORMRP", text="second door on the right", start=0, end=24, phrase=door),
        Chunk(type="IRMRP", text="a few steps", start=26, end=37, norm="a few steps", phrase=step),
        Chunk(type="FURTP", text="on the table", start=38, end=50),  # no typed phrase
    ]
    place = [
        PlaceCue(toward="left", phrase="the left end"),
        PlaceCue(toward="", anchor="door", away=True),
    ]
    return ChunkTree(robot="r", trial="t", text="x", world="w", chunks=chunks, place=place)


def test_typed_phrases_round_trip():
    tree = _typed_tree()
    back = decode(encode(tree), ChunkTree, "k")
    assert back == tree
    assert back.chunks[0].phrase.ordinal == 2 and back.chunks[1].phrase.distance_m == 1.0
    assert back.chunks[1].phrase.ordinal is None and back.chunks[2].phrase is None
    assert back.place[1].anchor == "door" and back.place[1].away
    assert ChunkTree.SCHEMA == "fetch.ChunkTree/8"


@pytest.mark.parametrize(
    ("field", "value", "reason"),
    [
        ("ordinal", "second", "expected an integer"),
        ("distance_m", "far", "expected a number"),
        ("directions", "right", "expected a list"),
    ],
)
def test_a_malformed_typed_phrase_names_its_field(field, value, reason):
    bad = to_dict(_typed_tree())
    bad["chunks"][0]["phrase"][field] = value
    with pytest.raises(DecodeError) as err:
        decode(msgpack.packb(bad), ChunkTree, "k")
    assert err.value.field == f"chunks[0].phrase.{field}"
    assert reason in err.value.reason


def test_instruction_accepts_plain_text_and_msgpack():
    plain = decode_instruction(b"the mug's on the night stand", "r1", "k")
    assert plain.text == "the mug's on the night stand" and plain.robot == "r1"
    full = Instruction(robot="r1", trial="t9", text="go", scenario="mug", mode="verified")
    assert decode_instruction(encode(full), "r1", "k") == full
    for bad in (
        b"\xff\xfe\xfd",
        b"   ",
        b"ab\x00cd",
        encode(ODOM),
        b"x" * (Instruction.MAX_BYTES + 1),
    ):
        with pytest.raises(DecodeError):
            decode_instruction(bad, "r1", "k")


@settings(max_examples=300, deadline=None)
@given(st.binary(max_size=512))
def test_decode_never_raises_anything_but_decode_error(data):
    for cls in (Odometry, ChunkTree, SensorSnapshot):
        with contextlib.suppress(DecodeError):
            decode(data, cls, "k")
    with contextlib.suppress(DecodeError):
        decode_instruction(data, "r", "k")
