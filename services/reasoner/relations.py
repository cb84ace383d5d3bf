"""How well one perceived item fits one RDT node: the degree in [0, 1] of each relation.

- FURNITURE nodes: the histogram of forces (F2) between the candidate's and the
  reference's footprints, read around the direction the relation names, times a nearness
  factor. The direction is taken in two reference frames:
  * intrinsic: the reference's own front (``front_yaw``: a couch's seating side);
  * relative: as seen by the robot from the viewpoint (the pose entering the room), or from
    the item the node names as its viewpoint: the reference's "front" is its side facing
    the viewer, "behind" the far side, left and right the viewer's left and right.
  ``side`` (next to, beside), ``between`` and the named parts (head, foot, far/near end) do
  not depend on the frame.
- ROBOT nodes: the candidate's bearing from the viewpoint (a soft half-plane).
- ROOM / WALL nodes (:mod:`regions`): where the candidate lies in the room's extent, seen
  from the entry; walls in metres.

Every degree takes a perceived item or :class:`Probes`, small squares imagined at many points
(``potential.py`` rates unseen places with them), one value per probe. An item's force
histogram is the raster one of :mod:`force_histogram`; a probe's the same F2 integral over
the plane, on sampled lines for all probes at once (within 0.02 of the raster degree).
``grounding.py`` combines the degrees into rankings.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from services.reasoner.force_histogram import f2_histogram, footprint_raster
from services.reasoner.regions import region_degree
from shared.geometry import Box
from shared.grounding import box_of, matches
from shared.schema import FurniturePercept, Pose, RdtNode

DIRECTION_ANGLE = {"front": 0.0, "left": math.pi / 2, "right": -math.pi / 2, "back": math.pi}
# "to your left" points into the visual field: ahead on the left more than square left;
# "slightly to your left" (SLIGHT_ANGLE): ahead, a little to that side
ROBOT_ANGLE = {"front": 0.0, "left": math.radians(75), "right": -math.radians(75), "back": math.pi}
SLIGHT_ANGLE = {"left": math.radians(25), "right": -math.radians(25)}
FRAME_FREE = ("side", "between", "head", "foot", "far_end", "near_end")
ENDS = ("head", "foot", "far_end", "near_end")
UNSEEN_REFERENCE = 0.25  # degree of a relation whose reference has not been perceived
ADJACENT_WEIGHT, ADJACENT_M = 0.75, 0.6  # "next to": any close side, below its ends
NEAR_M = 1.2  # distance scale of the nearness factor of furniture relations
BETWEEN_SPREAD = 0.35  # "between": off the line joining the two, as a share of its length
END_SCALE_M, END_REACH_M, END_TOUCH = 0.5, 0.7, 0.8  # "at the head of": see end_degree
ROBOT_NEAR_M = 8.0  # distance scale of the preference for near items in ROBOT relations
ROBOT_SHARPNESS = 0.7  # exponent of the bearing's cosine in ROBOT relations
FRAME_RATIO = 2.0  # the best item's scores in the two frames differ this much: ambiguous
SOFT_FLOOR = 0.05  # a node's factor in a score: SOFT_FLOOR + (1 - SOFT_FLOOR) * degree
AHEAD_NEAR_M = 4.0  # after a dynamic description's moves: distance scale of "ahead"
PIXEL_M = 0.05
N_DIRECTIONS = 72
PROBE_LINES = 8  # lines sampled across the overlap of two footprints, per direction
FIT_GAP_M, MIN_PROBE_HALF_M = 0.1, 0.05  # a probe beside a reference: see fitted()


@dataclass(frozen=True, kw_only=True, eq=False)
class Probes:
    """Squares of side ``2 * half_m`` centred at ``x_m``, ``y_m`` (arrays): table-like items
    imagined at points, scored by the degree functions below one value per probe. Next to
    a reference a probe is only as large as fits beside it (:func:`fitted`)."""

    x_m: np.ndarray
    y_m: np.ndarray
    half_m: float | np.ndarray

    center = property(lambda self: (self.x_m, self.y_m))
    center_x_m = property(lambda self: self.x_m)
    center_y_m = property(lambda self: self.y_m)
    size_x_m = size_y_m = property(lambda self: 2 * self.half_m)
    xmin = property(lambda self: self.x_m - self.half_m)
    xmax = property(lambda self: self.x_m + self.half_m)
    ymin = property(lambda self: self.y_m - self.half_m)
    ymax = property(lambda self: self.y_m + self.half_m)


def fitted(c, ref: Box):
    """A probe as large as it may be and stay ``FIT_GAP_M`` clear of ``ref`` (a table
    whose centre is 30 cm behind a couch is a narrow one, not one under the couch), at
    least ``MIN_PROBE_HALF_M``; a real item's footprint as it is."""
    if not isinstance(c, Probes):
        return c
    half = np.clip(np.maximum(*_gaps(ref, *c.center)) - FIT_GAP_M, MIN_PROBE_HALF_M, c.half_m)
    return Probes(x_m=c.x_m, y_m=c.y_m, half_m=half)


