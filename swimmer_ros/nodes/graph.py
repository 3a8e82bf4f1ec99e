"""Running nodes: one node per process (each node's ``main``) or several in one process.

``run_nodes([PlantNode, GaitGeneratorNode, ...], args)`` initialises rclpy with
the command line (``--ros-args`` remapping, ``-p``, ``--params-file`` apply to
every node; use ``-r <node>:__ns:=...`` style rules to target one), creates the
nodes, spins them on one :class:`~rclpy.executors.SingleThreadedExecutor` and
shuts down cleanly on Ctrl-C or SIGTERM (rclpy's signal handlers turn both into
an :class:`~rclpy.executors.ExternalShutdownException`). A node whose
parameters are refused at start-up is reported in one line, exit status 2.

``python -m swimmer_ros.nodes.graph [--ros-args ...]`` (console script
``graph``) runs all four nodes of the swimmer in one process.
"""
from __future__ import annotations

import sys
from collections.abc import Callable, Sequence

import rclpy
from rclpy._rclpy_pybind11 import RCLError
from rclpy.exceptions import ParameterException
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.node import Node

from swimmer_ros.errors import SwimmerError

NodeFactory = Callable[[], Node]


def node_classes() -> dict[str, type[Node]]:
    """The swimmer's nodes by executable name, in start order."""
    from swimmer_ros.nodes.gait_generator import GaitGeneratorNode
    from swimmer_ros.nodes.navigator import NavigatorNode
    from swimmer_ros.nodes.plant import PlantNode
    from swimmer_ros.nodes.speed_controller import SpeedControllerNode
    return {"plant": PlantNode, "gait_generator": GaitGeneratorNode,
            "speed_controller": SpeedControllerNode, "navigator": NavigatorNode}


def run_nodes(factories: Sequence[NodeFactory], args: Sequence[str] | None = None) -> int:
    """Create the nodes and spin them on one executor until shutdown; returns an exit status."""
    try:
        rclpy.init(args=list(args) if args is not None else None)
    except RCLError as exc:   # unreadable --params-file, malformed --ros-args
        print(f"error: {exc}", file=sys.stderr)
        return 2
    nodes: list[Node] = []
    executor = SingleThreadedExecutor()
    status = 0
    try:
        for factory in factories:
            node = factory()
            nodes.append(node)
            executor.add_node(node)
        executor.spin()
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except (SwimmerError, ParameterException) as exc:
        print(f"error: {exc}", file=sys.stderr)
        status = 2
    finally:
        executor.shutdown()
        for node in nodes:
            node.destroy_node()
        rclpy.try_shutdown()
    return status


def main(args: Sequence[str] | None = None) -> int:
    """All four nodes in this process."""
    return run_nodes(list(node_classes().values()), args)


if __name__ == "__main__":
    sys.exit(main(sys.argv))
