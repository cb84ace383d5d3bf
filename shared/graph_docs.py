"""The docs generated from the graph file: the README's key table and the node table of
``docs/protocol.md``. ``python -m shared.graph_docs`` rewrites them in place between their
markers; ``--check`` exits 1 (and says which) when a file differs from the graph."""

from __future__ import annotations

import argparse
import dataclasses
import sys
from pathlib import Path

from shared import keys
from shared.graph import ALL, RAW, TYPES, Graph, load_graph
from shared.schema import Message

REPO = Path(__file__).resolve().parent.parent
COMMON = {f.name for f in dataclasses.fields(Message)}
TEXT_NOTE = {"Instruction": " or UTF-8 text"}


def _fields(type_name: str) -> str:
    if type_name == RAW:
        return "every sample, undecoded"
    cls = TYPES[type_name]
    names = [f.name for f in dataclasses.fields(cls) if f.name not in COMMON]
    return f"`{type_name}` {{{', '.join(names)}}}{TEXT_NOTE.get(type_name, '')}"


def _streams(graph: Graph) -> list[str]:
    seen: list[str] = []
    for n in graph.nodes:
        for s in (*n.inputs, *n.outputs, *n.queryables):
            if s != ALL and s not in seen:
                seen.append(s)
    return seen


def key_table(graph: Graph) -> str:
    rows = ["| key expression | message (`shared/schema.py`) | from | to |", "|---|---|---|---|"]
    for stream in _streams(graph):
        key = f"`{keys.ROOT}/<robot>/{stream}`"
        ask = [n.id for n in graph.nodes if stream in n.queries]
        answer = [n.id for n in graph.nodes if stream in n.queryables]
        if answer:
            req, rep = next(n.queryables[stream] for n in graph.nodes if stream in n.queryables)
            rows.append(
                f"| {key} (queryable) | {_fields(req)} → {_fields(rep)} | "
                f"{', '.join(ask)} | {', '.join(answer)} |"
            )
            continue
        types = {n.outputs.get(stream) or n.inputs.get(stream) for n in graph.nodes} - {None}
        pubs = graph.publishers(stream)
        subs = [
            n for n in graph.subscribers(stream) if n not in pubs or stream in graph.node(n).inputs
        ]
        rows.append(
            f"| {key} | {_fields(sorted(types)[0])} | {', '.join(pubs)} | {', '.join(subs)} |"
        )
    for n in graph.nodes:
        for topic, typ in [*n.ros2_inputs.items(), *n.ros2_outputs.items()]:
            mine, other = (n.id, "ROS 2") if topic in n.ros2_outputs else ("ROS 2", n.id)
            rmw = f"<domain>/[<namespace>/]{topic}/{keys.dds_type_name(typ)}/RIHS01_…"
            rows.append(
                f"| `[<namespace>/]{topic}`, or rmw_zenoh's `{rmw}` | ROS 2 CDR `{typ}` "
                f"(docs/ros2.md) | {mine} | {other} |"
            )
    rows.append(
        f"| `{keys.ROOT}/<robot>/{keys.ERROR}/<node>` | {_fields('ErrorEvent')} | every node | "
        f"{', '.join(n.id for n in graph.nodes if ALL in n.inputs)}, you |"
    )
    rows.append(
        f"| `{keys.ROOT}/{keys.ALIVE}/<node>` | liveliness token | every node | `make status` |"
    )
    return "\n".join(rows)


def node_table(graph: Graph) -> str:
    rows = ["| node | what it does | inputs | outputs | process |", "|---|---|---|---|---|"]
    for n in graph.nodes:
        ins = [f"`{s}`" for s in n.inputs] + [f"`{s}` (answers)" for s in n.queryables]
        ins += [f"`{t}` (ROS 2)" for t in n.ros2_inputs]
        outs = [f"`{s}`" for s in n.outputs] + [f"`{s}` (asks)" for s in n.queries]
        outs += [f"`{t}` (ROS 2)" for t in n.ros2_outputs]
        kind = "" if n.launch else " (optional)" if n.node else " (a client)"
        proc = f"`python -m {n.module}`{kind}"
        rows.append(f"| {n.id} | {n.about} | {', '.join(ins)} | {', '.join(outs)} | {proc} |")
    return "\n".join(rows)


TARGETS = {
    REPO / "README.md": {"keys": key_table},
    REPO / "docs" / "protocol.md": {"nodes": node_table, "keys": key_table},
}


def render(text: str, graph: Graph, parts: dict) -> str:
    for name, fn in parts.items():
        begin, end = f"<!-- graph:{name} -->", f"<!-- /graph:{name} -->"
        i, j = text.find(begin), text.find(end)
        if i < 0 or j < i:
            raise ValueError(f"markers {begin} ... {end} not found")
        text = text[: i + len(begin)] + "\n" + fn(graph) + "\n" + text[j:]
    return text


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m shared.graph_docs", description=__doc__)
    p.add_argument("--check", action="store_true", help="only say whether the docs are current")
    args = p.parse_args(argv)
    graph = load_graph()
    stale = []
    for path, parts in TARGETS.items():
        text = path.read_text(encoding="utf-8")
        new = render(text, graph, parts)
        if new != text:
            stale.append(path)
            if not args.check:
                path.write_text(new, encoding="utf-8")
    if args.check and stale:
        print("out of date with deploy/graph.yaml: " + ", ".join(map(str, stale)), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
