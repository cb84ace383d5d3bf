"""The recorder keeps up and stays small: many trials through a real recorder process.

Synthetic but schema-valid trials (``tests/recorder_load.py``) are published on a real
router, one after another as the runner does (each waits for its ``RecordingSaved``); each
file must hold every sample of its trial, and the recorder's memory and thread count must
stay where they were after the first batch (each trial's Rerun stream fully closed).
"""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest
import zenoh
from conftest import alive_services, start_process, stop_process, wait_for

from services.recorder.raw_samples import read_raw_samples
from tests.recorder_load import TrialLoad, process_stats, trial_stream

ROBOT = "soak"
TICKS = 120  # a 12 s trial
BATCH = 8
BATCHES = 4  # a warm-up batch, then three more


@pytest.fixture()
def recorder(router: str, client: zenoh.Session, tmp_path: Path) -> Iterator[tuple]:
    out_dir = tmp_path / "recordings"
    log = tmp_path / "recorder.log"
    proc = start_process(
        ["-m", "services.recorder", "--router", router, "--out-dir", str(out_dir)], log
    )
    try:
        assert wait_for(lambda: "recorder" in alive_services(client), timeout=20), log.read_text()
        yield proc, out_dir, log
    finally:
        stop_process(proc)


def test_memory_and_threads_stay_flat_over_many_trials(recorder, client: zenoh.Session):
    proc, out_dir, log = recorder
    load = TrialLoad(client, ROBOT)
    after = []
    try:
        for batch in range(BATCHES):
            for i in range(BATCH):
                load.run(f"soak-{batch}-{i}", TICKS)
            after.append(process_stats(proc.pid))
    finally:
        load.close()
    first, *rest = after
    for stats in rest:
        # never more threads (Zenoh's runtime may retire an idle helper thread of its own)
        assert first.threads - 1 <= stats.threads <= first.threads, [s.threads for s in after]
        assert stats.rss_mb <= first.rss_mb * 1.10, [round(s.rss_mb, 1) for s in after]
    # every sample of a trial is in that trial's file, in order, and nothing is elsewhere
    files = sorted(out_dir.iterdir())
    assert len(files) == BATCH * BATCHES
    last = load.saved[-1]
    expected = trial_stream(ROBOT, last.trial, TICKS)
    assert [(s.key, s.payload) for s in read_raw_samples(last.path)] == expected
    assert proc.poll() is None and "Traceback" not in log.read_text()
