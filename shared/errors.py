"""Every exception the project raises, in one place, with the condition for each.

::

    FetchError                      base of everything below
    ├── UnknownId (KeyError)        a lookup of an id the world, graph or mesh does not have
    │   ├── UnknownRoom             World.room(), entry poses, doors of a room
    │   ├── UnknownDoor             World.door()
    │   ├── UnknownFurniture        World.furniture_by_id(), placements
    │   ├── UnknownKind             World.kind(): a furniture kind the world does not know
    │   ├── UnknownScenario         World.scenario(), a trial start naming no scenario of its world
    │   ├── UnknownWorld            a trial naming a world the mesh was not given
    │   └── UnknownNode             the graph file has no node of that name
    ├── WorldFileError (ValueError) a world file that cannot be read or is not sane (names
    │                               the file, the entry and the field)
    ├── LexiconError (ValueError)   the lexicon data file is broken
    ├── GraphFileError (ValueError) deploy/graph.yaml is broken
    ├── UndeclaredKey (ValueError)  a node published or subscribed to a stream the graph file
    │                               does not declare for it
    ├── DecodeError (ValueError)    a payload that is not a valid message for its key (msgpack,
    │   │                           or ROS 2 CDR on a ROS 2 topic)
    │   └── OutOfBounds             a value a message may not mean (shared/bounds.py): a
    │                               pose off the map, a footprint larger than the home, a
    │                               robot the mesh does not serve, a stale trial or tick
    ├── QueryError (RuntimeError)   a bus query that got no valid reply in time
    ├── GroundingRefused            the reasoner answered a grounding query with a refusal
    │                               (a home or room it does not know)
    ├── CorpusError (ValueError)    a broken line of a description (JSONL) file
    ├── SecureProfileError          a secure profile folder that is missing a file, holds an
    │   (ValueError)                expired certificate or is asked for a bad user name
    └── HomeGenerationError         the home generator drew no sane home in its allowed
        (RuntimeError)              number of draws

Services catch these at their edges and turn them into error events or trial statuses;
a user never sees a traceback for a mistake they can make.
"""

from __future__ import annotations

from collections.abc import Iterable


class FetchError(Exception):
    """Base of every exception the project raises on purpose."""


class UnknownId(FetchError, KeyError):
    """A lookup of an id that does not exist; names the id and, when short, the known ones."""

    kind = "id"

    def __init__(self, ident: str, known: Iterable[str] = ()) -> None:
        self.id = ident
        self.known = tuple(known)
        super().__init__(ident)

    def __str__(self) -> str:
        known = f" (known: {', '.join(self.known)})" if self.known else ""
        return f"unknown {self.kind} {self.id!r}{known}"


class UnknownRoom(UnknownId):
    kind = "room"


class UnknownDoor(UnknownId):
    kind = "door"


class UnknownFurniture(UnknownId):
    kind = "furniture"


class UnknownKind(UnknownId):
    kind = "furniture kind"


class UnknownScenario(UnknownId):
    kind = "scenario"


class UnknownWorld(UnknownId):
    kind = "world"


class UnknownNode(UnknownId):
    kind = "node"


class WorldFileError(FetchError, ValueError):
    """A world file that cannot be read or is not sane: names the file, entry and field."""

    def __init__(self, file: object, entry: str, field: str, reason: str) -> None:
        self.file, self.entry, self.field, self.reason = str(file), entry, field, reason
        super().__init__(f"{file}: {entry}: field '{field}': {reason}")


class LexiconError(FetchError, ValueError):
    """The lexicon data file is missing, not YAML, or has a malformed entry."""


class GraphFileError(FetchError, ValueError):
    """The dataflow graph file is missing, not YAML, or has a malformed node."""


class UndeclaredKey(FetchError, ValueError):
    """A node used a stream the graph file does not declare for it (as input or output)."""


class DecodeError(FetchError, ValueError):
    """A payload that is not msgpack, has the wrong schema, a missing field, a wrong type or
    a value out of bounds (or, on a ROS 2 topic, is not CDR of its ROS 2 type); the message
    names the key and the field."""

    def __init__(self, key: str, field: str, reason: str) -> None:
        self.key, self.field, self.reason = key, field, reason
        where = f" field '{field}'" if field else ""
        super().__init__(f"bad payload on '{key}'{where}: {reason}")


class OutOfBounds(DecodeError):
    """A well-formed message whose value is out of bounds for the trial or the mesh (a pose
    off the map, a footprint larger than the home, a robot the mesh does not serve, a trial
    or tick that is not the running one's); names the field and the bound."""

    def __init__(self, field: str, reason: str, key: str = "") -> None:
        super().__init__(key, field, reason)


class QueryError(FetchError, RuntimeError):
    """A query on the bus that got no valid reply (nobody answered in time, or the reply
    was an error or did not decode)."""


class GroundingRefused(FetchError):
    """The reasoner answered a grounding query, but refused it (names why)."""


class CorpusError(FetchError, ValueError):
    """A broken line of a JSONL description file; the message names the file and line."""


class SecureProfileError(FetchError, ValueError):
    """The secure profile (``make certs``) is incomplete, expired, or given a bad user name."""


class HomeGenerationError(FetchError, RuntimeError):
    """The home generator drew no home that loads and passes the sanity checks within its
    allowed number of draws; names the seed and the home."""
