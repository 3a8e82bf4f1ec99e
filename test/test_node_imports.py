"""Nodes load only what they use: the controller nodes run without numba, llvmlite and scipy
(~110 MiB between them), and the plant's and controllers' logic without rclpy. Each import
runs in a fresh interpreter."""
import json
import subprocess
import sys

import pytest

HEAVY = ("numba", "llvmlite", "scipy")


def _loaded(module: str, names: tuple[str, ...]) -> list[str]:
    code = (f"import sys, json, {module}; "
            f"print(json.dumps([n for n in {list(names)!r} if n in sys.modules]))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True, timeout=60)
    return json.loads(out.stdout)


@pytest.mark.parametrize("node", ["speed_controller", "navigator", "gait_generator"])
def test_controller_nodes_load_no_compiler_and_no_scipy(node):
    assert _loaded(f"swimmer_ros.nodes.{node}", HEAVY) == []


@pytest.mark.parametrize("module", ["swimmer_ros.sim.pacing", "swimmer_ros.sim.plant",
                                    "swimmer_ros.control.restarts", "swimmer_ros.gaits.table"])
def test_node_logic_imports_no_rclpy(module):
    assert _loaded(module, ("rclpy",)) == []


@pytest.mark.parametrize("node", ["plant", "speed_controller", "navigator", "gait_generator"])
def test_the_graph_nodes_load_no_recording_code(node):
    """nodes/qos.py converts recorded QoS too; only the recorder and replayer load mcap."""
    assert _loaded(f"swimmer_ros.nodes.{node}", ("swimmer_ros.recording", "mcap", "rosbags")) == []
