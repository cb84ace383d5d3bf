"""Draw a world file as a floor plan PNG: ``python -m scenarios.homes.picture WORLD OUT.png``.

North is up, east to the right, :data:`PX_PER_M` pixels per metre. The plan shows every room
(tinted, with its id and first name), the walls (dark), the door gaps (orange, with their
ids), every furniture footprint (a darker tint when its top can hold an object) with its id
and a triangle on the side of its intrinsic front, the robot's start pose (a blue disc of its
radius with its heading), and the scenario objects (red dots with the scenario id; the
distractors purple). A broken world file is refused with the loader's message and exit 2.
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import cv2
import numpy as np

from shared.errors import WorldFileError
from shared.geometry import Point
from shared.world import Furniture, Room, World, load_world

PX_PER_M = 90
MARGIN_PX = 40
LEGEND_PX = 30
FONT = cv2.FONT_HERSHEY_SIMPLEX

# BGR colours
WHITE = (255, 255, 255)
BLACK = (0, 0, 0)
WALL = (40, 40, 40)
DOOR = (0, 140, 255)
ROOM_TINTS = [(235, 245, 250), (240, 235, 225), (225, 240, 230), (245, 230, 240), (230, 230, 245)]
FURNITURE_TOP = (175, 195, 205)  # its top holds objects
FURNITURE_NO_TOP = (215, 215, 215)
FURNITURE_EDGE = (90, 90, 90)
FRONT = (60, 60, 160)
ROBOT = (200, 90, 0)
TARGET = (0, 0, 220)
DISTRACTOR = (160, 60, 160)


class _Canvas:
    def __init__(self, world: World) -> None:
        xs = [p[0] for r in world.rooms for p in r.polygon_m]
        ys = [p[1] for r in world.rooms for p in r.polygon_m]
        self.x0, self.y1 = min(xs), max(ys)
        w = math.ceil((max(xs) - self.x0) * PX_PER_M) + 2 * MARGIN_PX
        h = math.ceil((self.y1 - min(ys)) * PX_PER_M) + 2 * MARGIN_PX + LEGEND_PX
        self.img = np.full((h, w, 3), 255, np.uint8)

    def px(self, x: float, y: float) -> tuple[int, int]:
        return (
            int(round(MARGIN_PX + (x - self.x0) * PX_PER_M)),
            int(round(MARGIN_PX + (self.y1 - y) * PX_PER_M)),
        )

    def text(
        self, s: str, at: tuple[int, int], scale: float, colour, fit_px: int | None = None
    ) -> None:
        """``s`` centred on pixel ``at`` on a pale box, shrunk to ``fit_px`` wide if given."""
        while True:
            (tw, th), base = cv2.getTextSize(s, FONT, scale, 1)
            if fit_px is None or tw <= fit_px or scale <= 0.27:
                break
            scale -= 0.02
        org = (at[0] - tw // 2, at[1] + th // 2)
        x0, y0 = max(org[0] - 2, 0), max(org[1] - th - 2, 0)
        x1, y1 = min(org[0] + tw + 2, self.img.shape[1]), min(org[1] + base, self.img.shape[0])
        patch = self.img[y0:y1, x0:x1]
        patch[:] = (0.35 * patch + 0.65 * 255).astype(np.uint8)
        cv2.putText(self.img, s, org, FONT, scale, colour, 1, cv2.LINE_AA)


def _label_point(c: _Canvas, room: Room, world: World) -> tuple[int, int]:
    """The pixel inside ``room`` farthest from its walls and furniture (any room shape)."""
    mask = np.zeros(c.img.shape[:2], np.uint8)
    cv2.fillPoly(mask, [np.array([c.px(*p) for p in room.polygon_m], np.int32)], 255)
    for f in world.furniture:
        b = f.box
        cv2.rectangle(mask, c.px(b.xmin, b.ymax), c.px(b.xmax, b.ymin), 0, -1)
    r = world.robot
    cv2.circle(mask, c.px(r.start_x_m, r.start_y_m), int(2 * r.radius_m * PX_PER_M), 0, -1)
    dist = cv2.distanceTransform(mask, cv2.DIST_L2, 5)
    row, col = np.unravel_index(int(np.argmax(dist)), dist.shape)
    return (int(col), int(row))


def _clearance(at: tuple[int, int], marks: list[tuple[int, int]]) -> float:
    """How far a label at ``at`` is from the nearest mark, counting width as a third."""
    return min((abs(at[0] - m[0]) / 3 + abs(at[1] - m[1]) for m in marks), default=math.inf)


def _front_marker(c: _Canvas, f: Furniture) -> None:
    """A small triangle just inside the footprint's edge on its front side, pointing out."""
    hx, hy = f.size_m[0] / 2, f.size_m[1] / 2
    dx, dy = math.cos(f.front_yaw_rad), math.sin(f.front_yaw_rad)
    # distance from the centre to the footprint's edge along the front direction
    reach = min(
        hx / abs(dx) if abs(dx) > 1e-9 else math.inf, hy / abs(dy) if abs(dy) > 1e-9 else math.inf
    )
    size = min(0.12, 0.4 * min(hx, hy))
    tip: Point = (f.center_m[0] + dx * reach, f.center_m[1] + dy * reach)
    base = (tip[0] - dx * size, tip[1] - dy * size)
    side = (-dy * size * 0.8, dx * size * 0.8)
    tri = [tip, (base[0] + side[0], base[1] + side[1]), (base[0] - side[0], base[1] - side[1])]
    cv2.fillPoly(c.img, [np.array([c.px(*p) for p in tri], np.int32)], FRONT, cv2.LINE_AA)


