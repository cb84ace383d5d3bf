"""Running a list of trials and writing their records: through the mesh, several robots at
once (:func:`run_trials`), or on the in-memory bus in one process (:func:`run_in_process`);
each record is one flushed line of trials.jsonl, written once the trial's recording is
saved (through the mesh, while the robot already runs its next trial)."""

from __future__ import annotations

import json
import queue
import sys
import threading
from pathlib import Path

from tqdm import tqdm

from services.experiment.client import MeshClient, Recorded
from services.experiment.inprocess import InMemoryMesh
from services.experiment.watch import TrialRequest
from shared.bus import open_client
from shared.codec import to_dict
from shared.schema import TrialRecord
from shared.worlds import Worlds

RECORD_SKIP = ("schema", "robot", "trial", "stamp_s")  # the bus envelope, not the record


def run_trials(
    router: str,
    default_world: str,
    reqs: list[TrialRequest],
    robots: int,
    out_file: Path,
    timeout_s: float,
    progress: bool,
    worlds: Worlds | None = None,
    retries: int = 1,
) -> list[dict]:
    """Run ``reqs`` on ``robots`` robots at once; every record is a flushed line; an
    aborted trial is run again up to ``retries`` times."""
    todo: queue.Queue[TrialRequest] = queue.Queue()
    for r in reqs:
        todo.put(r)
    records: list[dict] = []
    lock = threading.Lock()
    bar = tqdm(total=len(reqs), disable=not progress, unit="trial", file=sys.stderr)
    session = open_client(router=router)
    try:
        with open(out_file, "a", encoding="utf-8") as out:

            def write(rec: TrialRecord) -> None:
                line = record_line(rec)
                with lock:
                    out.write(json.dumps(line, allow_nan=False) + "\n")
                    out.flush()
                    records.append(line)
                    bar.update(1)
                    bar.set_postfix(ok=sum(r["success"] for r in records))

            def worker(robot: str) -> None:
                client = MeshClient(session, robot, default_world, worlds)
                # a record is written once its recording is saved; the robot's next trial
                # does not wait for that (the recorder closes the file meanwhile)
                waiting: list[Recorded] = []
                try:
                    while True:
                        try:
                            req = todo.get_nowait()
                        except queue.Empty:
                            break
                        waiting.append(client.run_retrying(req, retries, timeout_s=timeout_s))
                        while waiting and client.ready(waiting[0]):
                            write(client.recorded(waiting.pop(0)))
                    for ran in waiting:
                        write(client.recorded(ran))
                finally:
                    client.close()

            threads = [
                threading.Thread(target=worker, args=(f"robot{k + 1}",), daemon=True)
                for k in range(robots)
            ]
            for t in threads:
                t.start()
            for t in threads:
                t.join()
    finally:
        bar.close()
        session.close()
    return records


def record_line(rec: TrialRecord) -> dict:
    """A record as one line of trials.jsonl (the bus envelope dropped, the robot kept)."""
    line = {k: v for k, v in to_dict(rec).items() if k not in RECORD_SKIP}
    line["robot"] = rec.robot
    return line


def run_in_process(worlds: Worlds, reqs: list[TrialRequest], out_file: Path) -> list[dict]:
    """The same trials on the in-memory bus: the same nodes in one process, no Zenoh."""
    records = []
    mesh = InMemoryMesh(worlds)
    try:
        with open(out_file, "a", encoding="utf-8") as out:
            for req in reqs:
                line = record_line(mesh.run(req))
                out.write(json.dumps(line, allow_nan=False) + "\n")
                out.flush()
                records.append(line)
    finally:
        mesh.close()
    return records
