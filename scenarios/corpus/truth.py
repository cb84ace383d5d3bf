"""What makes a spatial description true in the world (the corpus's truth conditions).

One import for the generator and the checks; the conditions live in three modules:

- ``relations``: furniture relations in the intrinsic and relative frames, viewer
  relations ("on your right"), whether a route ends facing its goal, pose lists;
- ``regions``: room regions ("at the far end of the room"), room sides, and the
  referents of a whole description;
- ``walk``: the moves a motion phrase prescribes and the walk of a route on the grid;
- ``paths``: the doors a route takes (the shortest way, for any number of doors and rooms).
"""

from __future__ import annotations

from scenarios.corpus.paths import door_path, entry_pose, start_pose, start_room
from scenarios.corpus.regions import (
    CORNER_RADIUS_M,
    FIGURE_KINDS,
    MIDDLE_RADIUS_M,
    ROOM_SIDES,
    WALL_GAP_M,
    figure_holds,
    referents,
    region_holds,
    room_side,
    side_of,
)
from scenarios.corpus.relations import (
    AHEAD_DEG,
    FRAME_FREE,
    FRAMES,
    GOAL_CONE_DEG,
    GOAL_RANGE_M,
    MAX_PROJECTIVE_GAP_M,
    NEAR_GAP_M,
    NEXT_TO_GAP_M,
    PROJECTIVE,
    bearing_window,
    box_gap,
    frame_free_holds,
    furniture_readings,
    goal_in_view,
    intrinsic_holds,
    pose_from,
    pose_list,
    relative_bearing_deg,
    relative_holds,
    viewer_holds,
)
from scenarios.corpus.walk import (
    FEW_STEPS_M,
    Step,
    Walk,
    Walker,
    corpus_grid,
    steps_of,
    walk,
)
from shared.geometry import wrap_angle

__all__ = [
    "AHEAD_DEG",
    "CORNER_RADIUS_M",
    "FEW_STEPS_M",
    "FIGURE_KINDS",
    "FRAMES",
    "FRAME_FREE",
    "GOAL_CONE_DEG",
    "GOAL_RANGE_M",
    "MAX_PROJECTIVE_GAP_M",
    "MIDDLE_RADIUS_M",
    "NEAR_GAP_M",
    "NEXT_TO_GAP_M",
    "PROJECTIVE",
    "ROOM_SIDES",
    "WALL_GAP_M",
    "Step",
    "Walk",
    "Walker",
    "bearing_window",
    "box_gap",
    "corpus_grid",
    "door_path",
    "entry_pose",
    "figure_holds",
    "frame_free_holds",
    "furniture_readings",
    "goal_in_view",
    "intrinsic_holds",
    "pose_from",
    "pose_list",
    "referents",
    "region_holds",
    "relative_bearing_deg",
    "relative_holds",
    "room_side",
    "side_of",
    "start_pose",
    "start_room",
    "steps_of",
    "viewer_holds",
    "walk",
    "wrap_angle",
]
