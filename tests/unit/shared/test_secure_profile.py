"""The secure profile without a router: the ACL read back from the graph file, the profile
folder (passwords, private files, certificates), and the generated deploy/secure/ files."""

from __future__ import annotations

import json
import stat

import pytest
import zenoh
from cryptography import x509

from shared import keys
from shared.access import access_control, stream_key
from shared.errors import SecureProfileError
from shared.graph import load_graph
from shared.secure import DEFAULT_CLI_USERS, SecureProfile, deploy_files, router_config


def allowed(acl: dict, user: str, message: str, key_expr: str) -> bool:
    """Whether the ACL lets ``user`` send ``message`` on exactly ``key_expr`` (ingress)."""
    rules = {r["id"]: r for r in acl["rules"]}
    subjects = {s["id"] for s in acl["subjects"] if user in s["usernames"]}
    return any(
        message in rules[r]["messages"]
        and "ingress" in rules[r]["flows"]
        and key_expr in rules[r]["key_exprs"]
        for p in acl["policies"]
        if set(p["subjects"]) & subjects
        for r in p["rules"]
    )


def publishers(acl: dict, stream: str) -> set[str]:
    users = {u for s in acl["subjects"] for u in s["usernames"]}
    return {u for u in users if allowed(acl, u, "put", stream_key(stream))}


def test_each_stream_has_exactly_the_publishers_the_graph_declares():
    graph = load_graph()
    acl = access_control(graph, ["cli", "ann"])
    assert acl["enabled"] is True and acl["default_permission"] == "deny"
    # the optional ROS 2 nodes (launch: false) are declared publishers too: the robot role
    # replaces the simulator, the bridge relays a ROS 2 robot's own commands
    assert publishers(acl, keys.ODOM) == {"simulator", "ros2_robot"}
    assert publishers(acl, keys.CMD_VEL) == {"planner", "ros2"}
    assert publishers(acl, keys.SNAPSHOT) == {"perception"}
    assert publishers(acl, keys.INSTRUCTION) == {"runner", "cli", "ann"}
    # the supervisor ends a trial aborted when a service dies
    assert publishers(acl, keys.TRIAL_END) == {"planner", "simulator", "runner", "supervisor"}
    assert publishers(acl, keys.RECORDING) == {"recorder"}
    assert publishers(acl, keys.TRIAL_START) == {"parser"}
    for stream in keys.STREAMS:
        if stream in (keys.GROUND, keys.ERROR):
            continue
        want = set(graph.publishers(stream)) - {"cli"} | (
            {"cli", "ann"} if "cli" in graph.publishers(stream) else set()
        )
        assert publishers(acl, stream) == want, stream
    # every node its own error events, no node another's
    assert allowed(acl, "parser", "put", "fetch/*/error/parser")
    assert not allowed(acl, "parser", "put", "fetch/*/error/planner")


def test_subscriptions_queries_and_liveliness_follow_the_graph():
    acl = access_control(load_graph(), DEFAULT_CLI_USERS)
    assert allowed(acl, "recorder", "declare_subscriber", "fetch/**")
    assert allowed(acl, "simulator", "declare_subscriber", "fetch/*/cmd_vel")
    assert not allowed(acl, "parser", "declare_subscriber", "fetch/*/cmd_vel")
    assert not allowed(acl, "cli", "declare_subscriber", "fetch/*/odom")
    assert allowed(acl, "reasoner", "declare_queryable", "fetch/*/ground")
    assert allowed(acl, "reasoner", "reply", "fetch/*/ground")
    assert allowed(acl, "planner", "query", "fetch/*/ground")
    assert not allowed(acl, "parser", "query", "fetch/*/ground")
    assert not allowed(acl, "planner", "declare_queryable", "fetch/*/ground")
    assert allowed(acl, "planner", "liveliness_token", "fetch/@alive/planner")
    assert not allowed(acl, "parser", "liveliness_token", "fetch/@alive/planner")
    assert allowed(acl, "runner", "liveliness_query", "fetch/@alive/*")
    assert not allowed(acl, "runner", "liveliness_token", "fetch/@alive/runner")
    assert all(s["link_protocols"] == ["tls"] for s in acl["subjects"])


