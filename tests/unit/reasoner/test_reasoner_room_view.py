"""The viewpoint of a room's own regions ("the far corner", "the back of the room"): the
room's door, as the home's people know it, when a place is told without a route, even to a
robot that starts inside facing anywhere; the robot's start when a route is told from it."""

from __future__ import annotations

import math
from pathlib import Path

from services.experiment.grounding_eval import percepts_of
from services.reasoner.node import ReasonerNode
from shared.schema import Pose, RdtNode
from shared.world import load_world
from shared.worlds import Worlds
from tests.factories import grounding_query

BUNGALOW = load_world(Path(__file__).resolve().parents[3] / "scenarios" / "homes" / "bungalow.yaml")
NODE = ReasonerNode(Worlds.of(BUNGALOW))
# in the bedroom near its south door, facing that door (south): the two nightstands stand
# north and south of the bed's head, so "the back of the room" seen from the door is north
INSIDE = Pose(x_m=2.0, y_m=5.3, yaw_rad=-math.pi / 2)
BACK = RdtNode(reference="ROOM", direction="back", target="nightstand")


def best(nodes=(BACK,), **fields) -> str:
    q = grounding_query(
        list(nodes),
        world="bungalow",
        room="bedroom",
        target="nightstand",
        furniture=percepts_of(BUNGALOW, "bedroom"),
        entry=INSIDE,
        **fields,
    )
    return NODE.answer_ground(q).intrinsic[0]


def test_a_place_told_without_a_route_is_seen_from_the_rooms_door():
    assert best() == "nightstand_north"


def test_a_route_told_from_the_robot_keeps_the_robots_frame():
    # after a route's moves, "the back of the room" is ahead of the start
    moves = RdtNode(reference="NONE", direction="forward", target="nightstand", distance_m=0.5)
    assert best(nodes=[moves, BACK], current=INSIDE) == "nightstand_south"


def test_a_robot_that_walked_in_sees_the_room_from_where_it_stands():
    entry = BUNGALOW.entry_pose("bedroom", "connecting_door")  # in from the east, facing west
    q = grounding_query(
        [RdtNode(reference="ROOM", direction="left", target="nightstand")],
        world="bungalow",
        room="bedroom",
        target="nightstand",
        furniture=percepts_of(BUNGALOW, "bedroom"),
        entry=entry,
    )
    assert NODE.answer_ground(q).intrinsic[0] == "nightstand_south"  # facing west, left is south
