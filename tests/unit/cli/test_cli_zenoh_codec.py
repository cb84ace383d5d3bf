"""The zenoh CLI's msgpack codec (services/cli/zenoh_codec.py) and the codec's decode_any."""

from __future__ import annotations

import json

import msgpack
import pytest

from services.cli.zenoh_codec import decode_to_text, encode_from_text, message_from_json
from shared.codec import decode, decode_any, encode
from shared.errors import DecodeError
from shared.schema import Instruction, SensorSnapshot, Status, TrialEnd
from tests.factories import odometry


def test_decode_any_picks_the_type_its_schema_names():
    odom = odometry()
    assert decode_any(encode(odom), "fetch/robot1/odom") == odom
    end = TrialEnd(robot="r", trial="t", status=Status.SUCCEEDED, message="ok")
    assert decode_any(encode(end)) == end


@pytest.mark.parametrize(
    "payload, field",
    [
        (b"\xc1", ""),  # not msgpack
        (msgpack.packb([1, 2]), "schema"),  # not a map
        (msgpack.packb({"schema": "fetch.Nope/1"}), "schema"),
        (msgpack.packb({"schema": "fetch.Odometry/1", "robot": "r"}), "trial"),
    ],
)
def test_decode_any_refuses_what_is_not_a_message(payload, field):
    with pytest.raises(DecodeError) as err:
        decode_any(payload, "fetch/r/odom")
    assert err.value.field == field and err.value.key == "fetch/r/odom"


def test_the_decoder_prints_a_message_as_one_json_line():
    snap = SensorSnapshot(
        robot="robot1",
        trial="t1",
        status=Status.SUCCEEDED,
        message="mug in view",
        x_m=1.0,
        y_m=2.0,
        yaw_rad=0.5,
        target_object="mug",
        furniture_in_view=["nightstand_north"],
        objects_in_view=["mug"],
        success=True,
        png=b"\x89PNG" + bytes(96),
    )
    text = decode_to_text("fetch/robot1/trial/snapshot", encode(snap))
    assert "\n" not in text
    data = json.loads(text)
    assert data["schema"] == SensorSnapshot.SCHEMA and data["status"] == "succeeded"
    assert data["objects_in_view"] == ["mug"] and data["png"] == "<100 bytes>"


def test_the_decoder_reads_plain_text_instructions_and_names_bad_payloads():
    text = decode_to_text("fetch/robot1/instruction", b"the mug, on the nightstand")
    assert json.loads(text)["text"] == "the mug, on the nightstand"
    bad = json.loads(decode_to_text("fetch/robot1/odom", b"hello"))
    assert "not msgpack" in bad["undecodable"] and bad["size_bytes"] == 5


def test_the_encoder_builds_a_typed_message_from_json():
    payload = message_from_json(
        "fetch/robot2/instruction", '{"text": "the fork", "scenario": "fork", "mode": "verified"}'
    )
    ins = decode(payload, Instruction, "k")
    assert (ins.robot, ins.trial, ins.scenario, ins.mode) == ("robot2", "", "fork", "verified")
    end = message_from_json(
        "fetch/robot1/trial/end",
        '{"schema": "fetch.TrialEnd/1", "trial": "t", "status": "aborted", "message": "stop"}',
    )
    assert decode(end, TrialEnd, "k").status == Status.ABORTED


@pytest.mark.parametrize(
    "value, words",
    [
        ("the fork", "not JSON"),
        ("[1]", "JSON object"),
        ('{"text": 3}', "field 'text'"),
        ('{"schema": "fetch.Nope/1"}', "give a 'schema'"),
    ],
)
def test_the_encoder_stops_with_one_line_on_a_bad_value(value, words):
    with pytest.raises(SystemExit) as stop:
        encode_from_text("fetch/robot1/instruction", value)
    assert words in str(stop.value.code) and "\n" not in str(stop.value.code)
