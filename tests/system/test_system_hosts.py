"""Several hosts for real: two routers chained by their configuration files (those of
``deploy/hosts/``), the services split between them with ``make up``'s subset option, and a
fetch through both.

As root (CI here) the two hosts are two network namespaces this test makes, joined by a veth
pair (10.203.0.1/24 and 10.203.0.2/24), every process started with ``ip netns exec``; the
namespaces are removed whatever the outcome. Where namespaces cannot be made (not root, no
``ip``), the same run uses loopback ports instead, and says so.
"""

from __future__ import annotations

import contextlib
import json
import os
import shutil
import signal
import subprocess
import sys
import time
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import pytest

from services.recorder.raw_samples import read_raw_samples
from shared import keys
from tests.busutil import REPO, free_port

FIG1 = "the fork is in the living room on the right on the table to the right side behind the couch"
ADDRESSES = ("10.203.0.1", "10.203.0.2")  # the LAN addresses the deploy/hosts files name
PORT_LAN, PORT_LOCAL = 17600, 17601  # inside each namespace (each has its own ports)
SPLIT = ("router parser reasoner", "router planner simulator perception recorder")


def namespaces_unavailable() -> str:
    """Why this machine cannot make network namespaces here ("" when it can)."""
    if shutil.which("ip") is None:
        return "no 'ip' command (iproute2)"
    if os.geteuid() != 0:
        return "not root: network namespaces need CAP_SYS_ADMIN"
    return ""


@dataclass
class Host:
    name: str  # "a" or "b"
    prefix: list[str]  # ["ip", "netns", "exec", ns] or []
    lan: str  # the endpoint the other router reaches, e.g. tcp/10.203.0.1:17600
    local: str  # the endpoint its own services use, e.g. tcp/127.0.0.1:17601

    def run(self, args: list[str], timeout: float = 120) -> subprocess.CompletedProcess:
        return subprocess.run(
            [*self.prefix, sys.executable, *args],
            cwd=REPO,
            capture_output=True,
            text=True,
            timeout=timeout,
        )


def ip(*args: str) -> None:
    done = subprocess.run(["ip", *args], capture_output=True, text=True, timeout=20)
    if done.returncode != 0:
        raise RuntimeError(f"ip {' '.join(args)}: {done.stderr.strip()}")


def stop_namespace_processes(ns: str) -> None:
    """SIGTERM, then SIGKILL, the processes left in a namespace this test made."""
    for sig in (signal.SIGTERM, signal.SIGKILL):
        done = subprocess.run(["ip", "netns", "pids", ns], capture_output=True, text=True)
        pids = [int(p) for p in done.stdout.split()]
        for pid in pids:
            with contextlib.suppress(ProcessLookupError):
                os.kill(pid, sig)
        if pids and sig == signal.SIGTERM:
            time.sleep(2)


@contextlib.contextmanager
def network_namespaces() -> Iterator[tuple[Host, Host]]:
    """Two namespaces joined by a veth pair; both removed on the way out, always."""
    tag = f"fh{os.getpid() % 100000}"
    names, links = (f"{tag}a", f"{tag}b"), (f"{tag}va", f"{tag}vb")
    try:
        for ns in names:
            ip("netns", "add", ns)
        ip("link", "add", links[0], "type", "veth", "peer", "name", links[1])
        for ns, link, address in zip(names, links, ADDRESSES, strict=True):
            ip("link", "set", link, "netns", ns)
            ip("-n", ns, "addr", "add", f"{address}/24", "dev", link)
            ip("-n", ns, "link", "set", link, "up")
            ip("-n", ns, "link", "set", "lo", "up")
        yield tuple(
            Host(
                name=name,
                prefix=["ip", "netns", "exec", ns],
                lan=f"tcp/{address}:{PORT_LAN}",
                local=f"tcp/127.0.0.1:{PORT_LOCAL}",
            )
            for name, ns, address in zip("ab", names, ADDRESSES, strict=True)
        )
    finally:
        for ns in names:
            stop_namespace_processes(ns)
            subprocess.run(["ip", "netns", "del", ns], capture_output=True)
        for link in links:  # still in the root namespace if moving it failed
            subprocess.run(["ip", "link", "del", link], capture_output=True)
        left = subprocess.run(["ip", "netns", "list"], capture_output=True, text=True).stdout
        assert not any(ns in left for ns in names), f"namespaces left behind: {left}"


@contextlib.contextmanager
def loopback_hosts() -> Iterator[tuple[Host, Host]]:
    yield tuple(
        Host(name, [], f"tcp/127.0.0.1:{free_port()}", f"tcp/127.0.0.1:{free_port()}")
        for name in "ab"
    )


