"""How well a candidate fits what the description says lies on it ("the table with the
fruit bowl on it", "not the one with the tissues on it"), from the small objects the robot
has seen (:class:`shared.schema.TellingCue`, :class:`shared.schema.ObjectPercept`).

An object counts as on an item when it was seen within the item's footprint (and
``ON_MARGIN_M`` around it). A cue that the item has the object: 1 when it was seen there,
``UNSEEN`` otherwise (its top may not have been looked at yet); a negated cue: 0 when it was
seen there, 1 otherwise. Never seen, an object tells nothing apart.
"""

from __future__ import annotations

from shared.schema import FurniturePercept, ObjectPercept, TellingCue

ON_MARGIN_M = 0.05
UNSEEN = 0.5


def holds(f: FurniturePercept, o: ObjectPercept) -> bool:
    hx, hy = f.size_x_m / 2 + ON_MARGIN_M, f.size_y_m / 2 + ON_MARGIN_M
    return abs(o.x_m - f.center_x_m) <= hx and abs(o.y_m - f.center_y_m) <= hy


def telling_degree(f: FurniturePercept, cue: TellingCue, objects: list[ObjectPercept]) -> float:
    seen = [o for o in objects if o.name == cue.object]
    if not seen:
        return 1.0
    on = any(holds(f, o) for o in seen)
    if cue.negated:
        return 0.0 if on else 1.0
    return 1.0 if on else UNSEEN
