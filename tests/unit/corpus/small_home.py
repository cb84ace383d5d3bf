"""A small home in the extended world format, written by the tests into a temporary folder.

An east-west hallway (y 3.0-4.5) with the kitchen and the dining room south of it and a
bedroom north; doors in east-west walls, and the dining room has two (to the hallway, and a
wide opening to the kitchen in a north-south wall); walls are derived by the loader. The
robot starts in the bedroom facing east, or wherever a test puts it.
"""

from __future__ import annotations

from pathlib import Path

SMALL_HOME = """\
format: fetch-world/1
name: small_home
robot:
  model: Pioneer 3DX (differential drive)
  radius_m: 0.25
  start: {{x_m: {x}, y_m: {y}, yaw_rad: {yaw}}}
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.0
  sensor: {{model: Kinect, height_m: 1.0, horizontal_fov_deg: 57.0, vertical_fov_deg: 43.0,
           min_range_m: 0.8, max_range_m: 4.0, furniture_recognition_range_m: 4.0,
           small_object_recognition_range_m: 2.5}}
rooms:
  - {{id: hallway, names: [hallway, hall], polygon_m: [[0, 3], [10, 3], [10, 4.5], [0, 4.5]]}}
  - {{id: kitchen, names: [kitchen], polygon_m: [[0, 0], [5, 0], [5, 3], [0, 3]]}}
  - {{id: dining_room, names: [dining room], polygon_m: [[5, 0], [10, 0], [10, 3], [5, 3]]}}
  - {{id: bedroom, names: [bedroom], polygon_m: [[0, 4.5], [10, 4.5], [10, 9], [0, 9]]}}
doors:
  - {{id: kitchen_door, between: [hallway, kitchen], wall_y_m: 3.0, x_from_m: 1.5, x_to_m: 2.5}}
  - {{id: dining_door, between: [hallway, dining_room], wall_y_m: 3.0, x_from_m: 7.5,
     x_to_m: 8.5}}
  - {{id: bedroom_door, between: [hallway, bedroom], wall_y_m: 4.5, x_from_m: 4.0, x_to_m: 5.0}}
  - {{id: kitchen_dining, between: [kitchen, dining_room], wall_x_m: 5.0, y_from_m: 0.8,
     y_to_m: 2.2}}
furniture:
  - {{id: console, room: hallway, category: console table, names: [console table, table],
     center_m: [9.8, 3.75], size_m: [0.35, 1.0], front_yaw_rad: 3.1416}}
  - {{id: counter, room: kitchen, category: counter, names: [counter, worktop],
     center_m: [2.5, 0.3], size_m: [3.0, 0.6], front_yaw_rad: 1.5708}}
  - {{id: kitchen_table, room: kitchen, category: table, names: [kitchen table, table],
     center_m: [1.2, 1.6], size_m: [0.8, 0.8], front_yaw_rad: 0.0}}
  - {{id: dining_table, room: dining_room, category: dining table,
     names: [dining table, table], center_m: [7.5, 1.2], size_m: [1.6, 0.9],
     front_yaw_rad: 1.5708}}
  - {{id: chair, room: dining_room, category: chair, names: [chair], center_m: [7.5, 2.1],
     size_m: [0.45, 0.45], front_yaw_rad: -1.5708}}
  - {{id: sideboard, room: dining_room, category: sideboard, names: [sideboard],
     center_m: [9.75, 1.5], size_m: [0.45, 1.4], front_yaw_rad: 3.1416}}
  - {{id: bed, room: bedroom, category: bed, names: [bed], center_m: [8.9, 7.0],
     size_m: [2.0, 1.6], front_yaw_rad: 3.1416}}
  - {{id: nightstand, room: bedroom, category: nightstand, names: [nightstand, table],
     center_m: [9.7, 8.2], size_m: [0.45, 0.45], front_yaw_rad: 3.1416}}
scenarios:
  - {{id: mug, object: mug, names: [mug, cup], 'on': dining_table, offset_m: [0.2, 0.0],
     object_height_m: 0.1}}
  - {{id: glasses, object: glasses, names: [glasses], 'on': nightstand, offset_m: [0.0, 0.0],
     object_height_m: 0.05}}
  - {{id: bowl, object: bowl, names: [bowl], 'on': kitchen_table, offset_m: [0.0, 0.0],
     object_height_m: 0.08}}
  - {{id: keys, object: keys, names: [keys], 'on': console, offset_m: [0.0, 0.2],
     object_height_m: 0.03}}
distractors: []
"""


def small_home(start: tuple[float, float, float] = (2.0, 6.5, 0.0)) -> str:
    """The home's world file text, the robot at ``start`` (x, y, yaw)."""
    return SMALL_HOME.format(x=start[0], y=start[1], yaw=start[2])


def write_home(folder: Path, text: str, name: str = "small_home.yaml") -> Path:
    path = folder / name
    path.write_text(text, encoding="utf-8")
    return path
