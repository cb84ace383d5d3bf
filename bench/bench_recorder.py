"""The recorder under load: throughput, CPU, memory and threads over many trials.

A router and a real recorder process (``services.mesh`` launcher); synthetic but
schema-valid trials (``tests/recorder_load.py``: instruction, start, chunks, RDT chain,
``--ticks`` ticks of odometry, percepts, velocity command and behaviour, end, snapshot,
record) are published one after another, each waiting for its ``RecordingSaved`` as the
runner does. Per batch of ``--trials`` trials it prints the samples recorded per second of
wall time, the recorder's CPU seconds per 1,000 samples and its share of a core, and its
memory (RSS), threads and file descriptors after the batch: the last three should not grow
from batch to batch.

Usage: python -m bench.bench_recorder [--batches 3] [--trials 10] [--ticks 150]
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

from services.experiment.__main__ import free_endpoint
from services.mesh.__main__ import wait_alive
from services.mesh.processes import Launcher
from shared.bus import open_client
from tests.recorder_load import TrialLoad, process_stats


def main(argv: list[str] | None = None) -> list[dict]:
    """Prints the figures of every batch and returns them (one dict per batch)."""
    parser = argparse.ArgumentParser(prog="python -m bench.bench_recorder", description=__doc__)
    parser.add_argument("--batches", type=int, default=3)
    parser.add_argument("--trials", type=int, default=10, help="trials per batch")
    parser.add_argument("--ticks", type=int, default=150, help="ticks per trial (10 per sim s)")
    args = parser.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        router = free_endpoint()
        launcher = Launcher(router, run_dir=Path(tmp), recordings=Path(tmp) / "rec")
        launcher.start(names=["recorder"])
        try:
            wait_alive(router, ["recorder"])
            pid = launcher.procs["recorder"].pid
            session = open_client(router=router)
            load = TrialLoad(session, "benchrec")
            start = process_stats(pid)
            print(
                f"recorder at start: {start.rss_mb:.0f} MB, {start.threads} threads, "
                f"{start.fds} fds"
            )
            figures = []
            for batch in range(args.batches):
                before, t0, samples = process_stats(pid), time.perf_counter(), 0
                for i in range(args.trials):
                    samples += load.run(f"bench-{batch}-{i}", args.ticks).samples
                wall = time.perf_counter() - t0
                after = process_stats(pid)
                cpu = after.cpu_s - before.cpu_s
                print(
                    f"  batch {batch + 1}: {args.trials} trials, {samples} samples in "
                    f"{wall:5.2f} s ({samples / wall:6.0f} samples/s); recorder CPU "
                    f"{cpu / samples * 1e3:5.3f} s per 1000 samples, {cpu / wall:4.0%} of a "
                    f"core; after: {after.rss_mb:.0f} MB, {after.threads} threads, "
                    f"{after.fds} fds"
                )
                figures.append(
                    {
                        "trials": args.trials,
                        "samples": samples,
                        "wall_s": wall,
                        "samples_per_s": samples / wall,
                        "cpu_s_per_1000_samples": cpu / samples * 1e3,
                        "rss_mb": after.rss_mb,
                        "threads": after.threads,
                        "fds": after.fds,
                    }
                )
            load.close()
            session.close()
        finally:
            launcher.stop()
    return figures


if __name__ == "__main__":
    main()
