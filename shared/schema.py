"""Every message on the bus, as frozen keyword-only dataclasses (the one schema module).

Each top-level message carries ``robot`` (robot id), ``trial`` (trial id) and ``stamp_s``
(simulated time of the trial, seconds). Its wire name and version is the class attribute
``SCHEMA`` (``fetch.<Name>/<version>``); ``MAX_BYTES`` caps the encoded size the codec accepts.
Units are in field names: ``_m`` metres, ``_rad`` radians, ``_mps`` m/s, ``_radps`` rad/s,
``_s`` seconds. Directions follow the world frame: x east, y north, yaw 0 faces east.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import ClassVar

from shared.cues import PlaceCue, TellingCue  # part of the schema (ChunkTree.place, .telling)
from shared.phrase import Phrase  # noqa: F401 - part of the schema (Chunk.phrase)
from shared.status import Status, Subtask  # noqa: F401 - part of the schema

KIB = 1024
MIB = 1024 * KIB


@dataclass(frozen=True, kw_only=True)
class Message:
    """Fields common to every top-level message."""

    SCHEMA: ClassVar[str] = ""
    MAX_BYTES: ClassVar[int] = 256 * KIB

    robot: str
    trial: str
    stamp_s: float = 0.0


@dataclass(frozen=True, kw_only=True)
class Pose:
    """A planar pose in the world frame."""

    x_m: float
    y_m: float
    yaw_rad: float


# --- language ---------------------------------------------------------------------------


@dataclass(frozen=True, kw_only=True)
class Instruction(Message):
    """A spatial description to execute. Plain UTF-8 text on the key is accepted as well."""

    SCHEMA: ClassVar[str] = "fetch.Instruction/2"
    MAX_BYTES: ClassVar[int] = 16 * KIB
    MAX_TEXT_CHARS: ClassVar[int] = 2000

    text: str
    # the home (world id: its file's stem) and the scenario to run in it; "" = the ones the
    # mesh was started with (``make up WORLD=... SCENARIO=...``)
    world: str = ""
    scenario: str = ""
    mode: str = "paper"  # "paper" (object withheld) or "verified" (object confirmed)
    # what to fetch when the request names it apart from the description ("fetch my wallet:
    # it's on the little table"); "" = the object the description names, if any
    object: str = ""


@dataclass(frozen=True, kw_only=True)
class TrialStart(Message):
    """Published by the parser when it accepts an instruction: every service resets the
    robot for this trial, in the home and scenario it names (always both: no service keeps a
    default of its own)."""

    SCHEMA: ClassVar[str] = "fetch.TrialStart/3"
    MAX_BYTES: ClassVar[int] = 16 * KIB

    text: str
    world: str
    scenario: str
    mode: str = "paper"
    object: str = ""  # the object the request names (``Instruction.object``), or ""


@dataclass(frozen=True, kw_only=True)
class Chunk:
    """A semantic chunk (paper Table I); ``start``/``end`` index characters of the text."""

    type: str  # ORMTP ORMRP FURTP FURRP OBTP OBRP IRMRP
    text: str
    start: int
    end: int
    children: list[Chunk] = field(default_factory=list)
    # the words the parser read, lower case: spelling corrected, fillers and false starts
    # dropped ("behinnd uh the coich" -> "behind the couch"); "" when not known (gold chunks)
    norm: str = ""
    # those words read once by the shared lexicon in the trial's home (the parser fills it;
    # None when not known: gold chunks, or a chunk tree written by hand)
    phrase: Phrase | None = None


@dataclass(frozen=True, kw_only=True)
class ChunkTree(Message):
    SCHEMA: ClassVar[str] = "fetch.ChunkTree/8"

    text: str
    world: str  # the trial's home (world id), whose names the chunks were read with
    chunks: list[Chunk]
    status: str = Status.RUNNING  # RUNNING when chunks were found, else UNPARSEABLE
    message: str = ""
    place: list[PlaceCue] = field(default_factory=list)  # where on its support the object is
    telling: list[TellingCue] = field(default_factory=list)  # what lies on the item, or not


@dataclass(frozen=True, kw_only=True)
class RdtNode:
    """One Reference-Direction-Target node (paper Table II).

    ``reference`` is NONE, ROOM, WALL, ROBOT, FURNITURE, SIZE (``direction`` small, large,
    long or narrow: the target's footprint among those of its kind; height: its top's
    height, ``height_m``) or AMONG (``direction`` left, right, front or back: which of the
    items of its kind, seen from the way in); ``reference_object`` names the
    furniture (or the second one for ``between``); ``target`` is the furniture searched
    for ("table" when the description names none); ``distance_m`` a dynamic step length
    when the words give one (negative: until the next cue or an obstacle). A move
    (``reference`` NONE) goes ``front``, turns ``left``, ``right`` or ``around``, or goes
    ``toward`` its ``reference_object``.
    """

    reference: str
    direction: str
    target: str
    reference_object: str = ""
    second_reference_object: str = ""
    distance_m: float = -1.0
    until: str = ""  # a dynamic step's end: "middle" of the room, "wall", or "" (a cue)
    phrase: str = ""
    chunk_type: str = ""
    frame: str = ""  # the frame the words state ("as you face it": relative), or ""
    # the relative frame seen from this furniture item, not the robot ("on the other side
    # of the bed from the dresser")
    viewer_object: str = ""
    slight: bool = False  # only a little toward ``direction`` ("slightly to the right")
    height_m: float = -1.0  # SIZE height: the top's height said ("waist high"), < 0: none
    # the words deny it ("not the one in the corner, the other one"): a candidate scores
    # one less the degree it would have
    negated: bool = False


@dataclass(frozen=True, kw_only=True)
class RdtChain(Message):
    SCHEMA: ClassVar[str] = "fetch.RdtChain/6"

    status: str
    message: str
    instruction_kind: str  # "static" (where) or "dynamic" (how)
    room: str  # room id, "" when unknown
    object: str  # target object name, "" when withheld
    nodes: list[RdtNode]
    target: str = "table"  # the target furniture's name (FURTP), "table" when none is named
    sources: list[str] = field(default_factory=list)  # phrases the result came from
    notes: list[str] = field(default_factory=list)  # phrases read loosely or ignored, and why
    place: list[PlaceCue] = field(default_factory=list)  # where on its support the object is
    telling: list[TellingCue] = field(default_factory=list)  # what lies on the item, or not


# --- motion -----------------------------------------------------------------------------


@dataclass(frozen=True, kw_only=True)
class VelocityCommand(Message):
    """Body-frame velocity command answering odometry tick ``tick`` (lock-step)."""

    SCHEMA: ClassVar[str] = "fetch.VelocityCommand/1"
    MAX_BYTES: ClassVar[int] = 4 * KIB

    tick: int
    v_mps: float
    w_radps: float


@dataclass(frozen=True, kw_only=True)
class Odometry(Message):
    """Ground-truth pose and measured body velocity at simulator tick ``tick`` (10 Hz)."""

    SCHEMA: ClassVar[str] = "fetch.Odometry/1"
    MAX_BYTES: ClassVar[int] = 4 * KIB

    tick: int
    x_m: float
    y_m: float
    yaw_rad: float
    v_mps: float
    w_radps: float
    contacts: int = 0  # collisions with walls or furniture so far in this trial


# --- perception -------------------------------------------------------------------------


@dataclass(frozen=True, kw_only=True)
class FurniturePercept:
    """A recognised furniture item: axis-aligned footprint, intrinsic front, where seen."""

    id: str
    category: str
    names: list[str]
    table_like: bool
    center_x_m: float
    center_y_m: float
    size_x_m: float
    size_y_m: float
    height_m: float
    front_yaw_rad: float
    bearing_rad: float  # relative to the robot's heading, + to the left
    range_m: float
    # its top can hold a small object (a table, a counter, a bed, an ottoman; not a fridge)
    has_top: bool = False


@dataclass(frozen=True, kw_only=True)
class ObjectPercept:
    name: str
    x_m: float
    y_m: float
    z_m: float
    bearing_rad: float
    range_m: float


@dataclass(frozen=True, kw_only=True)
class Percepts(Message):
    """What the sensor sees at tick ``tick`` from pose (x_m, y_m, yaw_rad)."""

    SCHEMA: ClassVar[str] = "fetch.Percepts/1"

    tick: int
    x_m: float
    y_m: float
    yaw_rad: float
    furniture: list[FurniturePercept]
    objects: list[ObjectPercept]


@dataclass(frozen=True, kw_only=True)
class BehaviourState(Message):
    SCHEMA: ClassVar[str] = "fetch.BehaviourState/1"
    MAX_BYTES: ClassVar[int] = 16 * KIB

    subtask: str
    behaviour: str
    node_index: int = -1
    detail: str = ""


@dataclass(frozen=True, kw_only=True)
class GroundingQuery(Message):
    """Planner -> reasoner (queryable ``fetch/<robot>/ground``): rank the candidates for
    ``target`` among ``furniture`` given the chain's nodes, seen from ``entry``."""

    SCHEMA: ClassVar[str] = "fetch.GroundingQuery/6"

    world: str  # the trial's home (world id)
    target: str
    room: str
    nodes: list[RdtNode]
    furniture: list[FurniturePercept]
    entry: Pose
    current: Pose | None = None  # pose after the last move of a dynamic description
    probe_x_m: list[float] = field(default_factory=list)  # places to rate (potential)
    probe_y_m: list[float] = field(default_factory=list)
    place: list[PlaceCue] = field(default_factory=list)  # where on the target the object is
    telling: list[TellingCue] = field(default_factory=list)  # what lies on the target, or not
    objects: list[ObjectPercept] = field(default_factory=list)  # small objects seen so far


