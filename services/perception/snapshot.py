"""The sensor snapshot as a PNG (pure logic, no bus): a top-down map with a caption.

The map is drawn at :data:`PX_PER_M` pixels per metre (north up, east right) with a margin of
:data:`MARGIN_PX`: rooms, walls, door gaps, every furniture footprint with its id, small objects
as dots with their names (the target in red), the robot as a circle with its heading and the
viewing cone (furniture range, with the small-object range as an inner arc). Items in view are
highlighted in green. Below the map, :data:`CAPTION_LINES` lines of caption list the pose, the
target object and the outcome, the furniture and the objects in view, and the message.
Drawing is deterministic: the same inputs give the same bytes.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import cv2
import numpy as np

from shared.world import World

PX_PER_M = 50
MARGIN_PX = 20
CAPTION_LINES = 5
CAPTION_LINE_PX = 20
CAPTION_PAD_PX = 8
FONT = cv2.FONT_HERSHEY_SIMPLEX
LABEL_SCALE = 0.35
CAPTION_SCALE = 0.45

# BGR colours
WHITE = (255, 255, 255)
BLACK = (0, 0, 0)
ROOM_FILL = (244, 244, 244)
WALL = (40, 40, 40)
DOOR = (0, 140, 255)
FURNITURE_FILL = (215, 215, 215)
FURNITURE_EDGE = (120, 120, 120)
SEEN_FILL = (170, 230, 170)
SEEN_EDGE = (0, 150, 0)
CONE = (255, 200, 120)
ROBOT = (200, 90, 0)
TARGET = (0, 0, 220)
OBJECT = (160, 60, 160)


@dataclass(frozen=True, kw_only=True)
class Caption:
    """What the caption says (the outcome comes from :mod:`services.perception.outcome`)."""

    target_object: str
    target_furniture: str
    success: bool
    status: str
    message: str
    trial: str = ""
    robot: str = ""


def world_bounds(world: World) -> tuple[float, float, float, float]:
    """(xmin, ymin, xmax, ymax) of the rooms, walls and furniture, metres."""
    xs = [p[0] for r in world.rooms for p in r.polygon_m]
    ys = [p[1] for r in world.rooms for p in r.polygon_m]
    xs += [p[0] for w in world.walls for p in w]
    ys += [p[1] for w in world.walls for p in w]
    for f in world.furniture:
        b = f.box
        xs += [b.xmin, b.xmax]
        ys += [b.ymin, b.ymax]
    if not xs:
        return (0.0, 0.0, 1.0, 1.0)
    return (min(xs), min(ys), max(xs), max(ys))


def image_size(world: World) -> tuple[int, int]:
    """(width, height) in pixels of the snapshot of ``world``."""
    xmin, ymin, xmax, ymax = world_bounds(world)
    width = math.ceil((xmax - xmin) * PX_PER_M) + 2 * MARGIN_PX
    height = (
        math.ceil((ymax - ymin) * PX_PER_M)
        + 2 * MARGIN_PX
        + CAPTION_LINES * CAPTION_LINE_PX
        + 2 * CAPTION_PAD_PX
    )
    return width, height


def _ascii(text: str) -> str:
    return text.encode("ascii", "replace").decode("ascii")


def _fit(text: str, width_px: int, scale: float) -> str:
    """``text`` cut (with '...') to fit ``width_px`` at font ``scale``."""
    text = _ascii(text)
    if cv2.getTextSize(text, FONT, scale, 1)[0][0] <= width_px:
        return text
    while text and cv2.getTextSize(text + "...", FONT, scale, 1)[0][0] > width_px:
        text = text[:-1]
    return text + "..."


class _Canvas:
    def __init__(self, world: World) -> None:
        self.xmin, _ymin, _xmax, self.ymax = world_bounds(world)
        self.width, self.height = image_size(world)
        self.map_bottom = self.height - CAPTION_LINES * CAPTION_LINE_PX - 2 * CAPTION_PAD_PX
        self.img = np.full((self.height, self.width, 3), WHITE, np.uint8)

    def px(self, x: float, y: float) -> tuple[int, int]:
        return (
            int(round(MARGIN_PX + (x - self.xmin) * PX_PER_M)),
            int(round(MARGIN_PX + (self.ymax - y) * PX_PER_M)),
        )

    def label(
        self,
        text: str,
        x: float,
        y: float,
        color: tuple[int, int, int] = BLACK,
        offset_px: tuple[int, int] | None = None,
    ) -> None:
        """``text`` centred on (x, y), or at ``offset_px`` from it; kept inside the map."""
        text = _ascii(text)
        (tw, th), _ = cv2.getTextSize(text, FONT, LABEL_SCALE, 1)
        u, v = self.px(x, y)
        if offset_px is None:
            u, v = u - tw // 2, v + th // 2
        else:
            u, v = u + offset_px[0], v + offset_px[1]
        u = min(max(u, 2), self.width - tw - 2)
        v = min(max(v, th + 2), self.map_bottom - 3)
        cv2.putText(self.img, text, (u, v), FONT, LABEL_SCALE, color, 1, cv2.LINE_AA)


def _cone_polygon(
    x: float, y: float, yaw: float, half: float, r: float, steps: int = 24
) -> list[tuple[float, float]]:
    angles = np.linspace(yaw - half, yaw + half, steps + 1)
    return [(x, y)] + [(x + r * math.cos(a), y + r * math.sin(a)) for a in angles]


def render(
    world: World,
    scenario_id: str,
    x: float,
    y: float,
    yaw: float,
    furniture_in_view: Sequence[str],
    objects_in_view: Sequence[str],
    caption: Caption,
) -> np.ndarray:
    """The snapshot as a BGR image of size :func:`image_size`."""
    c = _Canvas(world)
    img = c.img
    s = world.robot.sensor
    for room in world.rooms:
        pts = np.array([c.px(*p) for p in room.polygon_m], np.int32)
        cv2.fillPoly(img, [pts], ROOM_FILL)

    # viewing cone, blended so the map stays readable
    half = math.radians(s.horizontal_fov_deg) / 2
    far = min(s.max_range_m, s.furniture_recognition_range_m)
    near = min(s.max_range_m, s.small_object_recognition_range_m)
    overlay = img.copy()
    cone = np.array([c.px(*p) for p in _cone_polygon(x, y, yaw, half, far)], np.int32)
    cv2.fillPoly(overlay, [cone], CONE)
    cv2.addWeighted(overlay, 0.45, img, 0.55, 0.0, dst=img)
    cv2.polylines(img, [cone], True, ROBOT, 1, cv2.LINE_AA)
    arc = np.array([c.px(*p) for p in _cone_polygon(x, y, yaw, half, near)[1:]], np.int32)
    cv2.polylines(img, [arc], False, ROBOT, 1, cv2.LINE_AA)

    seen = set(furniture_in_view)
    for f in world.furniture:
        b = f.box
        p0, p1 = c.px(b.xmin, b.ymax), c.px(b.xmax, b.ymin)
        in_view = f.id in seen
        cv2.rectangle(img, p0, p1, SEEN_FILL if in_view else FURNITURE_FILL, -1)
        cv2.rectangle(img, p0, p1, SEEN_EDGE if in_view else FURNITURE_EDGE, 2 if in_view else 1)
        c.label(f.id, *f.center_m, SEEN_EDGE if in_view else BLACK)

    for a, b in world.walls:
        cv2.line(img, c.px(*a), c.px(*b), WALL, 3, cv2.LINE_AA)
    for d in world.doors:
        cv2.line(img, c.px(*d.a), c.px(*d.b), DOOR, 1, cv2.LINE_AA)

    objects_seen = set(objects_in_view)
    try:
        placements = world.objects_in(scenario_id)
    except KeyError:
        placements = list(world.distractors)
    for i, p in enumerate(placements):
        ox, oy, _ = world.object_position(p)
        is_target = i == 0 and p.object == caption.target_object
        color = TARGET if is_target else OBJECT
        u, v = c.px(ox, oy)
        if p.object in objects_seen:
            cv2.circle(img, (u, v), 8, SEEN_EDGE, 2, cv2.LINE_AA)
        cv2.circle(img, (u, v), 4, color, -1, cv2.LINE_AA)
        c.label(p.object, ox, oy, color, offset_px=(7, 14))

    centre = c.px(x, y)
    radius = max(2, int(round(world.robot.radius_m * PX_PER_M)))
    cv2.circle(img, centre, radius, ROBOT, 2, cv2.LINE_AA)
    tip = c.px(
        x + world.robot.radius_m * 1.6 * math.cos(yaw),
        y + world.robot.radius_m * 1.6 * math.sin(yaw),
    )
    cv2.arrowedLine(img, centre, tip, ROBOT, 2, cv2.LINE_AA, tipLength=0.3)

    _caption(c, x, y, yaw, furniture_in_view, objects_in_view, caption, scenario_id)
    return img


def _caption(
    c: _Canvas,
    x: float,
    y: float,
    yaw: float,
    furniture_in_view: Sequence[str],
    objects_in_view: Sequence[str],
    cap: Caption,
    scenario_id: str,
) -> None:
    outcome = "SUCCESS" if cap.success else "FAILURE"
    on = f" on {cap.target_furniture}" if cap.target_furniture else ""
    head = " ".join(
        p
        for p in (
            f"robot {cap.robot}" if cap.robot else "",
            f"trial {cap.trial}" if cap.trial else "",
            f"scenario {scenario_id}",
        )
        if p
    )
    lines = [
        f"{head} | pose x={x:.2f} y={y:.2f} yaw={math.degrees(yaw):.0f} deg",
        f"target: {cap.target_object or '-'}{on} | {outcome} ({cap.status})",
        "furniture in view: " + (", ".join(furniture_in_view) or "none"),
        "objects in view: " + (", ".join(objects_in_view) or "none"),
        cap.message,
    ]
    top = c.map_bottom + CAPTION_PAD_PX
    cv2.line(c.img, (0, c.map_bottom), (c.width, c.map_bottom), FURNITURE_EDGE, 1)
    for i, line in enumerate(lines[:CAPTION_LINES]):
        color = (SEEN_EDGE if cap.success else TARGET) if i == 1 else BLACK
        text = _fit(line, c.width - 2 * MARGIN_PX, CAPTION_SCALE)
        cv2.putText(
            c.img,
            text,
            (MARGIN_PX, top + (i + 1) * CAPTION_LINE_PX - 5),
            FONT,
            CAPTION_SCALE,
            color,
            1,
            cv2.LINE_AA,
        )


def encode_png(img: np.ndarray) -> bytes:
    ok, buf = cv2.imencode(".png", img)
    if not ok:
        raise RuntimeError("PNG encoding failed")
    return buf.tobytes()


def render_png(
    world: World,
    scenario_id: str,
    x: float,
    y: float,
    yaw: float,
    furniture_in_view: Sequence[str],
    objects_in_view: Sequence[str],
    caption: Caption,
) -> bytes:
    """:func:`render` encoded as PNG bytes."""
    return encode_png(
        render(world, scenario_id, x, y, yaw, furniture_in_view, objects_in_view, caption)
    )
