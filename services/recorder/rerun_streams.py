"""Freeing the Rerun streams the recorder has closed.

rerun keeps a dropped ``RecordingStream`` (its batcher and sink threads, its buffers) until
``flush_and_cleanup_orphaned_recordings`` runs, which ``rr.init`` does and nothing else
in the SDK: one left per trial file would add two threads and about 1 MB per trial for the
life of the process. That call flushes every stream first, a live one too, which may fail
when a viewer has gone away: it is never fatal.
"""

from __future__ import annotations

import logging

from rerun import bindings

log = logging.getLogger("fetch.recorder")


def free_closed_streams() -> None:
    try:
        bindings.flush_and_cleanup_orphaned_recordings()
    except Exception as exc:  # noqa: BLE001 - a live viewer gone away: the files are fine
        log.warning("rerun clean-up: %s", exc)
