"""What the parser reads beside the chunks: where on its support the object lies, and what
tells the support apart from others of its kind. Part of the schema: ``shared.schema``
exports both with the messages (``ChunkTree``, ``RdtChain`` and ``GroundingQuery`` carry
them), and the codec checks them like any message field.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True, kw_only=True)
class PlaceCue:
    """One cue to where on its support the object lies, as the parser read it: "the left
    end" (``toward`` left), "the end by the cooker" (``anchor`` the cooker's name), "the end
    away from the fridge" (``away``), "up near the pillows" (``toward`` back). The reasoner
    turns the cues into a point on each candidate's top (``GroundingCandidate.place_m``)."""

    # left, right (as one faces the item's front), front, back (its own front and back: a
    # bed's foot and head), near, far (from the robot), or "" when ``anchor`` says it
    toward: str
    anchor: str = ""  # a furniture name, a room id, "door", "corner" or "wall"; "" for none
    away: bool = False  # the part away from ``anchor`` (or opposite ``toward``)
    # the word for the part: end, side, half, edge or corner; "item": the cue tells which
    # item is meant, the one by (or away from) ``anchor``, a door or a room's door ("the
    # bedside table nearest the kitchen door"), not where on it
    part: str = "end"
    phrase: str = ""  # the words read
    # the part is another item's, named so ("the little table at the end of the sofa, the end
    # by the door"): it tells which candidate, the one nearest that part; "": the support's
    item: str = ""


@dataclass(frozen=True, kw_only=True)
class TellingCue:
    """A small object that tells the target item apart from others of its kind, as the
    parser read it: "the table with the fruit bowl on it" (``negated`` False), "not the one
    with the tissues on it", "the other one has a photo frame on it" (``negated`` True)."""

    object: str  # the home's name of the object
    negated: bool = False
    phrase: str = ""  # the words read
