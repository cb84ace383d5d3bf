"""Small world files for the loader's tests: a dict to mutate, written as YAML."""

from __future__ import annotations

import copy
from pathlib import Path
from typing import Any

import yaml

ROBOT = {
    "model": "p3dx",
    "radius_m": 0.25,
    "start": {"x_m": 1.0, "y_m": 1.0, "yaw_rad": 0.0},
    "max_linear_speed_mps": 0.5,
    "max_angular_speed_radps": 1.0,
    "sensor": {
        "model": "Kinect",
        "height_m": 1.0,
        "horizontal_fov_deg": 57.0,
        "vertical_fov_deg": 43.0,
        "min_range_m": 0.8,
        "max_range_m": 4.0,
        "furniture_recognition_range_m": 4.0,
        "small_object_recognition_range_m": 2.5,
    },
}

# west [0,4]x[0,4] and east [4,8]x[0,4], a door in the north-south wall x = 4 between them,
# and north [0,4]x[4,7] above west, a door in the east-west wall y = 4
BASE: dict[str, Any] = {
    "format": "fetch-world/1",
    "name": "sample",
    "robot": ROBOT,
    "rooms": [
        {"id": "west", "names": ["west room"], "polygon_m": [[0, 0], [4, 0], [4, 4], [0, 4]]},
        {"id": "east", "names": ["east room"], "polygon_m": [[4, 0], [8, 0], [8, 4], [4, 4]]},
        {"id": "north", "names": ["north room"], "polygon_m": [[0, 4], [4, 4], [4, 7], [0, 7]]},
    ],
    "doors": [
        {
            "id": "d_east",
            "between": ["west", "east"],
            "wall_x_m": 4.0,
            "y_from_m": 1.5,
            "y_to_m": 2.5,
        },
        {
            "id": "d_north",
            "between": ["west", "north"],
            "wall_y_m": 4.0,
            "x_from_m": 2.0,
            "x_to_m": 3.0,
        },
    ],
    "furniture": [
        {
            "id": "table",
            "room": "east",
            "category": "table",
            "names": ["table"],
            "center_m": [6.0, 2.0],
            "size_m": [1.0, 0.6],
            "front_yaw_rad": 0.0,
        },
        {
            "id": "couch",
            "room": "east",
            "category": "couch",
            "names": ["couch"],
            "center_m": [6.0, 3.5],
            "size_m": [2.0, 0.9],
            "front_yaw_rad": -1.5707963,
        },
        {
            "id": "desk",
            "room": "north",
            "category": "desk",
            "names": ["desk"],
            "center_m": [2.0, 6.7],
            "size_m": [1.2, 0.6],
            "front_yaw_rad": -1.5707963,
        },
    ],
    "scenarios": [
        {
            "id": "mug",
            "object": "mug",
            "names": ["mug"],
            "on": "table",
            "offset_m": [0.2, 0.0],
            "object_height_m": 0.1,
        },
    ],
    "distractors": [
        {"object": "lamp", "on": "desk", "offset_m": [0.0, 0.0], "object_height_m": 0.4},
    ],
}


def sample() -> dict[str, Any]:
    """A fresh copy of the sample world to change."""
    return copy.deepcopy(BASE)


def write(tmp_path: Path, data: dict[str, Any], name: str = "world.yaml") -> Path:
    path = tmp_path / name
    path.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    return path
