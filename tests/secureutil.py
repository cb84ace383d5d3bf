"""Helpers for tests over a secure router (shared.secure): sessions as one user, the router."""

from __future__ import annotations

import json
import subprocess
import time
from pathlib import Path

import zenoh

from shared.bus import make_config
from shared.secure import SecureProfile
from tests.busutil import start_process


def user_config(profile: SecureProfile, endpoint: str, user: str, **changes) -> zenoh.Config:
    """The client configuration of ``user`` (its own file), then ``changes`` applied:
    ``{"transport/auth/usrpwd/password": "wrong"}`` style paths to JSON values."""
    conf = make_config("client", connect=[endpoint], config_file=str(profile.client_file(user)))
    for path, value in changes.items():
        conf.insert_json5(path, json.dumps(value))
    return conf


def open_as(profile: SecureProfile, endpoint: str, user: str, **changes) -> zenoh.Session:
    return zenoh.open(user_config(profile, endpoint, user, **changes))


def start_secure_router(profile: SecureProfile, endpoint: str, log: Path) -> subprocess.Popen:
    """``python -m services.router`` on ``endpoint`` with the profile's router file; returns
    once a user of the profile can open a session on it."""
    env = profile.process_env(endpoint, ["router"])["router"]
    proc = start_process(["-m", "services.router", "--listen", endpoint], log, env=env)
    deadline = time.monotonic() + 15
    while time.monotonic() < deadline:
        try:
            open_as(profile, endpoint, "runner").close()
            return proc
        except zenoh.ZError:
            if proc.poll() is not None:
                break
            time.sleep(0.1)
    proc.terminate()
    raise AssertionError(f"secure router did not start: {log.read_text()}")
