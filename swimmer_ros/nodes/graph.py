"""Running nodes: one node per process (each node's ``main``) or several in one process.

``run_nodes([PlantNode, GaitGeneratorNode, ...], args)`` initialises rclpy with
the command line (``--ros-args`` remapping, ``-p``, ``--params-file`` apply to
every node; use ``-r <node>:__ns:=...`` style rules to target one), creates the
nodes, spins them on one executor and shuts down cleanly on Ctrl-C or SIGTERM
(rclpy's signal handlers shut the context down). A node whose parameters are
refused at start-up is reported in one line, exit status 2.

The executor is rclpy's ``EventsExecutor`` (an event queue in C++): on this
project's 2-vCPU machines it halves the graph's CPU at real time and the
odometry -> trajectory latency against the Python ``SingleThreadedExecutor``
(benchmarks/ros_bench.py measures both). ``SWIMMER_EXECUTOR=single`` selects
the latter. Both are driven by ``spin_once`` with a timeout: the EventsExecutor's
``spin()`` never returned here (rclpy 9.1 wheels), not even on SIGTERM.

``python -m swimmer_ros.nodes.graph [--ros-args ...]`` (console script
``graph``) runs all four nodes of the swimmer in one process.
"""
from __future__ import annotations

import os
import sys
from collections.abc import Callable, Sequence

import rclpy
from rclpy._rclpy_pybind11 import RCLError
from rclpy.exceptions import ParameterException
from rclpy.executors import Executor, ExternalShutdownException, SingleThreadedExecutor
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


EXECUTORS = ("events", "single")


def executor_type() -> Callable[[], Executor]:
    """The executor ``SWIMMER_EXECUTOR`` names (events, the default, or single)."""
    choice = os.environ.get("SWIMMER_EXECUTOR", "events")
    if choice not in EXECUTORS:
        raise SwimmerError(f"SWIMMER_EXECUTOR={choice!r} is not one of {', '.join(EXECUTORS)}")
    if choice == "single":
        return SingleThreadedExecutor
    try:
        from rclpy.experimental import EventsExecutor
    except ImportError:   # an rclpy older than Jazzy's
        print("warning: this rclpy has no EventsExecutor; using SingleThreadedExecutor",
              file=sys.stderr)
        return SingleThreadedExecutor
    return EventsExecutor


def run_nodes(factories: Sequence[NodeFactory], args: Sequence[str] | None = None) -> int:
    """Create the nodes and spin them on one executor until shutdown; returns an exit status."""
    try:
        make_executor = executor_type()
        rclpy.init(args=list(args) if args is not None else None)
    except (RCLError, SwimmerError) as exc:   # unreadable --params-file, malformed --ros-args
        print(f"error: {exc}", file=sys.stderr)
        return 2
    nodes: list[Node] = []
    executor: Executor | None = None
    status = 0
    try:
        executor = make_executor()   # (the EventsExecutor refuses nodes with guard conditions)
        for factory in factories:
            node = factory()
            nodes.append(node)
            executor.add_node(node)
        while rclpy.ok():
            executor.spin_once(timeout_sec=0.1)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except (SwimmerError, ParameterException) as exc:
        print(f"error: {exc}", file=sys.stderr)
        status = 2
    finally:
        if executor is not None:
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
