"""Freeing the Rerun streams the recorder has closed.

rerun keeps a dropped ``RecordingStream`` (its batcher and sink threads, its buffers) until
``flush_and_cleanup_orphaned_recordings`` runs, which ``rr.init`` does and nothing else
in the SDK: one left per trial file would add two threads and about 1 MB per trial for the
life of the process. That call flushes every stream first, a live one too, which may fail
when a viewer has gone away: it is never fatal.

rerun also keeps each stream's position on its timelines per thread, keyed by the stream,
after the stream is gone (about 0.7 kB each): :func:`forget_time` clears it, on the thread
that set it, before a stream is dropped (what then stays is a few hundred bytes).
"""

from __future__ import annotations

import logging

import rerun as rr
from rerun import bindings

log = logging.getLogger("fetch.recorder")


def free_closed_streams() -> None:
    try:
        bindings.flush_and_cleanup_orphaned_recordings()
    except Exception as exc:  # noqa: BLE001 - a live viewer gone away: the files are fine
        log.warning("rerun clean-up: %s", exc)


def forget_time(rec: rr.RecordingStream) -> None:
    """Clear ``rec``'s timeline positions on this thread (before it is dropped)."""
    try:
        rec.reset_time()
    except Exception as exc:  # noqa: BLE001 - a stream already shut down holds nothing
        log.debug("rerun reset_time: %s", exc)
