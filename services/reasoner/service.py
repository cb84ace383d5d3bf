"""Reasoner wiring: ``chunks`` in, ``rdt`` out."""

from __future__ import annotations

import numpy as np

from services.reasoner.grounding import ground
from services.reasoner.translator import Translation, Translator
from shared import keys
from shared.bus import Service
from shared.grounding import to_reply
from shared.schema import ChunkTree, GroundingQuery, GroundingReply, Status
from shared.world import World


class ReasonerService:
    def __init__(self, service: Service, world: World) -> None:
        self.svc = service
        self.translator = Translator(world)
        self.world = world
        service.subscribe(keys.CHUNKS, ChunkTree, self.on_chunks)
        service.queryable(keys.GROUND, GroundingQuery, self.on_ground)

    def on_ground(self, robot: str, q: GroundingQuery) -> GroundingReply:
        """Rank the candidate target furniture of a node chain, in both reference frames."""
        try:
            room = self.world.room(q.room)
        except StopIteration:
            return GroundingReply(
                robot=robot,
                trial=q.trial,
                stamp_s=q.stamp_s,
                status=Status.UNGROUNDED,
                message=f"unknown room {q.room!r}",
                candidates=[],
                intrinsic=[],
                relative=[],
                ambiguous=False,
                frame_sensitive=False,
                references_seen=False,
            )
        current = q.current
        if len(q.probe_x_m) != len(q.probe_y_m):
            raise ValueError(f"{len(q.probe_x_m)} probe x values but {len(q.probe_y_m)} y values")
        probes = np.column_stack([q.probe_x_m, q.probe_y_m]) if q.probe_x_m else None
        g = ground(
            q.target,
            q.nodes,
            q.furniture,
            q.entry,
            room.bounds,
            current,
            lambda f: room.contains(f.center_x_m, f.center_y_m),
            probes,
        )
        return to_reply(g, robot, q.trial, q.stamp_s)

    def on_chunks(self, robot: str, tree: ChunkTree) -> None:
        t = (
            self.translator.translate(tree.chunks, tree.text)
            if tree.status == Status.RUNNING
            else Translation(tree.status, tree.message, instruction_kind="")
        )
        chain = t.chain(robot, tree.trial, tree.stamp_s)
        self.svc.publish(robot, keys.RDT, chain)