def deploy_file(source: str, host: Host, hosts: tuple[Host, Host]) -> str:
    """A file of deploy/ as ``host`` uses it: the addresses and ports of this run."""
    text = (REPO / "deploy" / source).read_text()
    text = text.replace("tcp/127.0.0.1:7447", host.local)
    for address, other in zip(ADDRESSES, hosts, strict=True):
        text = text.replace(f"tcp/{address}:7447", other.lan)
    return text


def run_two_hosts(hosts: tuple[Host, Host], tmp_path: Path) -> None:
    a, b = hosts
    files = {}
    for host in hosts:
        files[host.name] = (
            tmp_path / f"router-{host.name}.json5",
            tmp_path / f"client-{host.name}.json5",
        )
        files[host.name][0].write_text(deploy_file(f"hosts/router-{host.name}.json5", host, hosts))
        files[host.name][1].write_text(deploy_file("client.json5", host, hosts))
    run_dirs = {h.name: tmp_path / f"host-{h.name}" for h in hosts}
    try:
        for host, only in zip(hosts, SPLIT, strict=True):
            router_file, client_file = files[host.name]
            up = host.run(
                ["-m", "services.mesh", "--run-dir", str(run_dirs[host.name]), "up"]
                + ["--only", only, "--router-config", str(router_file)]
                + ["--zenoh-config", str(client_file), "--scenario", "fork"]
            )
            assert up.returncode == 0, up.stdout + up.stderr + logs(run_dirs[host.name])
            assert f"services connect to {host.local}: alive" in up.stdout, up.stdout

        # every service is seen from host B too: liveliness crosses the chain
        status = b.run(["-m", "services.mesh", "--run-dir", str(run_dirs["b"]), "status"])
        assert status.returncode == 0, status.stdout + status.stderr

        out = tmp_path / "fetch"
        fetch = a.run(
            ["-m", "services.experiment", "--router", a.local, "--text", FIG1]
            + ["--scenario", "fork", "--out", str(out), "--no-progress"],
            timeout=240,
        )
        assert fetch.returncode == 0, fetch.stdout + fetch.stderr + logs(*run_dirs.values())
        (record,) = [json.loads(line) for line in (out / "trials.jsonl").read_text().splitlines()]
        assert record["status"] == "succeeded" and record["success"], record["message"]
        assert record["target_furniture"] == "sofa_table"
        recording = Path(record["recording"])  # written by the recorder of host B
        assert recording.parent == run_dirs["b"] / "recordings"
        streams = {keys.parse(s.key)[1] for s in read_raw_samples(recording)}
        assert {keys.CHUNKS, keys.RDT, keys.ODOM, keys.TRIAL_END, keys.TRIAL_RECORD} <= streams
    finally:
        for run_dir in run_dirs.values():
            if (run_dir / "mesh.json").exists():
                subprocess.run(
                    [sys.executable, "-m", "services.mesh", "--run-dir", str(run_dir), "down"],
                    cwd=REPO,
                    capture_output=True,
                    timeout=60,
                )
    check_logs(hosts, run_dirs)


def logs(*run_dirs: Path) -> str:
    return "".join(
        f"\n==> {p} <==\n{p.read_text(errors='replace')[-3000:]}"
        for run_dir in run_dirs
        for p in sorted((run_dir / "logs").glob("*.log"))
    )


def check_logs(hosts: tuple[Host, Host], run_dirs: dict[str, Path]) -> None:
    """Every log names the endpoints really used, never a default one."""
    a, b = hosts
    router_a = (run_dirs["a"] / "logs" / "router.log").read_text()
    router_b = (run_dirs["b"] / "logs" / "router.log").read_text()
    assert f"listening on {a.lan}, {a.local}; connecting to no other router" in router_a
    assert f"listening on {b.lan}, {b.local}; connecting to {a.lan}" in router_b
    assert f"-> {a.lan} (zid" in router_b  # B's link to A, by A's real address
    assert f"link up: {a.lan} -> tcp/{b.lan.split('/')[1].rsplit(':', 1)[0]}:" in router_a
    for host, services in zip(hosts, SPLIT, strict=True):
        for service in services.split()[1:]:
            text = (run_dirs[host.name] / "logs" / f"{service}.log").read_text()
            assert f" -> {host.local}\n" in text, text  # "<service> up, connected src -> dst"
    every = logs(*run_dirs.values())
    assert ":7447" not in every and "Traceback" not in every


@pytest.mark.skipif(bool(namespaces_unavailable()), reason=namespaces_unavailable() or "-")
def test_fetch_across_two_hosts_in_network_namespaces(tmp_path):
    with network_namespaces() as hosts:
        run_two_hosts(hosts, tmp_path)


@pytest.mark.skipif(
    not namespaces_unavailable(), reason="network namespaces can be made: the test above runs"
)
def test_fetch_across_two_chained_routers_on_loopback_ports(tmp_path):
    print(f"two hosts on loopback ports: {namespaces_unavailable()}")
    with loopback_hosts() as hosts:
        run_two_hosts(hosts, tmp_path)
