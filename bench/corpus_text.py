"""The corpus figures of ``make bench`` (``bench/bench_corpus.py``'s dict) as text lines.

Pure formatting: tables of CPU seconds per trial by process, wall and CPU ratios to the
in-process run, the recorder after each run, the hop latencies beside the round-trip floor,
the scale table, and the speed targets as PASS / FAIL lines.
"""

from __future__ import annotations

from bench.figures import PROCESSES

HOP_NODES = {
    "cmd_vel->odom": "simulator",
    "odom->percepts": "perception",
    "percepts->cmd_vel": "planner (+ reasoner)",
}


def _cpu(value: float | None) -> str:
    return "     -" if value is None else f"{value:6.3f}"


def corpus_lines(d: dict) -> list[str]:
    """Every line of the corpus section."""
    local = d["in_process"]
    lines = [
        f"{d['trials']} trials of {d['corpus']}, {d['mode']} mode; {d['cpu_count']} CPUs; "
        f"default robots: {d['default_robots']['rule']}",
        f"in one process (same nodes, in-memory bus): {local['wall_s']:6.1f} s wall, "
        f"{local['cpu_s']:6.1f} s CPU ({local['cpu_s_per_trial']:.3f} s per trial), "
        f"{local['succeeded']}/{local['trials']} succeeded",
        "",
        "run                                  robots  wall s  trials/s  wall/in-proc  "
        "CPU/in-proc  cores busy  identical",
    ]
    for r in d["runs"]:
        lines.append(_run_row(r))
    lines += ["", f"{'CPU s per trial':26s}" + "".join(f"{p:>11s}" for p in PROCESSES) + "    all"]
    lines.append(
        f"{'in one process':26s}"
        + " " * 11 * (len(PROCESSES) - 1)
        + f"{local['cpu_s_per_trial']:11.3f} {local['cpu_s_per_trial']:6.3f}"
    )
    for r in d["runs"]:
        per = r["cpu_s_per_trial"]
        lines.append(
            f"{r['label'][:25]:26s}"
            + "".join(f"{_cpu(per.get(p)):>11s}" for p in PROCESSES)
            + f" {r['total_cpu_s_per_trial']:6.3f}"
        )
    rec = d["recorder"]
    after = ", ".join(f"{a['rss_mb']:.0f} MB / {a['threads']} threads" for a in rec["after"])
    lines += [
        "",
        f"recorder after each of the three runs (one process): {after}; "
        f"after third / after first {rec['rss_ratio']:.3f}",
        "",
    ]
    lines += hop_lines(d["hops"])
    lines += [""] + scale_lines(d["scale"])
    lines += ["", "speed targets (printed, not asserted):"]
    lines += [f"  {'PASS' if b['pass'] else 'FAIL'} {b['bar']}: {b['shown']}" for b in d["bars"]]
    return lines


def _run_row(r: dict) -> str:
    return (
        f"{r['label'][:36]:36s} {r['robots']:6d} {r['wall_s']:7.1f} {r['trials_per_s']:9.2f} "
        f"{r['wall_ratio']:12.2f}x {r['cpu_ratio']:11.2f}x {r['cores_busy']:10.2f}  "
        f"{r['identical']}/{r['trials']}"
    )


def hop_lines(h: dict) -> list[str]:
    floor = h["floor"]
    lines = [
        f"per-tick latency of each hop, {h['robot']} alone, {h['trials']} trials (a passive "
        f"subscriber of fetch/** in the runner saw {h['samples_seen']} samples; records "
        f"identical {h['identical']}/{h['trials']}; {h['wall_s']:.1f} s wall):"
    ]
    for hop, ms in h["median_ms"].items():
        node = HOP_NODES.get(hop, "")
        lines.append(
            f"  {hop:18s} {node:22s} median {ms:6.2f} ms, mean {h['mean_ms'][hop]:6.2f} ms"
            f"  ({h['count'][hop]} ticks)"
        )
    lines.append(f"  {'one tick':41s} {h['tick_ms']:6.2f} ms")
    lines.append(
        f"  floor: Python -> router -> Python round trip, median {floor['median_us']:.0f} µs "
        f"(p90 {floor['p90_us']:.0f} µs; one leg {floor['hop_us']:.0f} µs), "
        f"{floor['count']} round trips"
    )
    return lines


def scale_lines(scale: list[dict]) -> list[str]:
    n = scale[0]["trials"] if scale else 0
    lines = [
        f"scale: the first {n} trials with more robots in flight",
        "robots  wall s  trials/s  CPU s/trial (all)  cores busy  identical",
    ]
    for r in scale:
        lines.append(
            f"{r['robots']:6d} {r['wall_s']:7.1f} {r['trials_per_s']:9.2f} "
            f"{r['total_cpu_s_per_trial']:18.3f} {r['cores_busy']:11.2f}  "
            f"{r['identical']}/{r['trials']}"
        )
    return lines
