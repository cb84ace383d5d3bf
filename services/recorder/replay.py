"""``python -m services.recorder.replay FILE.rrd [--speed 1.0] [--record DIR] [--namespace NS]``.

Publishes the raw samples of a recording again, in their arrival order, from a client
session. The gap between two samples is their arrival gap divided by ``--speed``;
``--speed 0`` publishes as fast as possible. ``--only-stream odom percepts`` keeps those
streams (``error`` keeps every ``error/<service>``). Samples whose payload was cut when
recorded are skipped.

The samples go into the Zenoh namespace ``--namespace`` (default ``replay``): on the wire
``fetch/robot1/odom`` travels as ``replay/fetch/robot1/odom``, which no live service (and no
live recorder) subscribes to, so a running mesh does not run the trial again. ``--record
DIR`` starts a recorder of that namespace (``python -m services.recorder --namespace NS``)
for the replay, waits for the file of every trial replayed, stops it and names the files:
the new recording holds the same samples as the original, in the same order.
``--namespace ""`` publishes on the live keys, for driving live services on purpose.
"""

from __future__ import annotations

import argparse
import logging
import os
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Callable, Iterable, Sequence
from pathlib import Path

import zenoh

from services.recorder.raw_samples import RawSample, read_raw_samples
from shared import keys
from shared.bus import add_bus_arguments, describe_links, open_client, setup_logging
from shared.codec import decode
from shared.errors import DecodeError
from shared.schema import RecordingSaved
from shared.worlds import add_world_arguments

log = logging.getLogger("fetch.replay")

LINGER_S = 0.3  # let the last samples leave before the session closes
DEFAULT_NAMESPACE = "replay"
REPO = Path(__file__).resolve().parents[2]
RECORDER_START_S = 30.0  # for the replay's recorder to declare itself
RECORDER_FILES_S = 30.0  # for it to close the file of every replayed trial


def stream_of(key_expr: str) -> str:
    try:
        return keys.parse(key_expr)[1]
    except ValueError:
        return ""


def select_streams(samples: Iterable[RawSample], only: Sequence[str] | None) -> list[RawSample]:
    """Samples whose stream is one of ``only`` or below one (``error`` -> ``error/x``)."""
    if not only:
        return list(samples)
    prefixes = tuple(s.strip("/") for s in only)
    return [
        s
        for s in samples
        if any(stream_of(s.key) == p or stream_of(s.key).startswith(p + "/") for p in prefixes)
    ]


def trial_records(samples: Iterable[RawSample]) -> int:
    """How many trial files a recorder closes on these samples (one per ``trial/record``)."""
    return sum(1 for s in samples if s.complete and stream_of(s.key) == keys.TRIAL_RECORD)


def recorder_command(args: argparse.Namespace, namespace: str) -> list[str]:
    """The replay's own recorder: the same bus, the namespace, the record folder (paths
    made absolute: it runs from the project's folder)."""
    homes = os.pathsep.join(_absolute(h) for h in str(args.homes or "").split(os.pathsep) if h)
    command = [sys.executable, "-m", "services.recorder", "--namespace", namespace]
    command += ["--out-dir", _absolute(args.record), "--world", _absolute(args.world)]
    command += ["--homes", homes]
    if args.router:
        command += ["--router", args.router]
    if args.zenoh_config:
        command += ["--zenoh-config", _absolute(args.zenoh_config)]
    return [*command, "--log-level", args.log_level]


def _absolute(path: str | Path) -> str:
    return str(Path(path).resolve())


def replay(
    samples: Sequence[RawSample],
    put: Callable[[str, bytes], None],
    speed: float,
    wait: Callable[[float], bool],
    clock: Callable[[], float] = time.monotonic,
) -> int:
    """Publish ``samples`` in order, paced by their arrival times; returns how many were sent.

    ``wait(seconds)`` sleeps and returns True when replay should stop. Pacing follows a
    schedule from the first sample (no drift); wall-clock jumps backwards give no wait.
    """
    sent = 0
    start_clock, first_wall = clock(), samples[0].wall_s if samples else 0.0
    for sample in samples:
        if not sample.complete:
            log.warning("skipping %s #%d: payload was cut when recorded", sample.key, sample.seq)
            continue
        if speed > 0:
            due = start_clock + max(0.0, sample.wall_s - first_wall) / speed
            delay = due - clock()
            if delay > 0 and wait(delay):
                break
        put(sample.key, sample.payload)
        sent += 1
    return sent


