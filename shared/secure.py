"""The secure profile: TLS on loopback, a password for every user, and the graph's ACL.

A profile is a folder (``.run/secure`` by default, git-ignored) made by ``make certs``::

    ca.pem                 the development authority clients trust
    router.pem router.key  the router's certificate (127.0.0.1, localhost) and key (0600)
    users.txt              the router's user:password dictionary (0600)
    clients/<user>.json5   one client configuration per user, with its password (0600)
    profile.json           the command-line user names
    router-<port>.json5    the router configuration of a mesh on that port (written by up)

Users are the graph's nodes (``shared.access``) and the named command-line users. Making
a profile again keeps what exists (passwords, certificates) and adds what is missing, so a
new command-line user can be added to a deployment's dictionary (the router reads it when it
starts).
``python -m shared.secure create DIR [--cli-user NAME ...]`` makes one; ``deploy`` writes
the reference configurations of ``deploy/secure/``.
"""

from __future__ import annotations

import argparse
import json
import re
import secrets
import sys
from pathlib import Path

from shared.access import access_control, usernames
from shared.bus import ENV_ZENOH_CONFIG
from shared.certs import certificate_days_left, write_certificates, write_private
from shared.errors import SecureProfileError
from shared.graph import Graph, load_graph

REPO = Path(__file__).resolve().parents[1]
DEFAULT_DIR = REPO / ".run" / "secure"
DEPLOY_DIR = REPO / "deploy" / "secure"
DEFAULT_PORT = 7447
DEFAULT_CLI_USERS = ("cli",)
_USER = re.compile(r"^[a-z][a-z0-9_-]{0,31}$")
RENEW_DAYS = 7.0  # certificates closer than this to expiry are made anew


def tls_endpoint(port: int) -> str:
    return f"tls/127.0.0.1:{int(port)}"


def _header(text: str) -> str:
    return "".join(f"// {line}\n" if line else "//\n" for line in text.splitlines())


def router_config(
    endpoint: str, ca: str, cert: str, key: str, users_file: str, graph: Graph, cli_users
) -> dict:
    """A router configuration: TLS only, on the given loopback endpoint, every client
    authenticated against ``users_file``, and the graph's access-control list."""
    return {
        "mode": "router",
        "listen": {"endpoints": [endpoint]},
        "connect": {"endpoints": []},
        "scouting": {"multicast": {"enabled": False}, "gossip": {"enabled": False}},
        "transport": {
            "link": {
                "protocols": ["tls"],
                "tls": {
                    "root_ca_certificate": ca,
                    "listen_certificate": cert,
                    "listen_private_key": key,
                },
            },
            "auth": {"usrpwd": {"dictionary_file": users_file}},
        },
        "access_control": access_control(graph, cli_users),
    }


def client_config(endpoint: str, ca: str, login: tuple[str, str] | None) -> dict:
    """A client configuration: one TLS loopback endpoint, the authority, and the (user,
    password) it logs in with (a template has none: Zenoh refuses a user with no password)."""
    transport: dict = {"link": {"protocols": ["tls"], "tls": {"root_ca_certificate": ca}}}
    if login:
        transport["auth"] = {"usrpwd": {"user": login[0], "password": login[1]}}
    return {
        "mode": "client",
        "connect": {"endpoints": [endpoint]},
        "listen": {"endpoints": []},
        "scouting": {"multicast": {"enabled": False}},
        "transport": transport,
    }


