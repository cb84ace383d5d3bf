"""``python -m services.ros2.bag FILE.rrd OUT [--storage sqlite3|mcap]``: a trial as a ROS 2 bag.

``make rosbag FILE=<recording>.rrd OUT=<dir>``. From the raw samples of the recording (the
messages as they crossed the bus) it writes a rosbag2 folder that ``ros2 bag`` and Foxglove
open, with

* ``/cmd_vel`` ``geometry_msgs/msg/Twist``: every velocity command of the trial;
* ``/odom`` ``nav_msgs/msg/Odometry``: every odometry sample (frame ``odom``, child
  ``base_link``);
* ``/instruction`` ``std_msgs/msg/String``: the trial's description, when it started.

Every message is logged at the trial's simulated time (nanoseconds from the trial's start,
the stamps of the odometry headers too), so a bag plays back as the robot moved, whatever
the wall clock did. Topics of another robot's samples (a recording holds one robot) and
samples that do not decode are left out and counted. The CDR is :mod:`services.ros2.cdr`;
the bag writer is rosbags'.
"""

from __future__ import annotations

import argparse
import sys
from dataclasses import dataclass, field
from pathlib import Path

from rosbags.rosbag2 import StoragePlugin, Writer
from rosbags.rosbag2.errors import WriterError

from services.ros2 import cdr
from services.ros2.recording import read_samples
from shared import keys
from shared.codec import decode
from shared.errors import DecodeError
from shared.schema import Odometry, TrialStart, VelocityCommand

BAG_VERSION = 9  # rosbag2's metadata version of Jazzy (Humble reads 8 and older: --version)
TOPICS = {
    keys.CMD_VEL: ("/cmd_vel", cdr.TWIST),
    keys.ODOM: ("/odom", cdr.ODOMETRY),
    keys.TRIAL_START: ("/instruction", cdr.STRING),
}
STORAGE = {"sqlite3": StoragePlugin.SQLITE3, "mcap": StoragePlugin.MCAP}


@dataclass
class Export:
    """What an export wrote: messages per topic, and samples left out."""

    counts: dict[str, int] = field(default_factory=lambda: {t: 0 for t, _ in TOPICS.values()})
    skipped: int = 0
    robot: str = ""


def _ns(stamp_s: float) -> int:
    return max(0, round(stamp_s * 1e9))


def _convert(stream: str, payload: bytes, key: str) -> tuple[int, bytes]:
    """(timestamp ns, CDR) of one bus sample of ``stream``."""
    if stream == keys.CMD_VEL:
        cmd = decode(payload, VelocityCommand, key)
        return _ns(cmd.stamp_s), cdr.twist_cdr(cmd.v_mps, cmd.w_radps)
    if stream == keys.ODOM:
        odom = decode(payload, Odometry, key)
        return _ns(odom.stamp_s), cdr.odometry_cdr(odom)
    start = decode(payload, TrialStart, key)
    return _ns(start.stamp_s), cdr.string_cdr(start.text)


def convert(recording: Path) -> tuple[list[tuple[str, int, bytes]], Export]:
    """The bag's messages of ``recording`` as (topic, timestamp ns, CDR), in arrival order."""
    result, messages = Export(), []
    for sample in read_samples(recording):
        try:
            robot, stream = keys.parse(sample.key)
        except ValueError:
            continue
        if stream not in TOPICS:
            continue
        if result.robot and robot != result.robot:
            result.skipped += 1
            continue
        try:
            stamp_ns, data = _convert(stream, sample.payload, sample.key)
        except DecodeError:
            result.skipped += 1
            continue
        result.robot = robot
        topic = TOPICS[stream][0]
        messages.append((topic, stamp_ns, data))
        result.counts[topic] += 1
    return messages, result


def export(
    recording: Path, out: Path, storage: str = "sqlite3", version: int = BAG_VERSION
) -> Export:
    """Write the bag of ``recording`` to the new folder ``out`` (none when the recording
    holds no trial samples); the :class:`Export`."""
    messages, result = convert(recording)
    if not messages:
        return result
    writer = Writer(out, version=version, storage_plugin=STORAGE[storage])
    writer.open()
    try:
        conns = {
            topic: writer.add_connection(
                topic, ros_type, typestore=cdr.STORE, rihs01=cdr.type_hash(ros_type)
            )
            for topic, ros_type in TOPICS.values()
        }
        for topic, stamp_ns, data in messages:
            writer.write(conns[topic], stamp_ns, data)
    finally:
        writer.close()
    return result


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m services.ros2.bag", description=__doc__)
    p.add_argument("recording", type=Path, help="a trial's .rrd recording")
    p.add_argument("out", type=Path, help="the bag folder to create (must not exist)")
    p.add_argument("--storage", choices=sorted(STORAGE), default="sqlite3")
    p.add_argument(
        "--version", type=int, choices=(8, 9), default=BAG_VERSION, help="rosbag2 metadata version"
    )
    args = p.parse_args(argv)
    if not args.recording.is_file():
        print(f"rosbag: no recording at {args.recording}", file=sys.stderr)
        return 1
    if args.out.exists():
        print(f"rosbag: {args.out} exists; give a new folder", file=sys.stderr)
        return 1
    try:
        result = export(args.recording, args.out, args.storage, args.version)
    except (OSError, ValueError, WriterError) as exc:
        print(f"rosbag: cannot export {args.recording}: {exc}", file=sys.stderr)
        return 1
    if not any(result.counts.values()):
        print(f"rosbag: {args.recording} holds no trial samples; nothing written", file=sys.stderr)
        return 1
    topics = ", ".join(f"{t} {n}" for t, n in result.counts.items())
    print(f"wrote {args.out} (robot {result.robot}): {topics}; {result.skipped} samples left out")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
