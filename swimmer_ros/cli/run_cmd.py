"""``swimmer run <node> [--ros-args ...]``: one node in this process, as ``ros2 run swimmer_ros <node>``."""
from __future__ import annotations

import argparse
import importlib

from swimmer_ros.nodes.launching import NODE_NAMES, SINGLE_PROCESS, node_module

NAME = "run"
HELP = "Run one node (plant, gait_generator, speed_controller, navigator; graph = all four in one process)."


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("node", choices=[*NODE_NAMES, SINGLE_PROCESS])
    p.add_argument("ros_args", nargs=argparse.REMAINDER,
                   help="--ros-args ... as for ros2 run (e.g. --ros-args --params-file "
                        "config/nodes.yaml -p use_sim_time:=true)")


def run(args: argparse.Namespace) -> int:
    module = importlib.import_module(node_module(args.node))
    return module.main([f"swimmer_{args.node}", *args.ros_args])