class SecureProfile:
    """A profile folder on disk (see the module docstring)."""

    def __init__(self, root: Path, graph: Graph | None = None) -> None:
        self.root = Path(root).resolve()
        self.graph = graph or load_graph()

    ca = property(lambda self: self.root / "ca.pem")
    router_cert = property(lambda self: self.root / "router.pem")
    router_key = property(lambda self: self.root / "router.key")
    users_file = property(lambda self: self.root / "users.txt")
    meta_file = property(lambda self: self.root / "profile.json")

    def client_file(self, user: str) -> Path:
        return self.root / "clients" / f"{user}.json5"

    @property
    def cli_users(self) -> list[str]:
        try:
            return list(json.loads(self.meta_file.read_text())["cli_users"])
        except (OSError, ValueError, KeyError, TypeError):
            return []

    def users(self, cli_users=None) -> list[str]:
        named = usernames(self.graph, self.cli_users if cli_users is None else cli_users)
        return [u for names in named.values() for u in names]

    def passwords(self) -> dict[str, str]:
        if not self.users_file.exists():
            return {}
        out = {}
        for line in self.users_file.read_text().splitlines():
            user, sep, password = line.partition(":")
            if sep and user.strip() and password.strip():
                out[user.strip()] = password.strip()
        return out

    def check(self) -> None:
        """Raise :class:`SecureProfileError` unless every file of the profile is there."""
        files = [self.ca, self.router_cert, self.router_key, self.users_file, self.meta_file]
        files += [self.client_file(u) for u in self.users()]
        missing = [str(f) for f in files if not f.exists()]
        if missing:
            raise SecureProfileError(
                f"secure profile {self.root} is incomplete (missing {', '.join(missing[:3])}"
                f"{' ...' if len(missing) > 3 else ''}); run 'make certs'"
            )
        if certificate_days_left(self.router_cert) <= 0:
            raise SecureProfileError(f"{self.router_cert} has expired; run 'make certs'")

    def create(self, cli_users=DEFAULT_CLI_USERS, port: int = DEFAULT_PORT) -> list[str]:
        """Make what is missing; keep what exists. Returns what it made, for the user."""
        bad = [u for u in cli_users if not _USER.match(u)]
        if bad:
            raise SecureProfileError(
                f"bad command-line user name(s) {bad}: lower case letters, digits, '-' or '_'"
            )
        made: list[str] = []
        names = sorted(set(self.cli_users) | set(cli_users))
        users = self.users(names)  # raises on a name clash with a node
        for folder in (self.root, self.root / "clients"):
            folder.mkdir(parents=True, exist_ok=True)
            folder.chmod(0o700)
        if (
            not (self.ca.exists() and self.router_cert.exists() and self.router_key.exists())
            or certificate_days_left(self.router_cert) < RENEW_DAYS
        ):
            write_certificates(self.ca, self.router_cert, self.router_key)
            made.append("certificates")
        passwords = self.passwords()
        new = [u for u in users if u not in passwords]
        for user in new:
            passwords[user] = secrets.token_urlsafe(24)
        write_private(self.users_file, "".join(f"{u}:{p}\n" for u, p in passwords.items()).encode())
        for user in users:
            conf = client_config(tls_endpoint(port), str(self.ca), (user, passwords[user]))
            text = _header(f"Zenoh client configuration of {user!r} (secret: do not share).")
            write_private(self.client_file(user), (text + json.dumps(conf, indent=2)).encode())
        self.meta_file.write_text(json.dumps({"cli_users": names}, indent=1) + "\n")
        made += [f"user {u}" for u in new]
        return made

    def router_config(self, endpoint: str) -> dict:
        return router_config(
            endpoint,
            str(self.ca),
            str(self.router_cert),
            str(self.router_key),
            str(self.users_file),
            self.graph,
            self.cli_users,
        )

    def write_router_config(self, endpoint: str) -> Path:
        """The router configuration of a mesh on ``endpoint``, written into the profile."""
        self.check()
        path = self.root / f"router-{endpoint.rsplit(':', 1)[-1]}.json5"
        text = _header("Zenoh router configuration of the secure mesh (from deploy/graph.yaml).")
        path.write_text(text + json.dumps(self.router_config(endpoint), indent=2) + "\n")
        return path

    def process_env(self, endpoint: str, names: list[str]) -> dict[str, dict[str, str]]:
        """The configuration each process of a mesh runs with (``$FETCH_ZENOH_CONFIG``):
        the router's for ``router``, every node's own client file for the others."""
        router = self.write_router_config(endpoint)
        files = {name: router if name == "router" else self.client_file(name) for name in names}
        return {name: {ENV_ZENOH_CONFIG: str(path)} for name, path in files.items()}


# --- the reference configurations of deploy/secure/ (generated, checked by a test) ----------
DEPLOY_ROUTER_HEADER = """\
The secure mesh's router: TLS on loopback only, user-password authentication for every
client, and an access-control list derived from deploy/graph.yaml (default deny).
GENERATED by `make docs` (python -m shared.secure deploy) from deploy/graph.yaml: do not
edit; a test fails when it differs. Paths are relative to the repository root, where
`make certs` writes the development certificates and users.txt (never committed).
The command-line users of this reference file: "cli"; `make certs CLI_USERS="ann bob"`
names others, and `make up SECURE=1` writes the router file of that profile.
"""

DEPLOY_CLIENT_HEADER = """\
A client of the secure mesh: TLS to the router on loopback, trusting the development
authority. GENERATED by `make docs` from the same code as the router file.
No user or password here: `make certs` writes a complete file per user under
.run/secure/clients/ (use that), or give both on the command line:
  zenoh --config deploy/secure/client.json5 \\
      --cfg 'transport/auth/usrpwd:{user:"cli",password:"..."}' ...
"""


def deploy_files(graph: Graph | None = None) -> dict[Path, str]:
    graph = graph or load_graph()
    rel = ".run/secure"
    router = router_config(
        tls_endpoint(DEFAULT_PORT),
        f"{rel}/ca.pem",
        f"{rel}/router.pem",
        f"{rel}/router.key",
        f"{rel}/users.txt",
        graph,
        DEFAULT_CLI_USERS,
    )
    client = client_config(tls_endpoint(DEFAULT_PORT), f"{rel}/ca.pem", None)
    return {
        DEPLOY_DIR / "router.json5": _header(DEPLOY_ROUTER_HEADER) + json.dumps(router, indent=2),
        DEPLOY_DIR / "client.json5": _header(DEPLOY_CLIENT_HEADER) + json.dumps(client, indent=2),
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m shared.secure", description=__doc__)
    sub = parser.add_subparsers(dest="cmd", required=True)
    create = sub.add_parser("create", help="make (or complete) a secure profile folder")
    create.add_argument("dir", nargs="?", type=Path, default=DEFAULT_DIR)
    create.add_argument("--cli-user", action="append", default=[], help="a person's user name")
    create.add_argument("--port", type=int, default=DEFAULT_PORT, help="router port of clients")
    sub.add_parser("deploy", help="write deploy/secure/router.json5 and client.json5")
    args = parser.parse_args(argv)
    if args.cmd == "deploy":
        for path, text in deploy_files().items():
            path.write_text(text + "\n")
            print(f"wrote {path.relative_to(REPO)}")
        return 0
    profile = SecureProfile(args.dir)
    try:
        made = profile.create(args.cli_user or DEFAULT_CLI_USERS, port=args.port)
    except (SecureProfileError, ValueError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    print(f"secure profile {profile.root}: " + (", ".join(made) if made else "up to date"))
    print(f"command-line users: {', '.join(profile.cli_users)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