@dataclass(frozen=True, kw_only=True)
class GroundingCandidate:
    id: str
    score_intrinsic: float
    score_relative: float
    reasons_intrinsic: list[str]
    reasons_relative: list[str]
    named: bool  # answers to the target's name (not only a table-like fallback)
    approx: float = 0.0  # the probe score at its centre
    place_m: list[float] = field(default_factory=list)  # [x, y] on its top the cues say; []


@dataclass(frozen=True, kw_only=True)
class GroundingReply(Message):
    """Candidates ranked per reference frame, with the ambiguity flag."""

    SCHEMA: ClassVar[str] = "fetch.GroundingReply/2"

    status: str
    message: str
    candidates: list[GroundingCandidate]
    intrinsic: list[str]  # candidate ids, best first
    relative: list[str]
    ambiguous: bool  # the two frames put different items first
    frame_sensitive: bool
    references_seen: bool
    probe_scores: list[float] = field(default_factory=list)  # score of an item at each probe


# --- trial lifecycle --------------------------------------------------------------------


@dataclass(frozen=True, kw_only=True)
class TrialEnd(Message):
    """The planner (or the simulator, on timeout) ends the trial."""

    SCHEMA: ClassVar[str] = "fetch.TrialEnd/1"
    MAX_BYTES: ClassVar[int] = 16 * KIB

    status: str
    message: str
    target_room: str = ""
    target_furniture: str = ""  # scenario id of the furniture the robot chose
    # the planner grounded in its own process because the reasoner did not answer
    # (only with ``--local-grounding``; off by default)
    local_grounding: bool = False


