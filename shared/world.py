"""The world model and its loader, in one import: ``from shared.world import load_world``.

The model (rooms, doors in any wall, walls, furniture of kinds, scenarios) lives in
:mod:`shared.world_model`, furniture kinds in :mod:`shared.furniture_kinds`, reading a
``fetch-world/1`` file in :mod:`shared.world_load` and its sanity checks in
:mod:`shared.world_check`. The format is described in ``scenarios/homes/README.md``.
"""

from shared.errors import WorldFileError
from shared.furniture_kinds import KINDS_FILE, FurnitureKind
from shared.world_check import derive_walls
from shared.world_load import load_world
from shared.world_model import (
    DEFAULT_WORLD,
    ENTRY_DEPTH_M,
    FORMAT,
    Door,
    Furniture,
    Placement,
    RobotSpec,
    Room,
    Scenario,
    SensorSpec,
    World,
)

__all__ = [
    "DEFAULT_WORLD",
    "ENTRY_DEPTH_M",
    "FORMAT",
    "KINDS_FILE",
    "Door",
    "Furniture",
    "FurnitureKind",
    "Placement",
    "RobotSpec",
    "Room",
    "Scenario",
    "SensorSpec",
    "World",
    "WorldFileError",
    "derive_walls",
    "load_world",
]
