"""CPU seconds, memory and threads of a set of processes over an interval, read from /proc.

No Zenoh here. A process's CPU is ``utime + stime`` of ``/proc/<pid>/stat`` (every thread
of the process, those that ended included), in clock ticks of ``SC_CLK_TCK``; this
process's own is :func:`resource.getrusage` (``RUSAGE_SELF``: all its threads). Memory is
``VmRSS`` of ``/proc/<pid>/status`` and the thread count its ``Threads`` line.

:class:`CpuMeter` takes the figures of named pids at :meth:`~CpuMeter.start` and gives each
one's CPU seconds spent since at :meth:`~CpuMeter.stop`; a process that is gone by then (a
restarted service has a new pid) reads ``None`` rather than a wrong number.
"""

from __future__ import annotations

import os
import resource
from dataclasses import dataclass

CLK_TCK = os.sysconf("SC_CLK_TCK")
SELF = "runner"  # the name this process's own CPU is reported under


def parse_stat_cpu_s(stat: str, clk_tck: int = CLK_TCK) -> float:
    """utime + stime in seconds from the text of ``/proc/<pid>/stat``. The command name
    (field 2, in parentheses) may hold spaces, so fields are counted after its ``)``:
    utime and stime are fields 14 and 15 of the line, 12 and 13 after the name."""
    fields = stat.rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / clk_tck


@dataclass(frozen=True, kw_only=True)
class Status:
    """A process's resident memory (MB, 10^6 bytes) and thread count."""

    rss_mb: float
    threads: int


def parse_status(text: str) -> Status:
    """``VmRSS`` (kB) and ``Threads`` of the text of ``/proc/<pid>/status``."""
    values: dict[str, str] = {}
    for line in text.splitlines():
        name, _, value = line.partition(":")
        values[name] = value.strip()
    rss_kb = int(values.get("VmRSS", "0 kB").split()[0])
    return Status(rss_mb=rss_kb * 1024 / 1e6, threads=int(values.get("Threads", "0")))


def cpu_s(pid: int) -> float | None:
    """CPU seconds a live process has used, or None when it is gone."""
    try:
        with open(f"/proc/{pid}/stat", encoding="ascii", errors="replace") as f:
            return parse_stat_cpu_s(f.read())
    except (OSError, IndexError, ValueError):
        return None


def status(pid: int) -> Status | None:
    """A live process's memory and threads, or None when it is gone."""
    try:
        with open(f"/proc/{pid}/status", encoding="ascii", errors="replace") as f:
            return parse_status(f.read())
    except (OSError, ValueError):
        return None


def self_cpu_s() -> float:
    """CPU seconds of this process, every thread (user + system)."""
    use = resource.getrusage(resource.RUSAGE_SELF)
    return use.ru_utime + use.ru_stime


def spent(
    before: dict[str, float | None], after: dict[str, float | None]
) -> dict[str, float | None]:
    """Per name, ``after - before``; None where either reading is missing."""
    out: dict[str, float | None] = {}
    for name, b in before.items():
        a = after.get(name)
        out[name] = None if a is None or b is None else max(0.0, a - b)
    return out


def total(cpu: dict[str, float | None]) -> float:
    """The sum of the figures that were read (a missing one counts nothing)."""
    return sum(v for v in cpu.values() if v is not None)


class CpuMeter:
    """CPU of named processes, and of this one (as ``runner``), over one interval."""

    def __init__(self, pids: dict[str, int], include_self: bool = True) -> None:
        self.pids = dict(pids)
        self.include_self = include_self
        self._before: dict[str, float | None] = {}

    def read(self) -> dict[str, float | None]:
        """Every process's CPU seconds so far."""
        now: dict[str, float | None] = {n: cpu_s(p) for n, p in self.pids.items()}
        if self.include_self:
            now[SELF] = self_cpu_s()
        return now

    def start(self) -> None:
        self._before = self.read()

    def stop(self) -> dict[str, float | None]:
        """CPU seconds per process since :meth:`start`."""
        return spent(self._before, self.read())
