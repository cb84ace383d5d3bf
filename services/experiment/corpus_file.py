"""A corpus file (JSONL: one trial per line, ``id``, ``scenario``, ``text`` and optional
``world``, ``withheld``, ``object``, ``instruction``, ``landmark``, ``gold``) read into trial
requests; a broken line is a clear error naming it (:class:`shared.errors.CorpusError`)."""

from __future__ import annotations

import json
from pathlib import Path

from services.experiment.watch import TrialRequest
from shared.errors import CorpusError, UnknownId, WorldFileError
from shared.worlds import Worlds


def load_corpus(path: Path, mode: str, worlds: Worlds) -> list[TrialRequest]:
    """Trial requests from a JSONL corpus; a broken line is a clear error naming it."""
    reqs: list[TrialRequest] = []
    seen: set[str] = set()
    try:
        lines = path.read_text(encoding="utf-8").splitlines()
    except OSError as exc:
        raise CorpusError(f"{path}: cannot read: {exc}") from None
    for n, line in enumerate(lines, 1):
        if not line.strip():
            continue
        try:
            rec = json.loads(line)
            rid, scenario = str(rec["id"]), str(rec["scenario"])
            text = str(rec["withheld"] if mode == "paper" and rec.get("withheld") else rec["text"])
            world_id = str(rec.get("world") or worlds.default)
        except (ValueError, KeyError, TypeError) as exc:
            raise CorpusError(f"{path}:{n}: bad record ({type(exc).__name__}: {exc})") from None
        try:
            asked = worlds.get(world_id).scenario(scenario).target.object
        except (UnknownId, WorldFileError) as exc:
            raise CorpusError(f"{path}:{n}: {exc}") from None
        if rid in seen:
            raise CorpusError(f"{path}:{n}: duplicate id {rid!r}")
        seen.add(rid)
        gold = rec.get("gold") if isinstance(rec.get("gold"), dict) else {}
        reqs.append(
            TrialRequest(
                id=rid,
                scenario=scenario,
                text=text,
                mode=mode,
                world=world_id,
                # verified mode: the user asks for the object ("fetch my wallet"), whether or
                # not the description names it; paper mode withholds it
                object=str(rec.get("object") or asked) if mode == "verified" else "",
                instruction=str(rec.get("instruction", "")),
                landmark=str(rec.get("landmark", "")),
                frame_ambiguous=bool(
                    gold.get("frame_ambiguous", rec.get("frame_ambiguous", False))
                ),
            )
        )
    return reqs