class ReplayRecorder:
    """A recorder process of the replay's namespace, and the files it announces."""

    def __init__(self, session: zenoh.Session, command: list[str], out_dir: Path) -> None:
        self.out_dir = out_dir
        self.saved: list[RecordingSaved] = []
        self._lock = threading.Lock()
        self._sub = session.declare_subscriber(keys.key(keys.ANY, keys.RECORDING), self._on_saved)
        out_dir.mkdir(parents=True, exist_ok=True)
        self.log_path = out_dir / "recorder.log"
        with open(self.log_path, "ab") as log_file:
            self.proc = subprocess.Popen(
                command,
                cwd=REPO,
                stdout=log_file,
                stderr=subprocess.STDOUT,
                stdin=subprocess.DEVNULL,
            )

    def _on_saved(self, sample: zenoh.Sample) -> None:
        try:
            saved = decode(sample.payload.to_bytes(), RecordingSaved, str(sample.key_expr))
        except DecodeError:
            return  # e.g. a replayed sample of an untracked file: not this recorder's
        if Path(saved.path).parent.resolve() == self.out_dir.resolve():
            with self._lock:
                self.saved.append(saved)

    def files(self) -> list[RecordingSaved]:
        with self._lock:
            return list(self.saved)

    def wait_up(self, session: zenoh.Session, stop: threading.Event) -> bool:
        deadline = time.monotonic() + RECORDER_START_S
        while time.monotonic() < deadline and self.proc.poll() is None:
            replies = session.liveliness().get(keys.alive("recorder"), timeout=1.0)
            if any(r.ok is not None for r in replies):
                return True
            if stop.wait(0.1):
                return False
        return False

    def wait_files(self, count: int, stop: threading.Event) -> bool:
        deadline = time.monotonic() + RECORDER_FILES_S
        while len(self.files()) < count and time.monotonic() < deadline:
            if self.proc.poll() is not None or stop.wait(0.05):
                break
        return len(self.files()) >= count

    def stop(self) -> int | None:
        """SIGTERM (the recorder closes every file it holds, footers written)."""
        self._sub.undeclare()
        if self.proc.poll() is None:
            self.proc.terminate()
            try:
                self.proc.wait(15)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait(5)
        return self.proc.returncode


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m services.recorder.replay",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("file", help="a recording (.rrd) written by the recorder")
    parser.add_argument(
        "--speed",
        type=float,
        default=1.0,
        help="pacing factor (2 = twice as fast; 0 = as fast as possible)",
    )
    parser.add_argument(
        "--only-stream",
        nargs="+",
        action="extend",
        default=None,
        metavar="STREAM",
        help="replay only these streams (e.g. odom cmd_vel)",
    )
    parser.add_argument(
        "--namespace",
        default=DEFAULT_NAMESPACE,
        help=f'Zenoh namespace of the replay (default {DEFAULT_NAMESPACE}; "" = the live keys)',
    )
    parser.add_argument(
        "--record",
        type=Path,
        default=None,
        metavar="DIR",
        help="record the replay into DIR with a recorder of the namespace",
    )
    add_world_arguments(parser)  # for the map of --record's recorder
    add_bus_arguments(parser)
    args = parser.parse_args(argv)
    setup_logging(args.log_level)
    if args.speed < 0:
        parser.error("--speed must be >= 0")
    try:
        namespace = keys.namespace(args.namespace) if args.namespace else ""
    except ValueError as exc:
        parser.error(str(exc))
    if args.record is not None and not namespace:
        parser.error("--record needs a namespace: the live recorder already hears live keys")
    try:
        samples = select_streams(read_raw_samples(args.file), args.only_stream)
    except Exception as exc:  # rerun raises several types for a missing or broken file
        print(f"error: cannot read {args.file}: {exc}", file=sys.stderr)
        return 2
    stop = threading.Event()
    for sig in (signal.SIGTERM, signal.SIGINT):
        signal.signal(sig, lambda *_: stop.set())
    session = open_client(args.router, args.zenoh_config, namespace or None)
    publishers: dict[str, zenoh.Publisher] = {}
    recorder: ReplayRecorder | None = None

    def put(key_expr: str, payload: bytes) -> None:
        try:
            pub = publishers.get(key_expr)
            if pub is None:
                pub = publishers[key_expr] = session.declare_publisher(
                    key_expr, congestion_control=zenoh.CongestionControl.BLOCK
                )
            pub.put(payload)
        except Exception as exc:  # one bad key must not end the replay
            log.warning("could not publish on %s: %s", key_expr, exc)

    where = f"namespace {namespace}" if namespace else "the live keys"
    code = 0
    try:
        if args.record is not None:
            recorder = ReplayRecorder(session, recorder_command(args, namespace), args.record)
            if not recorder.wait_up(session, stop):
                print(
                    f"error: the replay's recorder did not start; see {recorder.log_path}",
                    file=sys.stderr,
                )
                return 1
        log.info(
            "replaying %d samples from %s into %s (speed %g), connected %s",
            len(samples),
            args.file,
            where,
            args.speed,
            describe_links(session),
        )
        sent = replay(samples, put, args.speed, stop.wait)
        stop.wait(LINGER_S)
        log.info("replayed %d of %d samples from %s into %s", sent, len(samples), args.file, where)
        if recorder is not None and not stop.is_set():
            expected = trial_records(samples)
            if not recorder.wait_files(expected, stop):
                code = 1
                print(
                    f"error: {len(recorder.files())} of {expected} trial files were saved;"
                    f" see {recorder.log_path}",
                    file=sys.stderr,
                )
    finally:
        if recorder is not None:
            recorder.stop()
        for pub in publishers.values():
            pub.undeclare()
        session.close()
    if recorder is not None:
        for saved in recorder.files():
            print(f"recorded {saved.path} ({saved.samples} samples)")
    return code


if __name__ == "__main__":
    raise SystemExit(main())
