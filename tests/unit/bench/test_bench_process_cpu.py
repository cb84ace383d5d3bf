"""CPU, memory and threads read from /proc: the parsing, and a meter over real processes."""

from __future__ import annotations

import subprocess
import sys

from bench import process_cpu

# a command name with a space and a parenthesis, as /proc prints it
STAT = (
    "4242 (python -m x) y) S 1 4242 4242 0 -1 4194560 2000 0 0 0 "
    "250 75 0 0 20 0 11 0 100 1000000 5000 18446744073709551615"
)
STATUS = "Name:\tpython\nState:\tS (sleeping)\nVmRSS:\t  204800 kB\nThreads:\t11\n"


def test_cpu_is_utime_plus_stime_after_the_command_name():
    assert process_cpu.parse_stat_cpu_s(STAT, clk_tck=100) == 3.25


def test_status_gives_resident_memory_and_threads():
    s = process_cpu.parse_status(STATUS)
    assert s.threads == 11
    assert abs(s.rss_mb - 204800 * 1024 / 1e6) < 1e-9


def test_spent_leaves_out_what_was_not_read():
    got = process_cpu.spent({"a": 1.0, "b": None, "c": 2.0}, {"a": 3.5, "b": 4.0})
    assert got == {"a": 2.5, "b": None, "c": None}
    assert process_cpu.total(got) == 2.5


def test_a_process_that_is_gone_reads_none():
    proc = subprocess.Popen([sys.executable, "-c", "pass"])
    proc.wait()
    assert process_cpu.cpu_s(proc.pid) is None and process_cpu.status(proc.pid) is None


def test_the_meter_sees_a_busy_child_and_this_process():
    # the child spins until it has used 0.4 s of its own CPU, whatever the machine's load
    spin = "import time\nwhile time.process_time() < 0.4: pass\nprint('done', flush=True)"
    idle = "import sys; sys.stdin.read()"
    busy = subprocess.Popen([sys.executable, "-c", spin], stdout=subprocess.PIPE)
    lazy = subprocess.Popen([sys.executable, "-c", idle], stdin=subprocess.PIPE)
    try:
        meter = process_cpu.CpuMeter({"busy": busy.pid, "lazy": lazy.pid})
        meter.start()
        assert busy.stdout is not None and busy.stdout.readline() == b"done\n"
        cpu = meter.stop()  # before the busy child is reaped
        assert process_cpu.status(lazy.pid) is not None
    finally:
        busy.wait()
        lazy.communicate(b"")
    assert cpu["busy"] is not None and cpu["busy"] >= 0.2
    assert cpu["lazy"] is not None and cpu["lazy"] < cpu["busy"]
    assert cpu[process_cpu.SELF] is not None and cpu[process_cpu.SELF] >= 0.0