def _value(c, v):
    """A degree as the caller's kind: a float for an item, an array for probes."""
    return np.broadcast_to(np.asarray(v, float), c.x_m.shape) if isinstance(c, Probes) else float(v)


@lru_cache(maxsize=4096)
def _histogram(a: Box, b: Box) -> np.ndarray:
    xmin, ymin = min(a.xmin, b.xmin) - 0.1, min(a.ymin, b.ymin) - 0.1
    xmax, ymax = max(a.xmax, b.xmax) + 0.1, max(a.ymax, b.ymax) + 0.1
    shape = (int(math.ceil((ymax - ymin) / PIXEL_M)), int(math.ceil((xmax - xmin) / PIXEL_M)))
    ra = footprint_raster([(a.xmin, a.ymin, a.xmax, a.ymax)], (xmin, ymin), shape, PIXEL_M)
    rb = footprint_raster([(b.xmin, b.ymin, b.xmax, b.ymax)], (xmin, ymin), shape, PIXEL_M)
    if (ra & rb).any():
        return np.zeros(N_DIRECTIONS + 1)
    return f2_histogram(ra, rb, N_DIRECTIONS)


def _chord(s, u, n, cx, cy, hx, hy):
    """Where the lines {s n + t u} cross the box centred at (cx, cy): (t0, t1)."""
    ux, uy = (np.where(np.abs(v) < 1e-9, 1e-9, v) for v in u)
    tc, ds = cx * u[0] + cy * u[1], s - (cx * n[0] + cy * n[1])
    kx, ky, wx, wy = -n[0] / ux, -n[1] / uy, hx / np.abs(ux), hy / np.abs(uy)
    mx, my = ds * kx, ds * ky
    return tc + np.maximum(mx - wx, my - wy), tc + np.minimum(mx + wx, my + wy)


