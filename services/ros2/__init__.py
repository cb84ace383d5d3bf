"""The ROS 2 bridge: the robot's ``cmd_vel`` and ``odom`` as ROS 2 CDR, and trials as bags."""
