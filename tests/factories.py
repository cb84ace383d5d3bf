"""Builders for the messages and records tests need, with keyword arguments and sensible
defaults: give only the fields a test is about.

    odometry(tick=3, x_m=1.0)            # robot "r1", trial "t1", stamp tick * 0.1 s
    furniture("couch", x_m=2, y_m=1, size_x_m=2.0, size_y_m=0.9, front_yaw_rad=math.pi / 2)
    percepts(tick=3, furniture=[...])    # seen from (0, 0, 0) unless told
    rdt_node("FURNITURE", "back", reference_object="couch")
    rdt_chain([rdt_node(...)], room="living_room")
    grounding_query([rdt_node(...)], furniture=[...], entry=Pose(x_m=7.9, y_m=4.5, yaw_rad=0.0))
    trial_start(scenario="fork")
"""

from __future__ import annotations

from shared.schema import (
    FurniturePercept,
    GroundingQuery,
    ObjectPercept,
    Odometry,
    Percepts,
    Pose,
    RdtChain,
    RdtNode,
    TrialStart,
)

ROBOT, TRIAL = "r1", "t1"
TICK_S = 0.1  # the simulator's tick


def odometry(
    tick: int = 0,
    x_m: float = 0.0,
    y_m: float = 0.0,
    yaw_rad: float = 0.0,
    *,
    v_mps: float = 0.0,
    w_radps: float = 0.0,
    robot: str = ROBOT,
    trial: str = TRIAL,
    stamp_s: float | None = None,
    contacts: int = 0,
) -> Odometry:
    """Odometry at ``tick``, stamped ``tick * TICK_S`` unless ``stamp_s`` is given."""
    return Odometry(
        robot=robot,
        trial=trial,
        stamp_s=tick * TICK_S if stamp_s is None else stamp_s,
        tick=tick,
        x_m=x_m,
        y_m=y_m,
        yaw_rad=yaw_rad,
        v_mps=v_mps,
        w_radps=w_radps,
        contacts=contacts,
    )


def furniture(
    category: str = "table",
    *,
    id: str | None = None,  # noqa: A002 - the field's name
    names: list[str] | None = None,
    table_like: bool | None = None,
    x_m: float = 0.0,
    y_m: float = 0.0,
    size_x_m: float = 0.8,
    size_y_m: float = 0.8,
    height_m: float = 0.75,
    front_yaw_rad: float = 0.0,
    bearing_rad: float = 0.0,
    range_m: float = 1.0,
    has_top: bool | None = None,
) -> FurniturePercept:
    """A perceived item: id and names default to the category; a "table" is table-like and
    has a top unless told otherwise."""
    tabular = category == "table" if table_like is None else table_like
    return FurniturePercept(
        id=id or category,
        category=category,
        names=[category] if names is None else names,
        table_like=tabular,
        center_x_m=x_m,
        center_y_m=y_m,
        size_x_m=size_x_m,
        size_y_m=size_y_m,
        height_m=height_m,
        front_yaw_rad=front_yaw_rad,
        bearing_rad=bearing_rad,
        range_m=range_m,
        has_top=tabular if has_top is None else has_top,
    )


def percepts(
    tick: int = 0,
    x_m: float = 0.0,
    y_m: float = 0.0,
    yaw_rad: float = 0.0,
    *,
    furniture: list[FurniturePercept] | None = None,  # noqa: F811 - the field's name
    objects: list[ObjectPercept] | None = None,
    robot: str = ROBOT,
    trial: str = TRIAL,
    stamp_s: float | None = None,
) -> Percepts:
    """What the sensor sees at ``tick`` from (x_m, y_m, yaw_rad): nothing unless told."""
    return Percepts(
        robot=robot,
        trial=trial,
        stamp_s=tick * TICK_S if stamp_s is None else stamp_s,
        tick=tick,
        x_m=x_m,
        y_m=y_m,
        yaw_rad=yaw_rad,
        furniture=list(furniture or []),
        objects=list(objects or []),
    )


def rdt_node(
    reference: str = "FURNITURE", direction: str = "front", target: str = "table", **fields
) -> RdtNode:
    """One RDT node; any other field (reference_object, frame, viewer_object...) by name."""
    return RdtNode(reference=reference, direction=direction, target=target, **fields)


def rdt_chain(
    nodes: list[RdtNode] | None = None,
    *,
    status: str = "running",
    message: str = "",
    instruction_kind: str = "static",
    room: str = "living_room",
    object: str = "fork",  # noqa: A002 - the field's name
    robot: str = ROBOT,
    trial: str = TRIAL,
    **fields,
) -> RdtChain:
    """An RDT chain (a static description of the living room's fork unless told)."""
    return RdtChain(
        robot=robot,
        trial=trial,
        status=status,
        message=message,
        instruction_kind=instruction_kind,
        room=room,
        object=object,
        nodes=list(nodes or []),
        **fields,
    )


def grounding_query(
    nodes: list[RdtNode] | None = None,
    *,
    furniture: list[FurniturePercept] | None = None,
    world: str = "two_room_home",
    target: str = "table",
    room: str = "living_room",
    entry: Pose | None = None,
    robot: str = ROBOT,
    trial: str = TRIAL,
    **fields,
) -> GroundingQuery:
    """A grounding query for a table of the living room, entered at (0, 0) facing east,
    nothing seen, unless told; any other field (current, probe_x_m...) by name."""
    return GroundingQuery(
        robot=robot,
        trial=trial,
        world=world,
        target=target,
        room=room,
        nodes=list(nodes or []),
        furniture=list(furniture or []),
        entry=entry or Pose(x_m=0.0, y_m=0.0, yaw_rad=0.0),
        **fields,
    )


def trial_start(
    text: str = "find it",
    *,
    world: str = "two_room_home",
    scenario: str = "fork",
    mode: str = "paper",
    robot: str = ROBOT,
    trial: str = TRIAL,
    stamp_s: float = 0.0,
) -> TrialStart:
    """The start of a trial (every service resets)."""
    return TrialStart(
        robot=robot,
        trial=trial,
        stamp_s=stamp_s,
        text=text,
        world=world,
        scenario=scenario,
        mode=mode,
    )