def draw(world: World) -> np.ndarray:
    """The floor plan of ``world`` as a BGR image."""
    c = _Canvas(world)
    img = c.img
    for i, room in enumerate(world.rooms):
        poly = np.array([c.px(*p) for p in room.polygon_m], np.int32)
        cv2.fillPoly(img, [poly], ROOM_TINTS[i % len(ROOM_TINTS)])
    for f in world.furniture:
        b = f.box
        p0, p1 = c.px(b.xmin, b.ymax), c.px(b.xmax, b.ymin)
        cv2.rectangle(img, p0, p1, FURNITURE_TOP if f.has_top else FURNITURE_NO_TOP, -1)
        cv2.rectangle(img, p0, p1, FURNITURE_EDGE, 1)
        _front_marker(c, f)
    for a, b in world.walls:
        cv2.line(img, c.px(*a), c.px(*b), WALL, 4, cv2.LINE_AA)
    for d in world.doors:
        cv2.line(img, c.px(*d.a), c.px(*d.b), DOOR, 3, cv2.LINE_AA)
    for room in world.rooms:
        name = room.names[0]
        label = room.id if name == room.id.replace("_", " ") else f"{room.id} ({name})"
        c.text(label, _label_point(c, room, world), 0.5, BLACK)
    dots = [c.px(*world.object_position(p)[:2]) for p in world.distractors]
    dots += [c.px(*world.object_position(s.target)[:2]) for s in world.scenarios]
    marks = dots + [(x, y - 12) for x, y in dots]  # each dot and its label above it
    for f in world.furniture:
        cx, cy = c.px(*f.center_m)
        # at its centre, unless an object's dot or label is there: then where it is clearest
        spots = [(cx, cy + dy) for dy in (0, 14, -14, 24, -24)]
        at = next((p for p in spots if _clearance(p, marks) >= 12), None) or max(
            spots, key=lambda p: _clearance(p, marks)
        )
        c.text(f.id, at, 0.36, BLACK, fit_px=int(f.size_m[0] * PX_PER_M) + 10)
    for d in world.doors:
        cx, cy = d.center
        off = 0.22
        at = c.px(cx + off, cy) if d.axis == "x" else c.px(cx, cy + off)
        c.text(d.id, at, 0.33, (0, 90, 200))

    for p in world.distractors:
        x, y, _ = world.object_position(p)
        cv2.circle(img, c.px(x, y), 4, DISTRACTOR, -1, cv2.LINE_AA)
        c.text(p.object, (c.px(x, y)[0], c.px(x, y)[1] - 12), 0.32, DISTRACTOR)
    for s in world.scenarios:
        x, y, _ = world.object_position(s.target)
        cv2.circle(img, c.px(x, y), 5, TARGET, -1, cv2.LINE_AA)
        c.text(s.id, (c.px(x, y)[0], c.px(x, y)[1] - 12), 0.34, TARGET)

    r = world.robot
    centre = c.px(r.start_x_m, r.start_y_m)
    cv2.circle(img, centre, int(round(r.radius_m * PX_PER_M)), ROBOT, 2, cv2.LINE_AA)
    head = c.px(
        r.start_x_m + r.radius_m * 1.6 * math.cos(r.start_yaw_rad),
        r.start_y_m + r.radius_m * 1.6 * math.sin(r.start_yaw_rad),
    )
    cv2.arrowedLine(img, centre, head, ROBOT, 2, cv2.LINE_AA, tipLength=0.3)

    legend = (
        f"{world.name}: {len(world.rooms)} rooms, {len(world.doors)} doors, "
        f"{len(world.furniture)} furniture, {len(world.scenarios)} scenarios | 1 m = {PX_PER_M} px"
        " | red: targets, purple: distractors, blue: robot start, triangle: front"
    )
    cv2.putText(
        img,
        legend,
        (MARGIN_PX // 2, img.shape[0] - LEGEND_PX // 2),
        FONT,
        0.4,
        BLACK,
        1,
        cv2.LINE_AA,
    )
    return img


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(
        prog="python -m scenarios.homes.picture", description="Draw a world file as a PNG."
    )
    ap.add_argument("world", type=Path, help="a fetch-world/1 YAML file")
    ap.add_argument("out", type=Path, help="the PNG to write")
    args = ap.parse_args(argv)
    try:
        world = load_world(args.world)
    except WorldFileError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    if args.out.suffix.lower() != ".png":
        print(f"error: {args.out}: the picture is written as PNG (name it .png)", file=sys.stderr)
        return 2
    try:
        ok = cv2.imwrite(str(args.out), draw(world))
    except cv2.error as exc:
        ok, why = False, str(exc).strip()
    else:
        why = "the folder does not exist or is not writable"
    if not ok:
        print(f"error: {args.out}: cannot write the picture ({why})", file=sys.stderr)
        return 2
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
