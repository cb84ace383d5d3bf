"""Live viewing: a trial's visual data streamed to a Rerun viewer over gRPC, best effort.

``python -m services.recorder --connect [URL]`` (default ``DEFAULT_VIEWER_URL``, loopback)
gives every recording file a second stream, to the viewer, with the same recording id and
blueprint. It carries the visual entities only (no ``raw/...``: a viewer does not need
them). Rerun's gRPC sink waits up to 5 s for a viewer that is not there (and rerun's clean-up of
closed streams flushes every stream, this one too), so a file gets a live stream only when
the viewer's port answers a TCP connect (a refused port answers at once; an unanswered
probe gives up after ``PROBE_TIMEOUT_S``; after a miss the viewer is not tried again for
``RETRY_S``), and connecting and disconnecting happen on a short-lived thread. A viewer
that goes away in the middle of a trial may pause the recorder once, for up to 5 s; the
file stays the record.
"""

from __future__ import annotations

import logging
import socket
import threading
import time
from urllib.parse import urlsplit

import rerun as rr
import rerun.blueprint as rrb

from services.recorder.blueprint import connect_with_blueprint
from services.recorder.rerun_streams import free_closed_streams

DEFAULT_VIEWER_URL = "rerun+http://127.0.0.1:9876/proxy"
PROBE_TIMEOUT_S = 0.2
RETRY_S = 5.0

log = logging.getLogger("fetch.recorder")


class ViewerProbe:
    """Whether the viewer at a URL is there now (remembering a miss for ``RETRY_S``)."""

    def __init__(self, url: str) -> None:
        self.url = url
        parts = urlsplit(url)
        self.address = (parts.hostname or "127.0.0.1", parts.port or 9876)
        self._missed_at: float | None = None
        self._warned = False

    def there(self) -> bool:
        now = time.monotonic()
        if self._missed_at is not None and now - self._missed_at < RETRY_S:
            return False
        try:
            with socket.create_connection(self.address, timeout=PROBE_TIMEOUT_S):
                pass
        except OSError as exc:
            self._missed_at = now
            if not self._warned:
                log.warning("no viewer at %s:%d (%s): recording to files only", *self.address, exc)
                self._warned = True
            return False
        self._missed_at, self._warned = None, False
        return True


class LiveStream:
    def __init__(self, rec: rr.RecordingStream, url: str) -> None:
        self.rec, self.url = rec, url
        self._connected = threading.Event()

    @classmethod
    def open(
        cls, url: str, application_id: str, recording_id: str, title: str, blueprint: rrb.Blueprint
    ) -> LiveStream:
        rec = rr.RecordingStream(application_id, recording_id=recording_id)
        live = cls(rec, url)
        rec.send_recording_name(title)
        threading.Thread(
            target=live._connect, args=(blueprint,), name="live-connect", daemon=True
        ).start()
        return live

    def _connect(self, blueprint: rrb.Blueprint) -> None:
        try:
            connect_with_blueprint(self.rec, self.url, blueprint)
        except Exception as exc:  # a viewer that is not there must not stop the recorder
            log.warning("live viewer at %s: %s", self.url, exc)
        finally:
            self._connected.set()

    def close(self) -> None:
        """Disconnect on a thread of its own (it may wait for an absent viewer)."""
        rec, self.rec = self.rec, None
        threading.Thread(
            target=_disconnect, args=(rec, self._connected), name="live-close", daemon=True
        ).start()


def _disconnect(rec: rr.RecordingStream, connected: threading.Event) -> None:
    connected.wait(30.0)
    try:
        rec.flush(timeout_sec=2.0)
    except Exception:  # noqa: BLE001 - the viewer went away: its data is in the file
        pass
    finally:
        rec.disconnect()
        del rec
        free_closed_streams()
