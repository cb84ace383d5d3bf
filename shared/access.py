"""The router's access-control list, derived from the graph file (``deploy/graph.yaml``).

Each node of the graph is one Zenoh user (its id; the ``cli`` node is every named person
with the ``zenoh`` command-line tool). What the router lets a user send it (``ingress``) is
what the graph declares for that node, and nothing else:

- ``put`` on its ``outputs`` and on its own error events (``error/<node id>``);
- ``declare_subscriber`` on its ``inputs`` (``"**"``: every sample, ``fetch/**``);
- ``declare_queryable`` and ``reply`` on its ``queryables``, ``query`` on its ``queries``;
- a ``liveliness_token`` ``fetch/@alive/<node id>`` for a node the runtime serves (one
  with a ``node`` class), and ``liveliness_query`` on ``fetch/@alive/*`` for the clients
  that are not launched by the mesh (the runner and people asking who is up).

The default is deny, so a stream a node does not declare (the parser's ``cmd_vel``) is
dropped by the router. What the router sends out (``egress``) is not filtered: a client only
ever gets what it was allowed to subscribe to or ask for. Every subject also names the
``tls`` link protocol, so a transport of any other kind matches no policy at all.
Pure: builds the ``access_control`` section of a Zenoh 1.x configuration as a dict.
"""

from __future__ import annotations

from collections.abc import Sequence

from shared import keys
from shared.graph import ALL, Graph, NodeSpec

CLI_NODE = "cli"
LINK_PROTOCOLS = ("tls",)
EGRESS_KEYS = (keys.everything(), f"{keys.ROOT}/{keys.ALIVE}/**")
EGRESS_MESSAGES = (
    "put",
    "delete",
    "declare_subscriber",
    "query",
    "reply",
    "declare_queryable",
    "liveliness_token",
    "liveliness_query",
    "declare_liveliness_subscriber",
)


def stream_key(stream: str) -> str:
    """The key expression of a graph stream over every robot."""
    return keys.everything() if stream == ALL else keys.key(keys.ANY, stream)


def ingress(spec: NodeSpec) -> dict[str, list[str]]:
    """message kind -> key expressions the node may send to the router (empty kinds left out)."""
    allowed = {
        "put": [stream_key(s) for s in spec.outputs] + [stream_key(spec.error_stream)],
        "declare_subscriber": [stream_key(s) for s in spec.inputs],
        "declare_queryable": [stream_key(s) for s in spec.queryables],
        "reply": [stream_key(s) for s in spec.queryables],
        "query": [stream_key(s) for s in spec.queries],
        "liveliness_token": [keys.alive(spec.id)] if spec.node else [],
        "liveliness_query": [keys.alive_all()] if not spec.launch else [],
    }
    return {kind: sorted(set(exprs)) for kind, exprs in allowed.items() if exprs}


def usernames(graph: Graph, cli_users: Sequence[str]) -> dict[str, list[str]]:
    """node id -> the Zenoh user names that act as it."""
    clash = sorted(set(cli_users) & {n.id for n in graph.nodes if n.id != CLI_NODE})
    if clash:
        raise ValueError(f"a command-line user may not take a node's name: {clash}")
    return {n.id: list(cli_users) if n.id == CLI_NODE else [n.id] for n in graph.nodes}


def access_control(graph: Graph, cli_users: Sequence[str]) -> dict:
    """The ``access_control`` section: default deny, one policy per node of the graph."""
    rules: list[dict] = [
        {
            "id": "egress",
            "messages": list(EGRESS_MESSAGES),
            "flows": ["egress"],
            "permission": "allow",
            "key_exprs": list(EGRESS_KEYS),
        }
    ]
    subjects: list[dict] = []
    policies: list[dict] = []
    for node_id, names in usernames(graph, cli_users).items():
        if not names:
            continue
        node_rules = []
        for kind, exprs in ingress(graph.node(node_id)).items():
            rule_id = f"{node_id}-{kind}"
            rules.append(
                {
                    "id": rule_id,
                    "messages": [kind],
                    "flows": ["ingress"],
                    "permission": "allow",
                    "key_exprs": exprs,
                }
            )
            node_rules.append(rule_id)
        subjects.append({"id": node_id, "usernames": names, "link_protocols": list(LINK_PROTOCOLS)})
        policies.append({"id": node_id, "rules": ["egress", *node_rules], "subjects": [node_id]})
    return {
        "enabled": True,
        "default_permission": "deny",
        "rules": rules,
        "subjects": subjects,
        "policies": policies,
    }
