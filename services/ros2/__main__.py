"""``python -m services.ros2``: the ROS 2 bridge of one robot (docs/ros2.md).

``--role sim`` (the default, node ``ros2``): ROS 2 tools drive the mesh's robot with
``geometry_msgs/msg/Twist`` on ``cmd_vel`` and observe it with ``nav_msgs/msg/Odometry`` on
``odom`` (and ``std_msgs/msg/String`` on ``instruction``). ``--role robot`` (node
``ros2_robot``): a ROS 2 robot takes the simulator's place; the planner drives it with Twist
on its ``cmd_vel`` and its Odometry on ``odom`` is the mesh's odometry. CDR payloads, on the
keys of zenoh-bridge-ros2dds (``--key-form ros2dds``, the default) or of rmw_zenoh
(``--key-form rmw_zenoh``).
"""

from __future__ import annotations

import argparse
import os
import sys

from services.ros2.node import Ros2BridgeNode
from services.ros2.robot import Ros2RobotNode
from shared import keys
from shared.bus import add_bus_arguments, setup_logging
from shared.runtime import Runtime


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m services.ros2", description=__doc__)
    env = os.environ.get
    parser.add_argument(
        "--role",
        choices=("sim", "robot"),
        default="sim",
        help="sim: ROS 2 drives and watches the mesh's robot (default); "
        "robot: the mesh drives a ROS 2 robot in the simulator's place",
    )
    parser.add_argument(
        "--robot",
        default=env("FETCH_ROS2_ROBOT", "robot1"),
        help="the robot id (default $FETCH_ROS2_ROBOT or robot1)",
    )
    parser.add_argument(
        "--key-form",
        choices=keys.ROS_KEY_FORMS,
        default=env("FETCH_ROS2_KEY_FORM") or keys.ROS2DDS,
        help="zenoh-bridge-ros2dds keys (cmd_vel) or rmw_zenoh keys "
        "(<domain>/cmd_vel/<type>/<hash>); default $FETCH_ROS2_KEY_FORM or ros2dds",
    )
    parser.add_argument(
        "--namespace",
        default=env("FETCH_ROS2_NAMESPACE", ""),
        help="ROS 2 namespace of the topics (default $FETCH_ROS2_NAMESPACE, else none)",
    )
    parser.add_argument(
        "--humble",
        action="store_true",
        default=env("ROS_DISTRO") == "humble",
        help="rmw_zenoh keys as Humble writes them (TypeHashNotSupported for the type hash); "
        "default when $ROS_DISTRO is humble",
    )
    parser.add_argument(
        "--odom-period-s",
        type=float,
        default=0.1,
        help="robot role: forward odometry at most this often, ROS time (default 0.1 s)",
    )
    parser.add_argument(
        "--domain",
        default=env("ROS_DOMAIN_ID") or "0",
        help="ROS 2 domain id of the rmw_zenoh keys (default $ROS_DOMAIN_ID or 0)",
    )
    add_bus_arguments(parser)
    args = parser.parse_args(argv)
    setup_logging(args.log_level)
    if args.key_form not in keys.ROS_KEY_FORMS:
        parser.error(f"--key-form must be one of {', '.join(keys.ROS_KEY_FORMS)}")
    try:
        domain = int(args.domain)
        if args.role == "robot":
            node = Ros2RobotNode(
                args.robot,
                args.key_form,
                args.namespace,
                domain,
                args.odom_period_s,
                humble=args.humble,
            )
        else:
            node = Ros2BridgeNode(
                args.robot, args.key_form, args.namespace, domain, humble=args.humble
            )
    except ValueError as exc:
        print(f"python -m services.ros2: {exc}", file=sys.stderr)
        return 2
    for topic, key_expr in node.ros2_keys().items():
        node.log.info("ROS 2 %s on %s", topic, key_expr)
    Runtime([node], args.router, args.zenoh_config).run()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
