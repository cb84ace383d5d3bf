"""The typed phrase a chunk carries (``shared.schema.Chunk.phrase``): a chunk's words read
once by the shared lexicon. Part of the schema: ``shared.schema`` exports it with the
messages, and the codec checks it like any message field.
"""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass(frozen=True, kw_only=True)
class Phrase:
    """A chunk's words read once by the shared lexicon in the trial's home
    (``shared/phrase_reader.py``), normalised to the lexicon's families and the home's names.

    ``head``: the home's name of what the chunk is about (``head_kind`` room: a room id;
    furniture: a name the world file gives the items; object); ``rooms``, ``furniture``,
    ``objects``: every one named, in order; ``modifiers``: words telling items of a kind
    apart ("small", "round"), outside any name. ``directions``: every direction named (left
    right front back middle); ``side``: the left or right of a door (nearest a door word);
    ``region`` and ``reference`` (ROOM, WALL, ROBOT): the room region named; ``relation``:
    the furniture relation family ("behind": back, "next to": side; "" when none).
    ``ordinal``: the place counted, 1 = first, -1 = the last ("past the first door": 2;
    None when none is said) and ``counted`` what ("door", "one", a furniture name);
    ``distance_m``: a step's metres ("a few steps": 1.0; None when none is given),
    ``until`` where it ends (middle, wall). The flags are the roles of the words in a
    route or a description.
    """

    head_kind: str = ""
    head: str = ""
    rooms: list[str] = field(default_factory=list)
    furniture: list[str] = field(default_factory=list)
    objects: list[str] = field(default_factory=list)
    modifiers: list[str] = field(default_factory=list)
    directions: list[str] = field(default_factory=list)
    side: str = ""
    region: list[str] = field(default_factory=list)
    reference: str = "ROBOT"
    relation: str = ""
    ordinal: int | None = None
    counted: str = ""
    distance_m: float | None = None
    counted_distance: bool = False
    until: str = ""
    frame: str = ""  # the frame the words state ("as you face it": relative), or ""
    negated: bool = False  # under a negation ("not by the wall")
    # under a negation that is not part of its furniture relation ("not behind the couch";
    # "not far from the couch" is the relation "side")
    relation_negated: bool = False
    motion: bool = False  # a move: a verb of turning or travelling among its first words
    turn: bool = False  # a turn to the left or right ("turn left", "take a right")
    toward: bool = False  # goes toward something ("walk over to", "head towards")
    entering: bool = False  # only a motion verb and "in"/"through": the entering itself
    way_in: bool = False  # a counted or sided door: the way into the room
    door: bool = False  # names a door
    door_count: bool = False  # names a door or counts one ("take the second one")
    counts_one: bool = False  # an ordinal and "one" ("the second one on the left")
    passing: bool = False  # passing or leaving ("past", "pass", "exit")
    doors_passed: bool = False  # the doors it names are passed ("past all the doors")
    through: bool = False  # a way through ("through the kitchen")
    into: bool = False  # going into somewhere ("into the study", "through the kitchen")
    path: bool = False  # a path preposition ("down", "through", "along")
    forward: bool = False  # walking along ("straight", "down", "continue")
    behind: bool = False  # behind the addressee ("out the door behind you")
    turn_around: bool = False  # "turn around"
    to_end: bool = False  # to the far end of the room ("all the way down the hall")
    ends_move: bool = False  # opens with "until": where a move ends
    keeping: bool = False  # how to walk ("keeping the bed on your left")
    bare_side: bool = False  # a side and nothing else ("on your left")
    introduces: bool = False  # introduces an item ("there's a couch", "you'll see the bed")
    names_room: bool = False  # tells the room by what it holds ("the room with the tv")
    named_part: bool = False  # a named side of the item ("at the back of the couch")
    # a part of the item said ("the end of the table", "the far side of the bed"): where on
    # it, not which item
    of_part: bool = False
    room_place: bool = False  # a whole region phrase of the room ("across from the door")
    from_item: bool = False  # opens with "from": a viewpoint ("from the dresser")
    seat: bool = False  # opens with a seat preposition ("in the recliner")
    slight: bool = False  # opens with a small degree ("slightly to the left", "a bit right")
    # names a room for the side or wall facing it ("the kitchen side of the bed", "near the
    # lounge wall", "the wall between the bedroom and the hall"): ``rooms`` holds it
    room_wall: bool = False
    # the height of a top the words give ("about waist high": 0.85; None when none is said)
    height_m: float | None = None
