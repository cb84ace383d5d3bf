"""The secure profile's router, for real: who may connect, and what the ACL lets through.

A router process runs with the profile's configuration (TLS on loopback, the user-password
dictionary, the ACL derived from deploy/graph.yaml); clients are real Zenoh sessions."""

from __future__ import annotations

import threading
import time

import pytest
import zenoh

from shared import keys
from shared.graph import load_graph
from shared.secure import SecureProfile, tls_endpoint
from tests.busutil import free_port, stop_process, wait_for
from tests.secureutil import open_as, start_secure_router, user_config

PERSONS = ["cli", "ann"]


@pytest.fixture(scope="module")
def secure_router(tmp_path_factory):
    root = tmp_path_factory.mktemp("secure")
    profile = SecureProfile(root / "profile")
    profile.create(PERSONS)
    endpoint = tls_endpoint(free_port())
    proc = start_secure_router(profile, endpoint, root / "router.log")
    try:
        yield profile, endpoint
    finally:
        stop_process(proc)


class Heard:
    """Every (key, payload) a session's subscriber gets."""

    def __init__(self, session: zenoh.Session, key_expr: str) -> None:
        self.got: list[tuple[str, bytes]] = []
        self._lock = threading.Lock()
        self._sub = session.declare_subscriber(key_expr, self._on)

    def _on(self, sample: zenoh.Sample) -> None:
        with self._lock:
            self.got.append((str(sample.key_expr), sample.payload.to_bytes()))

    def payloads(self) -> set[bytes]:
        with self._lock:
            return {p for _, p in self.got}


def refused(conf: zenoh.Config) -> str:
    try:
        session = zenoh.open(conf)
    except zenoh.ZError as exc:
        return str(exc)
    session.close()
    return ""


def test_only_a_known_user_with_its_password_over_tls_connects(secure_router, tmp_path):
    profile, endpoint = secure_router
    port = endpoint.rsplit(":", 1)[1]
    assert not refused(user_config(profile, endpoint, "planner"))  # the control: it works
    assert not refused(user_config(profile, endpoint, "ann"))
    # anonymous: TLS and the right authority, but no user
    anonymous = user_config(profile, endpoint, "cli")
    anonymous.insert_json5("transport/auth/usrpwd", "{}")
    assert "Unable to connect" in refused(anonymous)
    wrong = user_config(profile, endpoint, "planner", **{"transport/auth/usrpwd/password": "x"})
    assert "Unable to connect" in refused(wrong)
    other = profile.passwords()["simulator"]  # a real password, of another user
    swapped = user_config(profile, endpoint, "planner", **{"transport/auth/usrpwd/password": other})
    assert "Unable to connect" in refused(swapped)
    unknown = user_config(profile, endpoint, "cli", **{"transport/auth/usrpwd/user": "mallory"})
    assert "Unable to connect" in refused(unknown)
    # plain TCP to the TLS port, with a valid user
    tcp = user_config(profile, endpoint, "planner", **{"transport/link/protocols": ["tcp"]})
    tcp.insert_json5("connect/endpoints", f'["tcp/127.0.0.1:{port}"]')
    assert "Unable to connect" in refused(tcp)
    # a client trusting another authority does not trust this router
    stranger = SecureProfile(tmp_path / "stranger")
    stranger.create()
    untrusted = user_config(profile, endpoint, "planner")
    untrusted.insert_json5("transport/link/tls/root_ca_certificate", f'"{stranger.ca}"')
    assert "Unable to connect" in refused(untrusted)


