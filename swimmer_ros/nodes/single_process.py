"""The swimmer's four nodes in one process, on one executor (console script ``graph``,
``python -m swimmer_ros.nodes.single_process [--ros-args ...]``); the runner is
:func:`swimmer_ros.nodes.graph.run_nodes`."""
from __future__ import annotations

import sys
from collections.abc import Sequence

from swimmer_ros.nodes.gait_generator import GaitGeneratorNode
from swimmer_ros.nodes.graph import run_nodes
from swimmer_ros.nodes.navigator import NavigatorNode
from swimmer_ros.nodes.plant import PlantNode
from swimmer_ros.nodes.speed_controller import SpeedControllerNode

# In the start order of swimmer_ros.nodes.launching.NODE_NAMES.
NODES = (PlantNode, GaitGeneratorNode, SpeedControllerNode, NavigatorNode)


def main(args: Sequence[str] | None = None) -> int:
    """All four nodes in this process."""
    return run_nodes(NODES, args)


if __name__ == "__main__":
    sys.exit(main(sys.argv))
