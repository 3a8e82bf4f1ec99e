"""swimmer_ros: simulation, gait optimization and control of a multi-link anguilliform swimmer.

The core (physics, gaits, optimizers, controllers, recording) imports no rclpy;
the ROS 2 nodes in ``swimmer_ros.nodes`` are thin adapters over it.
"""

__version__ = "0.1.0"
