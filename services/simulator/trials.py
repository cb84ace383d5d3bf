"""Trial bookkeeping of the simulator, per robot: reset, lock-step / real-time ticks, budget.

Pure logic (no Zenoh): every method takes a decoded message and returns the publications it
causes as ``(stream, message)`` pairs, which the node (``node.py``) returns to its bus.

* ``start``: reset the robot's own physics to the start pose, tick 0, publish odometry 0.
* ``command``: lock-step, a command for the current tick of the current trial advances one
  tick and publishes the odometry of the next tick; anything else is ignored (logged at
  debug). Real-time, it becomes the robot's latest command.
* ``tick_all`` (real-time only): advance every running robot one tick with its latest command;
  no command, or one older than ``stale_after_s`` of wall time, means stand still.
* ``end``: stop ticking the robot.
* When a trial's simulated time reaches ``max_sim_s``, the simulator ends it itself with a
  ``TrialEnd(status=TIMEOUT)``.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass

from services.simulator.physics import TICK_S, RobotPhysics, RobotState
from shared import keys
from shared.schema import Message, Odometry, Status, TrialEnd, TrialStart, VelocityCommand
from shared.world import World
from shared.worlds import Worlds

STALE_COMMAND_S = 0.5

Publication = tuple[str, Message]  # (stream, message)

log = logging.getLogger("fetch.simulator")


@dataclass
class RobotTrial:
    """The simulator's state of one robot."""

    physics: RobotPhysics
    world: World
    scenario: str
    trial: str = ""
    tick: int = 0
    running: bool = False
    command: tuple[float, float] = (0.0, 0.0)  # latest (v_mps, w_radps), real-time mode
    command_wall_s: float = -math.inf  # when it arrived (monotonic wall clock)


class Simulator:
    """Every robot's trial; ``lockstep`` False means real-time mode (``tick_all`` drives)."""

    def __init__(
        self,
        worlds: Worlds,
        max_sim_s: float,
        lockstep: bool = True,
        tick_s: float = TICK_S,
        stale_after_s: float = STALE_COMMAND_S,
    ) -> None:
        if not max_sim_s > 0:
            raise ValueError(f"max_sim_s must be positive, got {max_sim_s}")
        self.worlds = worlds
        self.max_sim_s, self.lockstep = max_sim_s, lockstep
        self.tick_s, self.stale_after_s = tick_s, stale_after_s
        self.max_ticks = max(1, math.ceil(max_sim_s / tick_s - 1e-9))
        self.robots: dict[str, RobotTrial] = {}

    # --- messages ------------------------------------------------------------------------
    def start(self, robot: str, msg: TrialStart) -> list[Publication]:
        """Reset ``robot`` for trial ``msg.trial`` in the home and scenario it names; an
        unknown one raises its typed error (``shared.errors``) and stops the robot."""
        state = self.robots.get(robot)
        if state:
            state.running = False  # the start replaces any trial, even when it fails
        world = self.worlds.get(msg.world)
        world.scenario(msg.scenario)
        scenario = msg.scenario
        if state is None or state.world is not world:
            state = self.robots[robot] = RobotTrial(
                physics=RobotPhysics(world, self.tick_s), world=world, scenario=scenario
            )
        else:
            state.physics.reset()
        state.scenario, state.trial, state.tick, state.running = scenario, msg.trial, 0, True
        state.command, state.command_wall_s = (0.0, 0.0), -math.inf
        log.info("robot %s: trial %r starts (scenario %s)", robot, msg.trial, scenario)
        return [(keys.ODOM, self._odometry(robot, state, state.physics.state))]

    def command(self, robot: str, msg: VelocityCommand, now_s: float = 0.0) -> list[Publication]:
        """Apply (lock-step) or store (real-time) a velocity command; ``now_s`` is wall time."""
        state = self.robots.get(robot)
        if state is None or not state.running:
            log.debug("robot %s: no running trial, command ignored", robot)
            return []
        if msg.trial != state.trial:
            log.debug(
                "robot %s: command for trial %r during %r ignored", robot, msg.trial, state.trial
            )
            return []
        if not self.lockstep:
            state.command, state.command_wall_s = (msg.v_mps, msg.w_radps), now_s
            return []
        if msg.tick != state.tick:
            log.debug(
                "robot %s: command for tick %d at tick %d ignored", robot, msg.tick, state.tick
            )
            return []
        return self._advance(robot, state, msg.v_mps, msg.w_radps)

    def end(self, robot: str, msg: TrialEnd) -> bool:
        """Stop ticking ``robot`` if ``msg`` ends its current trial; whether it did."""
        state = self.robots.get(robot)
        if state is None or not state.running or msg.trial != state.trial:
            return False
        state.running = False
        log.info(
            "robot %s: trial %r ended at tick %d (%s)", robot, state.trial, state.tick, msg.status
        )
        return True

    def tick_all(self, now_s: float) -> list[tuple[str, Publication]]:
        """Real-time tick of every running robot: ``(robot, publication)`` pairs."""
        out: list[tuple[str, Publication]] = []
        for robot, state in self.robots.items():
            if not state.running:
                continue
            fresh = now_s - state.command_wall_s <= self.stale_after_s
            v, w = state.command if fresh else (0.0, 0.0)
            out.extend((robot, pub) for pub in self._advance(robot, state, v, w))
        return out

    # --- internals -------------------------------------------------------------------------
    def stamp(self, tick: int) -> float:
        return round(tick * self.tick_s, 9)

    def _advance(self, robot: str, state: RobotTrial, v: float, w: float) -> list[Publication]:
        physics = state.physics.step(v, w)
        state.tick += 1
        out: list[Publication] = [(keys.ODOM, self._odometry(robot, state, physics))]
        if state.tick >= self.max_ticks:
            state.running = False
            log.info("robot %s: trial %r timed out at tick %d", robot, state.trial, state.tick)
            out.append(
                (
                    keys.TRIAL_END,
                    TrialEnd(
                        robot=robot,
                        trial=state.trial,
                        stamp_s=self.stamp(state.tick),
                        status=Status.TIMEOUT,
                        message=f"simulated-time budget of {self.max_sim_s:g} s exhausted",
                    ),
                )
            )
        return out

    def _odometry(self, robot: str, state: RobotTrial, s: RobotState) -> Odometry:
        return Odometry(
            robot=robot,
            trial=state.trial,
            stamp_s=self.stamp(state.tick),
            tick=state.tick,
            x_m=s.x_m,
            y_m=s.y_m,
            yaw_rad=s.yaw_rad,
            v_mps=s.v_mps,
            w_radps=s.w_radps,
            contacts=s.contacts,
        )
