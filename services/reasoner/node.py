"""The reasoner node: ``chunks`` in, ``rdt`` out; answers the ``ground`` queryable.

Both work in the trial's home, named by the message (``ChunkTree.world``,
``GroundingQuery.world``); a home or room the mesh does not know is answered as
``ungrounded`` with its name, never guessed. A query whose furniture or places lie off the
home's map, or whose items are larger than the home, is refused (an error reply); grounding
gives up after ``GROUND_DEADLINE_S`` of wall time rather than answer after the planner has
stopped waiting.
"""

from __future__ import annotations

import time
from dataclasses import replace

import numpy as np

from services.reasoner.grounding import ground
from services.reasoner.places import candidate_places, item_anchors, named_ends
from services.reasoner.translator import Translation, Translator
from shared import bounds, keys
from shared.errors import UnknownId, WorldFileError
from shared.grounding import to_reply
from shared.node import Node, Out
from shared.schema import ChunkTree, GroundingQuery, GroundingReply, Status
from shared.worlds import Worlds

GROUND_DEADLINE_S = 3.0  # the planner waits 5 s for an answer
MAX_NODES = 64  # RDT nodes one query may carry
MAX_PLACE_CUES = 16  # ... and place cues, and telling cues
MAX_OBJECTS = 256  # ... and objects seen


class ReasonerNode(Node):
    id = "reasoner"

    def __init__(self, worlds: Worlds) -> None:
        super().__init__()
        self.worlds = worlds
        self._translators: dict[str, Translator] = {}

    def translator(self, world_id: str) -> Translator:
        t = self._translators.get(world_id)
        if t is None:
            t = self._translators[world_id] = Translator(self.worlds.get(world_id))
        return t

    def answer_ground(self, q: GroundingQuery) -> GroundingReply:
        """Rank the candidate target furniture of a node chain, in both reference frames."""
        try:
            world = self.worlds.get(q.world)
            room = world.room(q.room)
        except (UnknownId, WorldFileError) as exc:
            return GroundingReply(
                robot=q.robot,
                trial=q.trial,
                stamp_s=q.stamp_s,
                status=Status.UNGROUNDED,
                message=str(exc),
                candidates=[],
                intrinsic=[],
                relative=[],
                ambiguous=False,
                frame_sensitive=False,
                references_seen=False,
            )
        self._check_bounds(world, q)
        probes = np.column_stack([q.probe_x_m, q.probe_y_m]) if q.probe_x_m else None
        view = q.current or q.entry
        # a route told from the robot: its moves, or the pose they led to
        routed = q.current is not None or any(n.reference == "NONE" for n in q.nodes)
        # where on the target the object is; what tells which item is meant: another item's
        # end, or a door the item stands by
        support = [c for c in q.place if not c.item and c.part != "item"]
        ends = [c for c in q.place if c.item]
        named = named_ends(ends, q.furniture, view, world, room.id) if ends else []
        named += item_anchors(q.place, world, room.id)
        g = ground(
            q.target,
            q.nodes,
            q.furniture,
            q.entry,
            room.bounds,
            q.current,
            lambda f: room.contains(f.center_x_m, f.center_y_m),
            probes,
            {r.id: r.bounds for r in world.rooms},
            world.robot.sensor.height_m,
            deadline=time.monotonic() + GROUND_DEADLINE_S,
            telling=q.telling,
            objects=q.objects,
            ends=named,
            # a place told without moves is told as one knows the room, from its door; after
            # a route's moves, "the far wall" is the one ahead of the robot
            room_view=None if routed else world.doorway_view(room.id, q.entry),
        )
        if support:
            ids = {c.id for c in g.ranked("intrinsic")}
            g = replace(g, places=candidate_places(support, ids, q.furniture, view, world, room.id))
        return to_reply(g, q.robot, q.trial, q.stamp_s)

    @staticmethod
    def _check_bounds(world, q: GroundingQuery) -> None:
        """Every place and footprint of the query on the home's map (OutOfBounds if not)."""
        if len(q.nodes) > MAX_NODES:
            raise bounds.OutOfBounds("nodes", f"{len(q.nodes)} nodes (at most {MAX_NODES})")
        if len(q.place) > MAX_PLACE_CUES:
            raise bounds.OutOfBounds("place", f"{len(q.place)} cues (at most {MAX_PLACE_CUES})")
        if len(q.telling) > MAX_PLACE_CUES:
            raise bounds.OutOfBounds("telling", f"{len(q.telling)} cues (at most {MAX_PLACE_CUES})")
        if len(q.objects) > MAX_OBJECTS:
            raise bounds.OutOfBounds("objects", f"{len(q.objects)} (at most {MAX_OBJECTS})")
        for i, o in enumerate(q.objects):
            bounds.check_pose(world, o.x_m, o.y_m, f"objects[{i}]")
        for i, f in enumerate(q.furniture):
            bounds.check_footprint(
                world, f.center_x_m, f.center_y_m, f.size_x_m, f.size_y_m, f"furniture[{i}]"
            )
        for name, pose in (("entry", q.entry), ("current", q.current)):
            if pose is not None:
                bounds.check_pose(world, pose.x_m, pose.y_m, name)
        for i, (x, y) in enumerate(zip(q.probe_x_m, q.probe_y_m, strict=True)):
            bounds.check_pose(world, x, y, f"probe[{i}]")

    def on_chunks(self, tree: ChunkTree) -> list[Out]:
        """The chain, with the tree's place cues (where on its support the object is) and its
        telling cues (what lies on the item, or not), the object fetched not among them."""
        if tree.status != Status.RUNNING:
            t = Translation(status=tree.status, message=tree.message, instruction_kind="")
        else:
            try:
                t = self.translator(tree.world).translate(tree.chunks, tree.text)
            except (UnknownId, WorldFileError) as exc:
                t = Translation(status=Status.UNGROUNDED, message=str(exc), instruction_kind="")
        chain = t.chain(tree.robot, tree.trial, tree.stamp_s)
        telling = [c for c in tree.telling if c.object != chain.object]  # not the one fetched
        chain = replace(chain, place=tree.place, telling=telling)
        return [(keys.RDT, chain)]
