"""Which keys the Zenoh runtime keeps a publisher for, over a real router.

A publisher is declared once per key of a robot in the mesh's list; a key of any other robot
name (or of every robot, when no list is given) is sent with a plain put, which leaves
nothing behind: Zenoh keeps some memory for every key a publisher was ever declared on, so
forged robot names must not get one. Either way every sample arrives.
"""

from __future__ import annotations

import threading
from collections.abc import Iterator
from contextlib import contextmanager

import zenoh

from services.parser.node import ParserNode
from shared import keys
from shared.codec import decode, encode
from shared.runtime import Runtime
from shared.schema import ChunkTree, ErrorEvent, Instruction
from shared.worlds import Worlds
from tests.integration.conftest import Collector, alive_services, wait_for

TEXT = "the fork is in the kitchen on the table"


@contextmanager
def running(router: str, robots: frozenset[str] | None) -> Iterator[Runtime]:
    runtime = Runtime([ParserNode(Worlds(), default_scenario="fork")], router, robots=robots)
    thread = threading.Thread(target=runtime.run, name="parser-runtime", daemon=True)
    thread.start()
    try:
        yield runtime
    finally:
        runtime.stop()
        thread.join(20)
        assert not thread.is_alive()


def instruct(client: zenoh.Session, robot: str, trial: str) -> None:
    msg = Instruction(robot=robot, text=TEXT, trial=trial, mode="verified")
    client.put(keys.key(robot, keys.INSTRUCTION), encode(msg))


def test_a_robot_of_the_list_gets_publishers_and_any_other_name_plain_puts(
    router: str, client: zenoh.Session
):
    chunks = Collector(client, keys.key(keys.ANY, keys.CHUNKS))
    errors = Collector(client, f"{keys.ROOT}/*/{keys.ERROR}/**")
    with running(router, frozenset({"robot1"})) as runtime:
        assert wait_for(lambda: "parser" in alive_services(client), timeout=20)
        instruct(client, "robot1", "t-pub-1")
        assert wait_for(lambda: len(chunks.samples) == 1, timeout=20)
        for i in range(20):
            instruct(client, f"forged_{i}", f"t-forged-{i}")
        # one refusal per robot name outside the list, on the key of no robot
        assert wait_for(lambda: len(errors.samples) == 20, timeout=20), errors.samples
        published = set(runtime._publishers)
    assert keys.key("robot1", keys.CHUNKS) in published
    assert all(keys.parse(k)[0] == "robot1" for k in published), published
    refusals = [decode(p, ErrorEvent, k) for k, p in errors.samples]
    assert {e.error for e in refusals} == {"unknown_robot"}
    assert len(chunks.samples) == 1  # nothing for the forged names
    chunks.close()
    errors.close()


def test_without_a_robot_list_every_key_is_a_plain_put_and_every_sample_arrives(
    router: str, client: zenoh.Session
):
    chunks = Collector(client, keys.key(keys.ANY, keys.CHUNKS))
    with running(router, None) as runtime:
        assert wait_for(lambda: "parser" in alive_services(client), timeout=20)
        for i in range(30):
            instruct(client, f"anyone_{i}", f"t-any-{i}")
        assert wait_for(lambda: len(chunks.samples) == 30, timeout=30)
        assert runtime._publishers == {}
    robots = {decode(p, ChunkTree, k).robot for k, p in chunks.samples}
    assert robots == {f"anyone_{i}" for i in range(30)}
    chunks.close()
