"""The paper's own example descriptions, transcribed, with gold chunks and meanings.

Figure 1 is chunked exactly as the paper chunks it (pre-order: OBTP "the fork is in", ORMTP
"the living room", ORMRP "on the right", FURTP "on the table", IRMRP "to the right side",
FURRP "behind the couch"; ORMRP under ORMTP, IRMRP and FURRP under FURTP). The other examples
(section II.A) follow the same conventions as the template corpus. The path-landmark example
says "next to the couch" where the paper's world had "behind the couch": in this world the
glasses case's end table stands beside the couch's end.
"""

from __future__ import annotations

from typing import Any

from scenarios.corpus import gold as G
from scenarios.corpus import truth as T
from scenarios.corpus.assembly import OBJ, Part
from scenarios.corpus.generator import Generator
from shared.schema import Pose


def _mv(text: str, ctype: str) -> Part:
    return Part(text, ctype, meaning={"kind": "move"})


def _glasses_how(
    g: Generator, first: list[Part], tail: str, landmark: str
) -> tuple[list[Part], Pose]:
    """'... Go forward and turn right and you'll find the glasses case[ on the table[ ...]]'."""
    furn = g.w.furniture_by_id("end_table")
    moves = [
        *first,
        Part(". "),
        _mv("go forward", "IRMRP"),
        Part(" and "),
        _mv("turn right", "IRMRP"),
        Part(" and "),
    ]
    end = g.walk_moves("paper", [p.text for p in moves if p.type])
    parts = [*moves, Part(f"you'll find {OBJ}", "OBTP", key="obtp", meaning={"kind": "object"})]
    if landmark in ("goal", "path"):
        parts += [
            Part(" "),
            Part(
                "on the table",
                "FURTP",
                key="furtp",
                meaning={"kind": "support", "figure": furn.id, "name": "table"},
            ),
        ]
    if landmark == "path":
        couch = g.w.furniture_by_id("couch")
        parts += [
            Part(" "),
            Part(
                "next to the couch",
                "FURRP",
                parent="furtp",
                meaning=G.furniture_meaning(
                    "paper", furn, "next_to", couch, "couch", "intrinsic", end
                ),
            ),
        ]
    return [*parts, Part(tail)], end


def paper_examples(g: Generator) -> list[dict[str, Any]]:
    out: list[dict[str, Any]] = []

    # Figure 1 (section III.D): a static description, judged from the living-room entry.
    sofa, couch = g.w.furniture_by_id("sofa_table"), g.w.furniture_by_id("couch")
    entry = g.w.entry_pose("living_room")
    parts = [
        Part(f"{OBJ} is in", "OBTP", key="obtp", meaning={"kind": "object"}),
        Part(" "),
        Part(
            "the living room", "ORMTP", key="ormtp", meaning={"kind": "room", "room": "living_room"}
        ),
        Part(" "),
        Part(
            "on the right",
            "ORMRP",
            parent="ormtp",
            meaning={
                "kind": "room_side",
                "room": "living_room",
                "side": T.room_side(g.w, "living_room"),
            },
        ),
        Part(" "),
        Part(
            "on the table",
            "FURTP",
            key="furtp",
            meaning={"kind": "support", "figure": sofa.id, "name": "table"},
        ),
        Part(" "),
        Part(
            "to the right side",
            "IRMRP",
            parent="furtp",
            meaning=G.viewer_meaning("paper-fig1", sofa, "right", entry),
        ),
        Part(" "),
        Part(
            "behind the couch",
            "FURRP",
            parent="furtp",
            meaning=G.furniture_meaning(
                "paper-fig1", sofa, "behind", couch, "couch", "intrinsic", entry
            ),
        ),
    ]
    r = G.make_record(
        g.w, G.conditions("paper-fig1", "fork", "where", "path"), parts, "the fork", None, False
    )
    r["rdt_first_node"] = ["ROBOT", "right", "table"]
    r["source"] = "paper, Figure 1 and section III.D"
    out.append(r)

    # Section II.A: the glasses case, How-Robot, younger and older adults, three landmarks.
    younger = [_mv("walk straight", "ORMRP"), Part(" and "), _mv("take a right", "ORMRP")]
    parts, end = _glasses_how(g, younger, "", "none")
    r = G.make_record(
        g.w,
        G.conditions("paper-younger-how-robot", "glasses_case", "how", "none", "younger", "robot"),
        parts,
        "the glasses case",
        end,
    )
    r["source"] = "paper, section II.A (younger adult, How-Robot)"
    out.append(r)
    for lm, rid, src in (
        ("none", "paper-older-how-robot", "paper, section II.A (older adult, How-Robot)"),
        ("goal", "paper-older-how-robot-goal", "paper, section II.A (goal-landmark variant)"),
        (
            "path",
            "paper-older-how-robot-path",
            "paper, section II.A (path-landmark variant; the paper's 'behind the couch' is "
            "'next to the couch' in this world)",
        ),
    ):
        parts, end = _glasses_how(g, [_mv("take a right through the door", "ORMRP")], ".", lm)
        r = G.make_record(
            g.w,
            G.conditions(rid, "glasses_case", "how", lm, "older", "robot"),
            parts,
            "the glasses case",
            end,
        )
        r["source"] = src
        out.append(r)

    # Section II.A: the form of a description with the target object withheld.
    moves = [
        _mv("go forward", "ORMRP"),
        Part(", "),
        _mv("turn left", "ORMRP"),
        Part(", "),
        _mv("go straight", "IRMRP"),
        Part(", and "),
    ]
    end = g.walk_moves("paper-withheld", [p.text for p in moves if p.type])
    parts = [*moves, Part("you'll find the target", "OBTP", meaning={"kind": "object"}), Part(".")]
    r = G.make_record(g.w, G.conditions("paper-withheld", None, "how", "none"), parts, "", end)
    r["source"] = (
        "paper, section II.A: the form a description takes when the target object is withheld"
    )
    out.append(r)
    return out