def test_every_user_publishes_exactly_what_the_graph_declares(secure_router):
    """Every user puts on every stream; the router delivers only the graph's outputs."""
    profile, endpoint = secure_router
    graph = load_graph()
    streams = [s for s in keys.STREAMS if s not in (keys.GROUND, keys.ERROR)]
    streams += [f"{keys.ERROR}/{n.id}" for n in graph.nodes]
    users = {n.id: [n.id] for n in graph.nodes if n.id != "cli"} | {"cli": PERSONS}
    observer = open_as(profile, endpoint, "recorder")  # may subscribe to everything
    sessions = []
    try:
        heard = Heard(observer, "fetch/**")
        # the router routes to the observer from the moment one probe of the runner arrives
        runner = open_as(profile, endpoint, "runner")
        sessions.append(runner)
        probe = keys.key("acl", keys.INSTRUCTION)
        assert wait_for(lambda: runner.put(probe, b"probe") or b"probe" in heard.payloads(), 10)
        expected, sentinels = {b"probe"}, set()
        for node_id, names in users.items():
            spec = graph.node(node_id)
            for user in names:
                session = open_as(profile, endpoint, user)
                sessions.append(session)
                for stream in streams:
                    payload = f"{user} {stream}".encode()
                    if stream in spec.outputs or stream == spec.error_stream:
                        expected.add(payload)
                    session.put(keys.key("acl", stream), payload)
                # the last put of each user is one it may make: once it arrives, all of that
                # user's earlier puts (same session, same order) have been routed or dropped
                sentinel = f"{user} done".encode()
                session.put(keys.key("acl", spec.error_stream), sentinel)
                sentinels.add(sentinel)
        assert wait_for(lambda: sentinels <= heard.payloads(), 15), sentinels - heard.payloads()
        assert heard.payloads() - sentinels == expected
    finally:
        for s in sessions:
            s.close()
        observer.close()


def test_subscriptions_queries_and_tokens_the_acl_denies_get_nothing(secure_router):
    profile, endpoint = secure_router
    parser = open_as(profile, endpoint, "parser")
    planner = open_as(profile, endpoint, "planner")
    reasoner = open_as(profile, endpoint, "reasoner")
    runner = open_as(profile, endpoint, "runner")
    try:
        # the parser may hear instructions, not the planner's commands
        snooped = Heard(parser, keys.key(keys.ANY, keys.CMD_VEL))
        instructions = Heard(parser, keys.key(keys.ANY, keys.INSTRUCTION))
        watched = Heard(runner, keys.key(keys.ANY, keys.ODOM))  # the runner's own input
        simulator = open_as(profile, endpoint, "simulator")
        heard_cmd = Heard(simulator, keys.key(keys.ANY, keys.CMD_VEL))
        time.sleep(0.3)  # let the router learn of the subscriptions
        planner.put(keys.key("r1", keys.CMD_VEL), b"v")
        runner.put(keys.key("r1", keys.INSTRUCTION), b"go")
        simulator.put(keys.key("r1", keys.ODOM), b"o")
        assert wait_for(lambda: heard_cmd.payloads() == {b"v"}, 10)
        assert wait_for(lambda: instructions.payloads() == {b"go"}, 10)
        assert wait_for(lambda: watched.payloads() == {b"o"}, 10)
        assert snooped.payloads() == set()
        simulator.close()

        # queries: the planner may ask the reasoner, the parser may not
        queryable = reasoner.declare_queryable(
            keys.key(keys.ANY, keys.GROUND), lambda q: q.reply(q.key_expr, b"answer")
        )
        time.sleep(0.3)

        def ask(session):
            return [
                r.ok.payload.to_bytes()
                for r in session.get(keys.key("r1", keys.GROUND), timeout=3.0)
                if r.ok is not None
            ]

        assert ask(planner) == [b"answer"]
        assert ask(parser) == []
        queryable.undeclare()

        # liveliness: a node holds its own token only
        own = reasoner.liveliness().declare_token(keys.alive("reasoner"))
        forged = parser.liveliness().declare_token(keys.alive("planner"))
        time.sleep(0.3)
        alive = {
            str(r.ok.key_expr)
            for r in runner.liveliness().get(keys.alive_all(), timeout=2.0)
            if r.ok is not None
        }
        assert alive == {keys.alive("reasoner")}
        own.undeclare()
        forged.undeclare()
    finally:
        for s in (parser, planner, reasoner, runner):
            s.close()
