"""Test-wide settings.

ROS traffic is isolated before anything imports rclpy: every test run claims its
own ROS_DOMAIN_ID as `swimmer launch --isolated` does (a lock file and no DDS traffic
on it), and localhost-only discovery; the child processes the tests start inherit both,
so parallel runs never cross-talk, and an --isolated graph a test starts never lands on
the run's own domain (it did once in 100 runs when the id came from the process id).
"""
import os

from swimmer_ros.nodes.isolation import claim_free_domain

_CLAIM = claim_free_domain()   # held until the test run exits
os.environ["ROS_DOMAIN_ID"] = str(_CLAIM.domain_id)
os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
os.environ.setdefault("MPLBACKEND", "Agg")