@dataclass(frozen=True, kw_only=True)
class SensorSnapshot(Message):
    """The sensor's view when the trial ends; ``success`` is decided here."""

    SCHEMA: ClassVar[str] = "fetch.SensorSnapshot/1"
    MAX_BYTES: ClassVar[int] = 8 * MIB

    status: str
    message: str
    x_m: float
    y_m: float
    yaw_rad: float
    target_object: str
    furniture_in_view: list[str]
    objects_in_view: list[str]
    success: bool
    png: bytes


@dataclass(frozen=True, kw_only=True)
class TrialRecord(Message):
    """One line of ``trials.jsonl``: outcome and metrics of a trial."""

    SCHEMA: ClassVar[str] = "fetch.TrialRecord/1"
    MAX_BYTES: ClassVar[int] = 64 * KIB

    id: str
    world: str
    scenario: str
    text: str
    mode: str
    status: str
    message: str
    success: bool
    path_length_m: float
    spin_pct: float
    stop_pct: float
    sim_duration_s: float
    wall_duration_s: float
    final_pose: Pose
    target_room: str
    target_furniture: str
    objects_in_view: list[str]
    contacts: int
    recording: str = ""
    instruction: str = ""  # how / where, when the corpus says
    landmark: str = ""  # none / goal / path, when the corpus says
    frame_ambiguous: bool = False  # the corpus marks the description frame-ambiguous
    local_grounding: bool = False  # the planner grounded locally (the reasoner was down)
    retried: bool = False  # the first run was aborted by a fault; this is the second


@dataclass(frozen=True, kw_only=True)
class RecordingSaved(Message):
    """The recorder closed a trial's ``.rrd`` file (its footer is written)."""

    SCHEMA: ClassVar[str] = "fetch.RecordingSaved/1"
    MAX_BYTES: ClassVar[int] = 16 * KIB

    path: str
    samples: int


@dataclass(frozen=True, kw_only=True)
class ErrorEvent(Message):
    """Bad input or a fault a service survived, published on ``fetch/<robot>/error/<service>``."""

    SCHEMA: ClassVar[str] = "fetch.ErrorEvent/1"
    MAX_BYTES: ClassVar[int] = 64 * KIB

    service: str
    key: str
    error: str
    detail: str = ""


# every top-level message above, in the order defined
MESSAGE_TYPES: tuple[type[Message], ...] = tuple(Message.__subclasses__())
BY_SCHEMA: dict[str, type[Message]] = {t.SCHEMA: t for t in MESSAGE_TYPES}
