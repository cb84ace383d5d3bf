"""The layout a recording opens with in the Rerun viewer (its default blueprint).

One view per kind of data, so metres and pixels never share a view:

- ``map (m)``: the 2D map in world metres (``world/**``: walls, doors, rooms, furniture, the
  robot with its heading, trajectory and viewing cone, what it perceives), zoomed to the home;
- ``sensor snapshot``: the final sensor image (``sensor/**``), in pixels;
- ``chunks`` and ``RDT chain``: the parser's and the reasoner's text documents;
- ``behaviour and trial``: the planner's behaviour states, the trial's lifecycle lines, the
  instruction and error events, as a log;
- ``speed (m/s)`` and ``turn rate (rad/s)``: commanded and measured, as plots.

Every view and container has the same id in every recording (:func:`stable_ids`): rerun
names a blueprint's parts by entity paths made of those ids and keeps every entity path it
has seen for the life of the process, so fresh random ids per file would grow the recorder
by about 5 kB per file for good.
"""

from __future__ import annotations

import uuid
from collections.abc import Callable
from pathlib import Path

import rerun as rr
import rerun.blueprint as rrb
from rerun import bindings
from rerun.recording_stream import RecordingStream

from services.recorder.rerun_streams import forget_time, free_closed_streams
from shared.world import World

MARGIN_M = 0.5
ID_NAMESPACE = uuid.uuid5(uuid.NAMESPACE_URL, "fetch-robot/recording-blueprint")


def map_bounds(world: World) -> tuple[list[float], list[float]]:
    """The home's extent in metres (rooms and walls), with a margin: (x range, y range)."""
    points = [p for room in world.rooms for p in room.polygon_m]
    points += [p for wall in world.walls for p in wall]
    if not points:
        return [-5.0, 5.0], [-5.0, 5.0]
    xs, ys = [p[0] for p in points], [p[1] for p in points]
    return (
        [min(xs) - MARGIN_M, max(xs) + MARGIN_M],
        [min(ys) - MARGIN_M, max(ys) + MARGIN_M],
    )


def recording_blueprint(world: World | None) -> rrb.Blueprint:
    """The default blueprint of a trial recording in ``world`` (``None``: no map bounds)."""
    bounds = None
    if world is not None:
        x_range, y_range = map_bounds(world)
        bounds = rrb.VisualBounds2D(x_range=x_range, y_range=y_range)
    the_map = rrb.Spatial2DView(
        origin="world", contents="$origin/**", name="map (m)", visual_bounds=bounds
    )
    snapshot = rrb.Spatial2DView(origin="sensor", name="sensor snapshot")
    texts = rrb.Tabs(
        rrb.TextDocumentView(origin="language/chunks", name="chunks"),
        rrb.TextDocumentView(origin="language/rdt", name="RDT chain"),
    )
    log = rrb.TextLogView(
        origin="/",
        contents=["planner/**", "trial/**", "language/instruction", "errors"],
        name="behaviour and trial",
    )
    speed = rrb.TimeSeriesView(
        origin="plots",
        contents=["plots/odom/v_mps", "plots/cmd_vel/v_mps"],
        name="speed (m/s)",
    )
    turn = rrb.TimeSeriesView(
        origin="plots",
        contents=["plots/odom/w_radps", "plots/cmd_vel/w_radps"],
        name="turn rate (rad/s)",
    )
    right = rrb.Vertical(
        rrb.Horizontal(snapshot, texts),
        log,
        rrb.Horizontal(speed, turn),
        row_shares=[2, 1, 1],
    )
    return rrb.Blueprint(
        stable_ids(rrb.Horizontal(the_map, right, column_shares=[3, 2])),
        rrb.BlueprintPanel(state="collapsed"),
        rrb.SelectionPanel(state="collapsed"),
        rrb.TimePanel(state="collapsed"),
        auto_views=False,
    )


def stable_ids(part: rrb.Container | rrb.View, place: str = "root") -> rrb.Container | rrb.View:
    """Give ``part`` and everything in it ids from their place in the layout (the same in
    every blueprint of that shape) instead of rerun's random ones; returns ``part``."""
    part.id = uuid.uuid5(ID_NAMESPACE, place)
    if isinstance(part, rrb.Container):
        for i, child in enumerate(part.contents):
            stable_ids(child, f"{place}/{i}")
    return part


def _with_blueprint(
    rec: rr.RecordingStream, blueprint: rrb.Blueprint, use: Callable[[object], None]
) -> None:
    """Call ``use(storage)`` with ``blueprint`` encoded for ``rec``'s application.

    rerun's own ``save(default_blueprint=...)`` and ``send_blueprint`` encode a blueprint
    through a stream they never disconnect, which then keeps two threads and its buffers
    for the life of the process (one per file, here); this does the same encoding and
    disconnects that stream once the blueprint is handed over.
    """
    app = rec.get_application_id() or ""
    stream = RecordingStream._from_native(
        bindings.new_blueprint(application_id=app, make_default=False, make_thread_default=False)
    )
    try:
        stream.set_time("blueprint", sequence=0)
        blueprint.to_blueprint()._log_to_stream(stream)
        use(stream.memory_recording().storage)
    finally:
        forget_time(stream)
        stream.disconnect()
        del stream
        free_closed_streams()


def save_with_blueprint(rec: rr.RecordingStream, path: Path, blueprint: rrb.Blueprint) -> None:
    """``rec.save(path, default_blueprint=blueprint)``, without rerun's leak."""
    _with_blueprint(
        rec,
        blueprint,
        lambda storage: bindings.save(
            path=str(path), default_blueprint=storage, recording=rec.to_native()
        ),
    )


def send_blueprint(rec: rr.RecordingStream, blueprint: rrb.Blueprint) -> None:
    """``rec.send_blueprint(blueprint)`` (made the active one), without rerun's leak."""
    _with_blueprint(
        rec,
        blueprint,
        lambda storage: bindings.send_blueprint(
            storage, make_active=True, make_default=True, recording=rec.to_native()
        ),
    )


def connect_with_blueprint(rec: rr.RecordingStream, url: str, blueprint: rrb.Blueprint) -> None:
    """``rec.connect_grpc(url, default_blueprint=blueprint)``, without rerun's leak."""
    _with_blueprint(
        rec,
        blueprint,
        lambda storage: bindings.connect_grpc(
            url, default_blueprint=storage, recording=rec.to_native()
        ),
    )
