"""Parser, reasoner and planner over a real router: bad input on every input key gives an
error event, the service stays alive, and the next valid message is handled."""

from __future__ import annotations

import itertools

import msgpack
import pytest
import zenoh
from conftest import Collector, alive_services, start_process, stop_process, wait_for

from shared import keys
from shared.codec import decode, encode
from shared.schema import Chunk, ChunkTree, ErrorEvent, Percepts, RdtChain, RdtNode, TrialStart

SERVICES = ("parser", "reasoner", "planner")
_robots = itertools.count()

BLOCK = zenoh.CongestionControl.BLOCK  # never let a test's own input be dropped


@pytest.fixture(scope="module")
def services(router, tmp_path_factory):
    logs = tmp_path_factory.mktemp("logs")
    procs = {
        n: start_process(
            ["-m", f"services.{n}", "--router", router, *EXTRA.get(n, [])], logs / f"{n}.log"
        )
        for n in SERVICES
    }
    from shared.bus import open_client

    probe = open_client(router=router)
    try:
        assert wait_for(lambda: set(SERVICES) <= alive_services(probe), timeout=30), {
            n: (logs / f"{n}.log").read_text() for n in SERVICES
        }
    finally:
        probe.close()
    yield procs
    for n, p in procs.items():
        assert stop_process(p) == 0, (logs / f"{n}.log").read_text()


def robot() -> str:
    return f"badin{next(_robots)}"


def fig1_tree(r: str, trial: str) -> ChunkTree:
    return ChunkTree(
        robot=r,
        trial=trial,
        text="the fork is in the living room",
        world="two_room_home",
        chunks=[
            Chunk(type="OBTP", text="the fork is in", start=0, end=14),
            Chunk(type="ORMTP", text="the living room", start=15, end=30),
        ],
    )


EXTRA = {"parser": ["--scenario", "fork"]}  # plain text runs the mesh's scenario


def percepts(r: str, trial: str, tick: int = 0) -> Percepts:
    return Percepts(
        robot=r,
        trial=trial,
        tick=tick,
        x_m=6.0,
        y_m=0.6,
        yaw_rad=1.5707963,
        furniture=[],
        objects=[],
    )


def chain(r: str, trial: str) -> RdtChain:
    return RdtChain(
        robot=r,
        trial=trial,
        status="running",
        message="",
        room="living_room",
        object="",
        instruction_kind="static",
        nodes=[RdtNode(reference="ROBOT", direction="right", target="table")],
    )


def wrong_schema(r: str) -> bytes:
    return encode(
        TrialStart(robot=r, trial="x", text="hello", world="two_room_home", scenario="fork")
    )


def oversized(n: int) -> bytes:
    return msgpack.packb({"schema": "x", "pad": b"\x00" * n})


def planner_trial(r: str) -> list[bytes]:
    """A trial's start, its chain and its first percepts: the planner answers a command."""
    return [
        encode(TrialStart(robot=r, trial="t1", text="x", world="two_room_home", scenario="fork")),
        encode(chain(r, "t1")),
        encode(percepts(r, "t1")),
    ]


CASES = [
    # service, stream, max bytes, valid messages to send after the bad ones, stream expected
    (
        "parser",
        keys.INSTRUCTION,
        16 * 1024,
        lambda r: [b"the fork is in the living room on the table"],
        keys.CHUNKS,
    ),
    ("reasoner", keys.CHUNKS, 256 * 1024, lambda r: [encode(fig1_tree(r, "t1"))], keys.RDT),
    (
        "planner",
        keys.TRIAL_START,
        16 * 1024,
        planner_trial,
        keys.CMD_VEL,
    ),
    (
        "planner",
        keys.RDT,
        256 * 1024,
        planner_trial,
        keys.CMD_VEL,
    ),
    (
        "planner",
        keys.PERCEPTS,
        256 * 1024,
        planner_trial,
        keys.CMD_VEL,
    ),
]


@pytest.mark.parametrize(
    "service,stream,limit,valid,expect", CASES, ids=[f"{c[0]}-{c[1]}" for c in CASES]
)
def test_bad_input_is_reported_and_survived(
    services, client, service, stream, limit, valid, expect
):
    r = robot()
    errors = Collector(client, keys.error_key(r, service))
    out = Collector(client, keys.key(r, expect))
    try:
        bad = [b"\xff\xfe\x00garbage\x81", wrong_schema(r), oversized(limit + 10)]
        if stream in (keys.INSTRUCTION, keys.TRIAL_START):
            bad[1] = encode(percepts(r, "t0"))  # a msgpack map of another schema
        for payload in bad:
            client.put(keys.key(r, stream), payload, congestion_control=BLOCK)
        assert wait_for(lambda: len(errors.samples) >= 3, timeout=20), errors.samples
        events = [decode(p, ErrorEvent) for _, p in errors.samples]
        assert all(e.service == service and e.key == keys.key(r, stream) for e in events)
        assert all(e.error == "decode_error" for e in events)
        assert any("exceeds" in e.detail for e in events)
        assert service in alive_services(client)
        assert services[service].poll() is None
        # the next valid input is handled
        for payload in valid(r):
            client.put(
                keys.key(r, stream if len(valid(r)) == 1 else _stream_of(payload)),
                payload,
                congestion_control=BLOCK,
            )
        assert wait_for(lambda: len(out.samples) >= 1, timeout=10)
    finally:
        errors.close()
        out.close()


def _stream_of(payload: bytes) -> str:
    schema = msgpack.unpackb(payload)["schema"]
    return {
        TrialStart.SCHEMA: keys.TRIAL_START,
        RdtChain.SCHEMA: keys.RDT,
        Percepts.SCHEMA: keys.PERCEPTS,
    }[schema]


def test_reasoner_grounding_queryable(services, client):
    """The planner's query: a valid one is answered with both frames; a bad one gets an
    error reply and an error event, and the reasoner keeps answering."""
    from services.experiment.grounding_eval import percepts_of
    from shared.schema import GroundingReply, Pose
    from shared.world import load_world
    from tests.factories import grounding_query, rdt_node

    r = robot()
    furniture = percepts_of(load_world(), "living_room")  # perfect perception
    q = grounding_query(
        [rdt_node("FURNITURE", "front", reference_object="couch")],
        furniture=furniture,
        entry=Pose(x_m=7.9, y_m=4.5, yaw_rad=0.0),
        robot=r,
        trial="t1",
    )
    errors = Collector(client, keys.error_key(r, "reasoner"))
    try:
        bad = list(client.get(keys.key(r, keys.GROUND), payload=b"\xc1junk", timeout=5.0))
        assert bad and bad[0].err is not None and "not msgpack" in bad[0].err.payload.to_string()
        assert wait_for(lambda: errors.samples, timeout=5)
        replies = list(client.get(keys.key(r, keys.GROUND), payload=encode(q), timeout=5.0))
        assert len(replies) == 1 and replies[0].ok is not None
        reply = decode(replies[0].ok.payload.to_bytes(), GroundingReply)
        assert reply.intrinsic[0] == "coffee_table" and reply.relative[0] == "sofa_table"
        assert reply.ambiguous and reply.references_seen
    finally:
        errors.close()
