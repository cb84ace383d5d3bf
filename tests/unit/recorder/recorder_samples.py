"""A synthetic trial as (key, payload) samples, shared by the recorder's unit tests."""

from __future__ import annotations

import math

import cv2
import numpy as np

from shared import keys
from shared.codec import encode
from shared.schema import (
    BehaviourState,
    Chunk,
    ChunkTree,
    ObjectPercept,
    Pose,
    SensorSnapshot,
    Subtask,
    TrialEnd,
    TrialRecord,
)
from tests.factories import furniture, odometry, percepts, rdt_chain, rdt_node, trial_start

ROBOT = "robot1"
TEXT = "the fork is in the living room on the table behind the couch"
GARBAGE = b"\xc1\xff not msgpack \x00\x01"


def poses(n: int = 6) -> list[tuple[float, float, float]]:
    return [(6.0 + 0.1 * i, 0.6 + 0.2 * i, math.pi / 2 - 0.05 * i) for i in range(n)]


def png(width: int = 16, height: int = 12) -> bytes:
    image = np.zeros((height, width, 3), dtype=np.uint8)
    image[:, : width // 2] = (0, 0, 255)
    ok, data = cv2.imencode(".png", image)
    assert ok
    return data.tobytes()


def trial_samples(
    trial: str = "t1", robot: str = ROBOT, garbage: bool = True, ticks: int = 6
) -> list[tuple[str, bytes]]:
    """TrialStart, chunks, rdt, odometry/percepts/behaviour ticks, end, snapshot, record."""
    k = lambda stream: keys.key(robot, stream)  # noqa: E731
    out = [
        (k(keys.TRIAL_START), encode(trial_start(TEXT, scenario="fork", robot=robot, trial=trial)))
    ]
    chunk = Chunk(
        type="FURTP",
        text="on the table",
        start=31,
        end=43,
        children=[Chunk(type="FURRP", text="behind the couch", start=44, end=60)],
    )
    out.append(
        (
            k(keys.CHUNKS),
            encode(
                ChunkTree(
                    robot=robot, trial=trial, text=TEXT, world="two_room_home", chunks=[chunk]
                )
            ),
        )
    )
    behind = rdt_node("FURNITURE", "behind", reference_object="couch", phrase="behind the couch")
    out.append((k(keys.RDT), encode(rdt_chain([behind], robot=robot, trial=trial))))
    if garbage:
        out.append((k(keys.ODOM), GARBAGE))
    couch = furniture(
        "couch",
        x_m=9.8,
        y_m=2.9,
        size_x_m=2.1,
        size_y_m=0.9,
        height_m=0.85,
        front_yaw_rad=-1.57,
        bearing_rad=0.1,
        range_m=3.9,
    )
    fork = ObjectPercept(name="fork", x_m=10.1, y_m=3.65, z_m=0.78, bearing_rad=0.2, range_m=3.5)
    for tick, (x, y, yaw) in enumerate(poses(ticks)):
        stamp = 0.1 * tick
        odom = odometry(
            tick, x, y, yaw, v_mps=0.3, w_radps=-0.1, robot=robot, trial=trial, stamp_s=stamp
        )
        out.append((k(keys.ODOM), encode(odom)))
        seen = percepts(
            tick,
            x,
            y,
            yaw,
            furniture=[couch] if tick % 2 else [],
            objects=[fork],
            robot=robot,
            trial=trial,
            stamp_s=stamp,
        )
        out.append((k(keys.PERCEPTS), encode(seen)))
        out.append(
            (
                k(keys.BEHAVIOUR),
                encode(
                    BehaviourState(
                        robot=robot,
                        trial=trial,
                        stamp_s=stamp,
                        subtask=Subtask.ENTER_ROOM,
                        behaviour="go_to_door",
                        node_index=0,
                        detail=f"tick {tick}",
                    )
                ),
            )
        )
    end_s = 0.1 * ticks
    out.append(
        (
            k(keys.TRIAL_END),
            encode(
                TrialEnd(
                    robot=robot,
                    trial=trial,
                    stamp_s=end_s,
                    status="arrived",
                    message="at the table",
                    target_room="living_room",
                    target_furniture="sofa_table",
                )
            ),
        )
    )
    x, y, yaw = poses(ticks)[-1]
    out.append(
        (
            k(keys.SNAPSHOT),
            encode(
                SensorSnapshot(
                    robot=robot,
                    trial=trial,
                    stamp_s=end_s,
                    status="succeeded",
                    message="fork in view",
                    x_m=x,
                    y_m=y,
                    yaw_rad=yaw,
                    target_object="fork",
                    furniture_in_view=["sofa_table"],
                    objects_in_view=["fork"],
                    success=True,
                    png=png(),
                )
            ),
        )
    )
    out.append(
        (
            k(keys.TRIAL_RECORD),
            encode(
                TrialRecord(
                    robot=robot,
                    trial=trial,
                    stamp_s=end_s,
                    id=trial,
                    world="two_room_home",
                    scenario="fork",
                    text=TEXT,
                    mode="paper",
                    status="succeeded",
                    message="fork in view",
                    success=True,
                    path_length_m=1.1,
                    spin_pct=10.0,
                    stop_pct=5.0,
                    sim_duration_s=end_s,
                    wall_duration_s=1.0,
                    final_pose=Pose(x_m=x, y_m=y, yaw_rad=yaw),
                    target_room="living_room",
                    target_furniture="sofa_table",
                    objects_in_view=["fork"],
                    contacts=0,
                )
            ),
        )
    )
    return out
