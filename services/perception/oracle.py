"""Per-robot state of the perception oracle (pure logic, no bus): messages in, messages out.

Each robot has the home and scenario of its trial (``TrialStart.world``, ``.scenario``) and
the pose of its last odometry tick. Every odometry tick yields one ``Percepts`` with that
tick's pose (also when nothing is in view: the planner runs on it); a ``TrialEnd`` yields the
``SensorSnapshot`` taken at the last pose (the world's start pose when the trial has had no
odometry yet).
"""

from __future__ import annotations

from dataclasses import dataclass

from services.perception.outcome import judge
from services.perception.snapshot import Caption, render_png
from services.perception.visibility import scene_for
from shared.schema import Odometry, Percepts, SensorSnapshot, TrialEnd, TrialStart
from shared.world import World
from shared.worlds import Worlds


@dataclass
class RobotState:
    world: World
    scenario: str
    trial: str = ""
    pose: tuple[float, float, float] | None = None  # (x_m, y_m, yaw_rad) of the last tick
    pose_trial: str = ""


class Oracle:
    def __init__(self, worlds: Worlds) -> None:
        self.worlds = worlds
        self.robots: dict[str, RobotState] = {}

    def state(self, robot: str) -> RobotState | None:
        return self.robots.get(robot)

    def start_trial(self, robot: str, msg: TrialStart) -> None:
        """Adopt the trial's home and scenario; an unknown one raises its typed error
        (:class:`~shared.errors.UnknownWorld`, :class:`~shared.errors.UnknownScenario`) and
        leaves the robot without a trial."""
        self.robots.pop(robot, None)
        world = self.worlds.get(msg.world)
        world.scenario(msg.scenario)
        self.robots[robot] = RobotState(world=world, scenario=msg.scenario, trial=msg.trial)

    def percepts(self, robot: str, odom: Odometry) -> Percepts:
        st = self.robots[robot]
        st.pose, st.pose_trial = (odom.x_m, odom.y_m, odom.yaw_rad), odom.trial
        furniture, objects = scene_for(st.world, st.scenario).perceive(
            odom.x_m, odom.y_m, odom.yaw_rad
        )
        return Percepts(
            robot=robot,
            trial=odom.trial,
            stamp_s=odom.stamp_s,
            tick=odom.tick,
            x_m=odom.x_m,
            y_m=odom.y_m,
            yaw_rad=odom.yaw_rad,
            furniture=furniture,
            objects=objects,
        )

    def snapshot(self, robot: str, end: TrialEnd) -> SensorSnapshot:
        st = self.robots[robot]
        r = st.world.robot
        x, y, yaw = st.pose if st.pose is not None else (r.start_x_m, r.start_y_m, r.start_yaw_rad)
        furniture, objects = scene_for(st.world, st.scenario).perceive(x, y, yaw)
        target = st.world.scenario(st.scenario).target
        furniture_ids = [f.id for f in furniture]
        object_names = [o.name for o in objects]
        verdict = judge(
            end.status, end.message, target.object, target.on, end.target_furniture, object_names
        )
        png = render_png(
            st.world,
            st.scenario,
            x,
            y,
            yaw,
            furniture_ids,
            object_names,
            Caption(
                target_object=target.object,
                target_furniture=target.on,
                success=verdict.success,
                status=verdict.status,
                message=verdict.message,
                trial=end.trial,
                robot=robot,
            ),
        )
        return SensorSnapshot(
            robot=robot,
            trial=end.trial,
            stamp_s=end.stamp_s,
            status=verdict.status,
            message=verdict.message,
            x_m=x,
            y_m=y,
            yaw_rad=yaw,
            target_object=target.object,
            furniture_in_view=furniture_ids,
            objects_in_view=object_names,
            success=verdict.success,
            png=png,
        )
