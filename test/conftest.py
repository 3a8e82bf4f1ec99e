"""Test-wide settings.

ROS traffic is isolated before anything imports rclpy: every test run gets its
own ROS_DOMAIN_ID (from its process id) and localhost-only discovery, and the
child processes the tests start inherit both, so parallel runs never cross-talk.
"""
import os

os.environ["ROS_DOMAIN_ID"] = str(1 + os.getpid() % 100)
os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
os.environ.setdefault("MPLBACKEND", "Agg")
