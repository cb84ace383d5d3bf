"""Live viewing: a trial's visual data streamed to a Rerun viewer over gRPC, best effort.

``python -m services.recorder --connect [URL]`` (default ``DEFAULT_VIEWER_URL``, loopback)
gives every recording file a second stream, to the viewer, with the same recording id and
blueprint. It carries the visual entities only (no ``raw/...``: a viewer does not need
them). Rerun's gRPC sink waits up to 5 s for a viewer that is not there, when it connects
and when it disconnects, so both happen on a short-lived thread: the recorder itself never
waits for a viewer, and the file stays the record.
"""

from __future__ import annotations

import logging
import threading

import rerun as rr
import rerun.blueprint as rrb
from rerun import bindings

from services.recorder.blueprint import connect_with_blueprint

DEFAULT_VIEWER_URL = "rerun+http://127.0.0.1:9876/proxy"

log = logging.getLogger("fetch.recorder")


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
        bindings.flush_and_cleanup_orphaned_recordings()
