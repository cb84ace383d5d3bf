"""A demo recording opens in Rerun's web viewer (``make view``) with its map readable.

A real trial through the mesh (embedded router and the six services) writes the recording;
``make view`` serves the web viewer on 127.0.0.1; headless Chromium opens it and the
screenshot is checked: the map view (the left three fifths, as the recording's blueprint
lays it out) shows the home's walls, furniture and doors in their colours, at the size
of a view of its own, and the views on the right do not show the map.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import cv2
import numpy as np
import psutil
import pytest
from conftest import REPO, free_port

from services.recorder.map_log import DOOR_COLOR, FURNITURE_COLOR, WALL_COLOR
from tests.browser import Chromium, chromium_path

TEXT = "the fork is in the living room on the table behind the couch"

if chromium_path() is None and not os.environ.get("CI"):
    pytest.skip(
        "chromium is not installed (apt-get install -y chromium; CI installs it)",
        allow_module_level=True,
    )


def colour_pixels(image: np.ndarray, colour: tuple[int, int, int], tol: int) -> int:
    """Pixels of an RGB image within ``tol`` of ``colour`` in every channel."""
    return int((np.abs(image.astype(int) - np.array(colour)).max(axis=2) <= tol).sum())


def map_drawn(png: bytes) -> dict[str, int]:
    """Counts of map colours in the map view and in the views on its right."""
    image = cv2.imdecode(np.frombuffer(png, np.uint8), cv2.IMREAD_COLOR)[:, :, ::-1]
    h, w, _ = image.shape
    left = image[int(0.06 * h) : int(0.95 * h), : int(0.58 * w)]
    right = image[int(0.06 * h) : int(0.95 * h), int(0.62 * w) :]
    return {
        "furniture": colour_pixels(left, FURNITURE_COLOR, 20),
        "walls": colour_pixels(left, WALL_COLOR, 10),
        "doors": colour_pixels(left, DOOR_COLOR, 20),
        "furniture_right": colour_pixels(right, FURNITURE_COLOR, 20),
    }


def readable(counts: dict[str, int]) -> bool:
    # thresholds: a 1600x1000 shot of the two-room home's map in its own view draws about
    # 8,000 furniture and 19,000 wall pixels; the viewer's automatic layout (no blueprint),
    # which squeezes the map into a small view beside pixel images, about 2,500 and 5,400
    return (
        counts["furniture"] >= 4000
        and counts["walls"] >= 10000
        and counts["doors"] >= 200
        and counts["furniture_right"] < counts["furniture"] / 10
    )


@pytest.fixture(scope="module")
def demo_recording(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("demo")
    done = subprocess.run(
        [
            sys.executable,
            "-m",
            "services.experiment",
            "--text",
            TEXT,
            "--scenario",
            "fork",
            "--out",
            str(out),
            "--no-progress",
        ],
        cwd=REPO,
        capture_output=True,
        text=True,
        timeout=240,
    )
    assert done.returncode == 0, done.stdout + done.stderr
    (path,) = (out / "recordings").glob("*.rrd")
    assert path.name.startswith("robot1-") and path.name.endswith("-fork.rrd")
    return path


def test_demo_recording_opens_in_the_web_viewer_with_the_map_readable(
    demo_recording: Path, tmp_path: Path
):
    web, grpc = free_port(), free_port()
    log = tmp_path / "view.log"
    env = {**os.environ, "BROWSER": "true"}  # the viewer must not try to open a browser
    server = subprocess.Popen(
        [
            "make",
            "-s",
            "view",
            f"FILE={demo_recording}",
            f"VIEW_PORT={web}",
            f"VIEW_GRPC_PORT={grpc}",
        ],
        cwd=REPO,
        env=env,
        stdout=open(log, "wb"),  # noqa: SIM115 - closed with the process
        stderr=subprocess.STDOUT,
        start_new_session=True,
    )
    try:
        deadline = time.monotonic() + 60
        while f"127.0.0.1:{web}" not in log.read_text() and time.monotonic() < deadline:
            assert server.poll() is None, log.read_text()
            time.sleep(0.2)
        listening = [c.laddr for c in psutil.net_connections("tcp") if c.status == "LISTEN"]
        for port in (web, grpc):  # bound to loopback only
            bound = [a.ip for a in listening if a.port == port]
            assert bound == ["127.0.0.1"], (port, bound)
        url = f"http://127.0.0.1:{web}/?url=rerun%2Bhttp%3A%2F%2F127.0.0.1%3A{grpc}%2Fproxy"
        counts: dict[str, int] = {}
        with Chromium(log=tmp_path / "chromium.log") as page:
            page.open(url)
            deadline = time.monotonic() + 150  # SwiftShader on a busy machine is slow
            while time.monotonic() < deadline:
                time.sleep(3)
                png = page.screenshot()
                counts = map_drawn(png)
                if readable(counts):
                    break
            (tmp_path / "viewer.png").write_bytes(png)
        assert readable(counts), (counts, tmp_path / "viewer.png")
    finally:
        os.killpg(server.pid, signal.SIGTERM)
        server.wait(20)