@lru_cache(maxsize=256)
def _probe_histograms(xs: bytes, ys: bytes, hs: bytes, b: Box) -> np.ndarray:
    """F2 histograms (probes x N_DIRECTIONS) of probes relative to ``b``: for each direction,
    the integral over lines of phi_2 = ln((x+y)(y+z) / (y(x+y+z))) of the two chords."""
    px, py, half_m = (np.frombuffer(v)[:, None, None] for v in (xs, ys, hs))
    theta = math.pi * np.arange(N_DIRECTIONS // 2) / (N_DIRECTIONS // 2)
    u = (np.cos(theta)[:, None], np.sin(theta)[:, None])
    n = (-u[1], u[0])
    (bx, by), hx, hy = b.center, (b.xmax - b.xmin) / 2, (b.ymax - b.ymin) / 2
    pc, pr = px * n[0] + py * n[1], half_m * (np.abs(n[0]) + np.abs(n[1]))
    bc, br = bx * n[0] + by * n[1], hx * np.abs(n[0]) + hy * np.abs(n[1])
    lo, hi = np.maximum(pc - pr, bc - br), np.minimum(pc + pr, bc + br)
    width = np.maximum(hi - lo, 0.0)
    s = lo + width * (np.arange(PROBE_LINES) + 0.5) / PROBE_LINES
    a0, a1 = _chord(s, u, n, px, py, half_m, half_m)
    b0, b1 = _chord(s, u, n, bx, by, hx, hy)
    x, z = np.maximum(a1 - a0, 0.0), np.maximum(b1 - b0, 0.0)
    out = []
    for y in (a0 - b1, b0 - a1):  # A ahead of B along theta, then along theta + pi
        with np.errstate(divide="ignore", invalid="ignore"):
            phi = np.log((x + y) * (y + z) / (y * (x + y + z)))
        out.append(np.where(y > 0, np.nan_to_num(phi), 0.0).mean(-1) * width[..., 0])
    hist = np.concatenate(out, axis=1)
    apart = box_gap(Probes(x_m=px[:, 0, 0], y_m=py[:, 0, 0], half_m=half_m[:, 0, 0]), b) >= PIXEL_M
    return np.where(apart[:, None], hist, 0.0)


def hof_degree(argument: Box | Probes, referent: Box, direction_rad: float):
    """Degree to which ``argument`` lies in world direction ``direction_rad`` of ``referent``:
    mu = sum_{|t_k - d| < pi/2} F2(t_k) cos^2(t_k - d) / sum_k F2(t_k); 0 for footprints
    that touch or overlap."""
    if isinstance(argument, Probes):
        half = np.broadcast_to(argument.half_m, argument.x_m.shape)
        xs, ys, hs = (np.ascontiguousarray(v, float).tobytes() for v in (*argument.center, half))
        h = _probe_histograms(xs, ys, hs, referent)
    else:
        h = _histogram(argument, referent)[:-1]
    total = h.sum(axis=-1)
    theta = 2.0 * math.pi * np.arange(h.shape[-1]) / h.shape[-1]
    diff = np.abs((theta - direction_rad + math.pi) % (2 * math.pi) - math.pi)
    weight = np.where(diff < math.pi / 2, np.cos(diff) ** 2, 0.0)
    ok = np.isfinite(total) & (total > 0.0)
    with np.errstate(invalid="ignore"):  # touching footprints: infinite bins, degree 0
        mu = np.where(ok, (h * weight).sum(axis=-1) / np.where(ok, total, 1.0), 0.0)
    return mu if isinstance(argument, Probes) else float(mu)


def box_gap(a, b):
    """The smallest distance between two boxes (0 when they touch or overlap)."""
    dx = np.maximum(np.maximum(b.xmin - a.xmax, 0.0), a.xmin - b.xmax)
    dy = np.maximum(np.maximum(b.ymin - a.ymax, 0.0), a.ymin - b.ymax)
    return np.hypot(dx, dy)


def _gaps(b: Box, x, y):
    """How far (x, y) lies outside ``b`` along x and along y (0 inside its span)."""
    dx = np.maximum(np.maximum(b.xmin - x, 0.0), x - b.xmax)
    return dx, np.maximum(np.maximum(b.ymin - y, 0.0), y - b.ymax)


def nearness(a, b: Box, scale_m: float = NEAR_M):
    """exp(-gap / scale): the gap from ``b`` to ``a``'s centre, less ``a``'s half-diagonal."""
    dx, dy = _gaps(b, *a.center)
    reach = np.hypot(a.xmax - a.xmin, a.ymax - a.ymin) / 2
    return np.exp(-np.maximum(np.hypot(dx, dy) - reach, 0.0) / scale_m)


def frame_front(ref: FurniturePercept, frame: str, viewer: Pose) -> float:
    """World direction of the reference's 'front' in ``frame``."""
    if frame == "intrinsic":
        return ref.front_yaw_rad
    return math.atan2(viewer.y_m - ref.center_y_m, viewer.x_m - ref.center_x_m)


def node_viewer(node: RdtNode, furniture, viewer: Pose) -> Pose:
    """Where a node's relative frame is seen from: the item it names as the viewpoint ("from
    the dresser") once perceived, else the robot's viewpoint."""
    seat = next((f for f in furniture if matches(f, node.viewer_object)), None)
    if not node.viewer_object or seat is None:
        return viewer
    return Pose(x_m=seat.center_x_m, y_m=seat.center_y_m, yaw_rad=0.0)


def furniture_degree(
    c: FurniturePercept | Probes,
    node: RdtNode,
    memory: dict[str, FurniturePercept],
    frame: str,
    viewer: Pose,
) -> tuple[float | np.ndarray, str]:
    """The degree of a FURNITURE node for ``c`` (the best over the references it may mean)
    and why; for :class:`Probes` one degree per probe (and no reason)."""
    cid = getattr(c, "id", None)
    refs = [f for f in memory.values() if matches(f, node.reference_object) and f.id != cid]
    if not refs:
        return _value(c, UNSEEN_REFERENCE), f"no {node.reference_object} seen yet"
    if node.viewer_object and not any(matches(f, node.viewer_object) for f in memory.values()):
        return _value(c, UNSEEN_REFERENCE), f"no {node.viewer_object} seen yet (the viewpoint)"
    cb = c if isinstance(c, Probes) else box_of(c)
    best, why = _value(c, 0.0), ""
    if node.direction == "between":
        second = node.second_reference_object or node.reference_object
        others = [f for f in memory.values() if matches(f, second) and f.id != cid]
        terms = _between_terms(cb, refs, others)
        none = "no pair of references seen"
    else:
        terms = (_reference_term(cb, r, node.direction, frame, viewer) for r in refs)
        none = ""
    for deg, reason in terms:
        if isinstance(c, Probes):
            best = np.maximum(best, deg)
        elif deg > best:
            best, why = float(deg), reason
    return best, why or none


def _between_terms(cb, refs, others) -> Iterator[tuple]:
    """'Between' two references: on each one's side facing the other, near the line joining
    them (a Gaussian falloff over ``BETWEEN_SPREAD`` of its length)."""
    for r1 in refs:
        for r2 in others:
            if r1.id == r2.id:
                continue
            b1, b2 = box_of(r1), box_of(r2)
            (x1, y1), (x2, y2) = b1.center, b2.center
            d12 = math.atan2(y2 - y1, x2 - x1)
            fit = fitted(fitted(cb, b1), b2)
            deg = np.minimum(hof_degree(fit, b1, d12), hof_degree(fit, b2, d12 + math.pi))
            length = max(math.hypot(x2 - x1, y2 - y1), 1e-6)
            cx, cy = cb.center
            off = np.abs((x2 - x1) * (cy - y1) - (y2 - y1) * (cx - x1)) / length
            deg = deg * np.exp(-((off / (BETWEEN_SPREAD * length)) ** 2))
            yield deg, f"between {r1.id} and {r2.id}"


def _reference_term(cb, r: FurniturePercept, direction: str, frame: str, viewer: Pose):
    """The degree of ``direction`` of one reference ``r`` in ``frame``, and why."""
    rb = box_of(r)
    cb = fitted(cb, rb)
    if direction in ENDS:
        if direction in ("far_end", "near_end"):
            yaw = viewed_end_yaw(r, direction == "far_end", viewer)
        else:
            yaw = r.front_yaw_rad + (math.pi if direction == "head" else 0.0)
        return end_degree(cb, rb, yaw), f"by the {direction.replace('_', ' ')} of {r.id}"
    # "next to" / "beside" name the item's own ends whatever the viewpoint
    front = r.front_yaw_rad if direction == "side" else frame_front(r, frame, viewer)
    if direction == "side":  # at either end, or at least close by on any side
        ends = np.maximum(*(hof_degree(cb, rb, front + a) for a in (math.pi / 2, -math.pi / 2)))
        deg = np.maximum(ends, ADJACENT_WEIGHT * np.exp(-box_gap(cb, rb) / ADJACENT_M))
    else:
        angle = DIRECTION_ANGLE.get(direction, 0.0)
        if frame == "relative" and direction in ("left", "right"):
            angle = -angle  # facing the reference, the viewer's left is its right
        deg = hof_degree(cb, rb, front + angle)
    tag = "" if direction in FRAME_FREE else f", {frame} frame"
    return deg * nearness(cb, rb), f"{direction} of {r.id}{tag}"


def viewed_end_yaw(ref: FurniturePercept, far: bool, viewer: Pose) -> float:
    """World direction of the end of ``ref``'s long axis farther from (``far``) or nearer to
    the viewer: "at the far end of the couch"."""
    base = 0.0 if ref.size_x_m >= ref.size_y_m else math.pi / 2
    ends = []
    for yaw in (base, base + math.pi):
        half = (ref.size_x_m if base == 0.0 else ref.size_y_m) / 2
        ex = ref.center_x_m + math.cos(yaw) * half
        ey = ref.center_y_m + math.sin(yaw) * half
        ends.append((math.hypot(ex - viewer.x_m, ey - viewer.y_m), yaw))
    return (max if far else min)(ends)[1]


def end_degree(c, ref: Box, end_yaw: float, scale_m: float = END_SCALE_M):
    """How close ``c`` is to the end of ``ref`` facing ``end_yaw`` (a bed's head or foot):
    1 inside a strip along that end, as deep as a third of the item and reaching
    ``END_REACH_M`` beyond it on each side and outward; else exp(-d / scale) with d the gap
    to the strip (times ``END_TOUCH`` when touching it)."""
    ux, uy = math.cos(end_yaw), math.sin(end_yaw)
    cx, cy = ref.center
    hx, hy = (ref.xmax - ref.xmin) / 2, (ref.ymax - ref.ymin) / 2
    reach = END_REACH_M
    if abs(ux) >= abs(uy):  # the end is an east or west face
        x_end = cx + math.copysign(hx, ux)
        inner = x_end - math.copysign(2 * hx / 3, ux)
        lo, hi = min(x_end, inner) - (reach if ux < 0 else 0.0), max(x_end, inner)
        strip = Box(lo, ref.ymin - reach, hi + (reach if ux > 0 else 0.0), ref.ymax + reach)
    else:
        y_end = cy + math.copysign(hy, uy)
        inner = y_end - math.copysign(2 * hy / 3, uy)
        lo, hi = min(y_end, inner) - (reach if uy < 0 else 0.0), max(y_end, inner)
        strip = Box(ref.xmin - reach, lo, ref.xmax + reach, hi + (reach if uy > 0 else 0.0))
    inside = (c.xmin >= strip.xmin) & (c.xmax <= strip.xmax)
    inside = inside & (c.ymin >= strip.ymin) & (c.ymax <= strip.ymax)
    d = box_gap(c, strip)
    return np.where(inside, 1.0, np.exp(-d / scale_m) * np.where(d == 0.0, END_TOUCH, 1.0))


def robot_degree(c: FurniturePercept | Probes, direction: str, pose: Pose, slight: bool = False):
    """'To your left', 'in front of you': max(0, cos(bearing - direction))^0.7, times a
    mild preference for what is near (exp(-d / 8 m)): of two items ahead, the nearer one.
    ``slight`` ("slightly to your left"): the direction is ahead and a little to that side."""
    if direction == "middle":
        return _value(c, 1.0)
    dx, dy = c.center_x_m - pose.x_m, c.center_y_m - pose.y_m
    angles = SLIGHT_ANGLE if slight and direction in SLIGHT_ANGLE else ROBOT_ANGLE
    diff = np.arctan2(dy, dx) - pose.yaw_rad - angles.get(direction, 0.0)
    ahead = np.maximum(0.0, np.cos(diff)) ** ROBOT_SHARPNESS
    return _value(c, ahead * np.exp(-np.hypot(dx, dy) / ROBOT_NEAR_M))


def room_degree(c: FurniturePercept | Probes, node: RdtNode, pose: Pose, room: Box, wall: bool):
    """Where the candidate lies in the room, in the frame of the entry pose."""
    fwd = (math.cos(pose.yaw_rad), math.sin(pose.yaw_rad))
    left = (-fwd[1], fwd[0])

    def fraction(axis: tuple[float, float]):
        vals = [(x - pose.x_m) * axis[0] + (y - pose.y_m) * axis[1] for x, y in room.corners()]
        v = (c.center_x_m - pose.x_m) * axis[0] + (c.center_y_m - pose.y_m) * axis[1]
        return (v - min(vals)) / max(max(vals) - min(vals), 1e-6)

    halves = tuple(abs(a[0]) * c.size_x_m / 2 + abs(a[1]) * c.size_y_m / 2 for a in (fwd, left))
    extent = (_extent(room, fwd), _extent(room, left))
    deg = region_degree(node.direction, fraction(fwd), fraction(left), wall, extent, halves)
    return _value(c, deg)


def ahead_factor(c: FurniturePercept | Probes, current: Pose):
    """After a dynamic description's moves ("...and you'll find it"): ahead, and near."""
    dist = np.hypot(c.center_x_m - current.x_m, c.center_y_m - current.y_m)
    return _value(c, soft(robot_degree(c, "front", current)) * np.exp(-dist / AHEAD_NEAR_M))


def soft(degree):
    """A node's factor in a candidate's score: a soft AND that never zeroes a candidate."""
    return SOFT_FLOOR + (1.0 - SOFT_FLOOR) * degree


def _extent(room: Box, axis: tuple[float, float]) -> float:
    vals = [x * axis[0] + y * axis[1] for x, y in room.corners()]
    return max(vals) - min(vals)
