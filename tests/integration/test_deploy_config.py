"""Deployment is configuration only: a service given nothing but a Zenoh client file
(``$FETCH_ZENOH_CONFIG``, as on another host) finds the router and serves."""

from __future__ import annotations

import os
import subprocess
import sys

from conftest import Collector, alive_services, stop_process, wait_for

from shared import keys
from shared.codec import decode
from shared.schema import ChunkTree
from tests.busutil import REPO


def test_service_from_a_client_config_file(router, client, tmp_path):
    conf = tmp_path / "client.json5"
    template = (REPO / "deploy" / "client.json5").read_text()
    conf.write_text(template.replace("tcp/127.0.0.1:7447", router))
    env = {**os.environ, "FETCH_ZENOH_CONFIG": str(conf)}
    env.pop("FETCH_ROUTER", None)
    log = open(tmp_path / "parser.log", "wb")  # noqa: SIM115 - closed below
    proc = subprocess.Popen(
        [sys.executable, "-m", "services.parser", "--scenario", "mug"],
        cwd=REPO,
        env=env,
        stdout=log,
        stderr=subprocess.STDOUT,
    )
    chunks = Collector(client, keys.key("hostb", keys.CHUNKS))
    try:
        assert wait_for(lambda: "parser" in alive_services(client), timeout=20), (
            tmp_path / "parser.log"
        ).read_text()
        client.put(keys.key("hostb", keys.INSTRUCTION), b"the mug is on the nightstand")
        assert wait_for(lambda: chunks.samples, timeout=10)
        tree = decode(chunks.samples[0][1], ChunkTree)
        assert [c.type for c in tree.chunks] == ["OBTP", "FURTP"]
    finally:
        chunks.close()
        assert stop_process(proc) == 0
        log.close()
