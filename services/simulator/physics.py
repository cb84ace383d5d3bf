"""2-D rigid-body physics of one differential-drive robot in the world (pymunk, metres).

Walls (zero-thickness segments) and every furniture footprint (an axis-aligned box) are static
shapes. The robot is a dynamic circle driven through a kinematic control body by a pivot joint
and a gear joint with ``max_bias = 0`` and a large ``max_force`` (the Chipmunk "tank"
pattern): the joints impose the commanded velocity as strongly as they can, contacts win, so
the robot stops at walls and furniture instead of sinking into them. The robot body's
velocity is never set directly.

One :meth:`RobotPhysics.step` is one tick (``TICK_S`` of simulated time) integrated in
``SUBSTEPS`` equal substeps. ``contacts`` counts the substeps in which the robot began
touching at least one static shape it was not touching before (a collision handler's
``begin`` callback); it is cumulative since the last :meth:`RobotPhysics.reset`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import pymunk

from shared.geometry import wrap_angle
from shared.world import RobotSpec, World

TICK_S = 0.1
SUBSTEPS = 20  # 5 ms: a contact sinks at most ~2 mm (10 ms substeps: ~4-5 mm)
COLLISION_SLOP_M = 0.001
SOLVER_ITERATIONS = 20

ROBOT_MASS_KG = 10.0  # a Pioneer 3DX weighs about 9 kg
# Large enough to reach any commanded velocity within one substep (0.5 m/s in 5 ms needs
# 1,000 N on 10 kg; 1 rad/s in 5 ms needs ~63 N m on the disc), yet finite: with forces 100x
# larger the joints out-fight the contact solver at corners and the robot sinks centimetres.
LINEAR_MAX_FORCE_N = 1.0e3
ANGULAR_MAX_TORQUE_NM = 1.0e3

ROBOT_TYPE = 1  # pymunk collision types
OBSTACLE_TYPE = 2


@dataclass(frozen=True, kw_only=True)
class RobotState:
    """Ground-truth pose (world frame) and measured body-frame velocity."""

    x_m: float
    y_m: float
    yaw_rad: float  # in (-pi, pi]
    v_mps: float  # along the heading, + forward
    w_radps: float  # + counter-clockwise
    contacts: int


def clamp(value: float, limit: float) -> float:
    """``value`` limited to ``[-limit, limit]``."""
    return max(-limit, min(limit, value))


def clamp_command(v_mps: float, w_radps: float, spec: RobotSpec) -> tuple[float, float]:
    """A body-frame command limited to the robot's maximum linear and angular speeds."""
    return (clamp(v_mps, spec.max_linear_speed_mps), clamp(w_radps, spec.max_angular_speed_radps))


def add_static_world(space: pymunk.Space, world: World) -> list[pymunk.Shape]:
    """Walls and furniture footprints as static shapes of ``space``; returns them."""
    body = space.static_body
    shapes: list[pymunk.Shape] = [pymunk.Segment(body, a, b, 0.0) for a, b in world.walls]
    for item in world.furniture:
        box = item.box
        shapes.append(
            pymunk.Poly.create_box_bb(body, pymunk.BB(box.xmin, box.ymin, box.xmax, box.ymax))
        )
    for shape in shapes:
        shape.collision_type = OBSTACLE_TYPE
        shape.friction = 0.0
        shape.elasticity = 0.0
    space.add(*shapes)
    return shapes


class RobotPhysics:
    """One robot in its own pymunk space; :meth:`reset` puts it back at the start pose."""

    def __init__(self, world: World, tick_s: float = TICK_S, substeps: int = SUBSTEPS) -> None:
        if tick_s <= 0 or substeps < 1:
            raise ValueError("tick_s must be positive and substeps at least 1")
        self.world, self.spec = world, world.robot
        self.tick_s, self.substeps = tick_s, substeps
        self.reset()

    def reset(
        self, x_m: float | None = None, y_m: float | None = None, yaw_rad: float | None = None
    ) -> None:
        """A fresh space with the robot at rest at the given pose (default: the start pose)."""
        spec = self.spec
        x = spec.start_x_m if x_m is None else x_m
        y = spec.start_y_m if y_m is None else y_m
        yaw = spec.start_yaw_rad if yaw_rad is None else yaw_rad

        space = pymunk.Space()
        space.gravity = (0.0, 0.0)
        space.collision_slop = COLLISION_SLOP_M
        space.iterations = SOLVER_ITERATIONS
        add_static_world(space, self.world)

        body = pymunk.Body(ROBOT_MASS_KG, pymunk.moment_for_circle(ROBOT_MASS_KG, 0, spec.radius_m))
        body.position, body.angle = (x, y), yaw
        shape = pymunk.Circle(body, spec.radius_m)
        shape.collision_type, shape.friction, shape.elasticity = ROBOT_TYPE, 0.0, 0.0

        control = pymunk.Body(body_type=pymunk.Body.KINEMATIC)
        control.position, control.angle = (x, y), yaw
        pivot = pymunk.PivotJoint(control, body, (0, 0), (0, 0))
        pivot.max_bias, pivot.max_force = 0.0, LINEAR_MAX_FORCE_N
        gear = pymunk.GearJoint(control, body, 0.0, 1.0)
        gear.max_bias, gear.max_force = 0.0, ANGULAR_MAX_TORQUE_NM
        space.add(body, shape, control, pivot, gear)
        space.on_collision(ROBOT_TYPE, OBSTACLE_TYPE, begin=self._on_begin)

        self.space, self.body, self.control = space, body, control
        self.contacts = 0
        self._began = False

    def _on_begin(self, _arbiter: pymunk.Arbiter, _space: pymunk.Space, _data: object) -> None:
        self._began = True  # collision still processed (process_collision stays True)

    def step(self, v_mps: float, w_radps: float) -> RobotState:
        """Advance one tick with the body-frame command (clamped); the state after it."""
        v, w = clamp_command(v_mps, w_radps, self.spec)
        dt = self.tick_s / self.substeps
        body, control = self.body, self.control
        for _ in range(self.substeps):
            # The control body follows the robot and carries the commanded velocity; the
            # joints (max_bias 0) transfer that velocity, never a position correction.
            control.position, control.angle = body.position, body.angle
            control.velocity = body.rotation_vector * v
            control.angular_velocity = w
            self._began = False
            self.space.step(dt)
            if self._began:
                self.contacts += 1
        return self.state

    @property
    def state(self) -> RobotState:
        body = self.body
        heading = body.rotation_vector
        return RobotState(
            x_m=body.position.x,
            y_m=body.position.y,
            yaw_rad=wrap_angle(body.angle),
            v_mps=body.velocity.dot(heading),
            w_radps=body.angular_velocity,
            contacts=self.contacts,
        )

    def clearance_m(self) -> float:
        """Distance from the robot's circle to the nearest static shape (< 0: penetration)."""
        centre = self.body.position
        best = math.inf
        for shape in self.space.static_body.shapes:
            best = min(best, shape.point_query(centre).distance)
        return best - self.spec.radius_m