def test_a_person_may_not_take_a_service_name():
    with pytest.raises(ValueError, match="planner"):
        access_control(load_graph(), ["planner"])


def test_a_profile_is_made_once_kept_and_completed(tmp_path):
    profile = SecureProfile(tmp_path / "secure")
    with pytest.raises(SecureProfileError, match="make certs"):
        profile.check()
    made = profile.create(["cli"])
    profile.check()
    assert "certificates" in made and "user planner" in made and "user cli" in made
    passwords = profile.passwords()
    assert set(passwords) == {n.id for n in load_graph().nodes}
    assert len(set(passwords.values())) == len(passwords)  # one password each
    for secret in [profile.router_key, profile.users_file, profile.client_file("cli")]:
        assert stat.S_IMODE(secret.stat().st_mode) == 0o600, secret
    assert stat.S_IMODE(profile.root.stat().st_mode) == 0o700
    conf = json.loads(profile.client_file("planner").read_text().split("\n", 1)[1])
    assert conf["transport"]["auth"]["usrpwd"] == {
        "user": "planner",
        "password": passwords["planner"],
    }
    assert conf["scouting"]["multicast"]["enabled"] is False
    assert conf["connect"]["endpoints"] == ["tls/127.0.0.1:7447"]

    # again, with a new person: everything kept, the person added
    ca = profile.ca.read_bytes()
    assert profile.create(["ann"]) == ["user ann"]
    assert profile.ca.read_bytes() == ca
    assert {k: v for k, v in profile.passwords().items() if k != "ann"} == passwords
    assert profile.cli_users == ["ann", "cli"]
    with pytest.raises(SecureProfileError, match="bad command-line user"):
        profile.create(["Ann Smith"])
    profile.client_file("runner").unlink()
    with pytest.raises(SecureProfileError, match="runner.json5"):
        profile.check()


def test_the_router_certificate_names_loopback_and_is_signed_by_the_authority(tmp_path):
    profile = SecureProfile(tmp_path)
    profile.create()
    ca = x509.load_pem_x509_certificate(profile.ca.read_bytes())
    cert = x509.load_pem_x509_certificate(profile.router_cert.read_bytes())
    cert.verify_directly_issued_by(ca)
    names = cert.extensions.get_extension_for_class(x509.SubjectAlternativeName).value
    assert [str(ip) for ip in names.get_values_for_type(x509.IPAddress)] == ["127.0.0.1"]
    assert names.get_values_for_type(x509.DNSName) == ["localhost"]
    assert b"PRIVATE KEY" in profile.router_key.read_bytes()
    assert b"PRIVATE KEY" not in profile.ca.read_bytes() + profile.router_cert.read_bytes()


def test_router_configuration_is_tls_on_loopback_with_the_dictionary(tmp_path):
    profile = SecureProfile(tmp_path)
    profile.create()
    conf = json.loads(
        profile.write_router_config("tls/127.0.0.1:17499").read_text().split("\n", 1)[1]
    )
    assert conf["listen"]["endpoints"] == ["tls/127.0.0.1:17499"]
    assert conf["transport"]["link"]["protocols"] == ["tls"]
    assert conf["transport"]["auth"]["usrpwd"]["dictionary_file"] == str(profile.users_file)
    assert conf["scouting"]["multicast"]["enabled"] is False
    assert conf["access_control"] == access_control(load_graph(), ["cli"])


def test_deploy_secure_files_are_generated_from_the_graph():
    for path, text in deploy_files().items():
        assert path.read_text() == text + "\n", f"{path} is stale: run 'make docs'"
        zenoh.Config.from_file(str(path))  # valid for Zenoh as they are
    body = next(iter(deploy_files().values())).split("\n{", 1)[1]
    conf = json.loads("{" + body)
    assert conf == router_config(
        "tls/127.0.0.1:7447",
        ".run/secure/ca.pem",
        ".run/secure/router.pem",
        ".run/secure/router.key",
        ".run/secure/users.txt",
        load_graph(),
        ["cli"],
    )
