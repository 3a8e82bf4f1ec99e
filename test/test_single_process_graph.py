"""Smoke test of the single-process graph (console script ``graph``, ``swimmer launch
--single-process``): the four nodes in one process on one executor swim a speed goal and stop
cleanly on SIGINT. Runs on this test run's own ROS domain (test/conftest.py)."""
from __future__ import annotations

import pytest

rclpy = pytest.importorskip("rclpy")

from swimmer_ros.nodes.client import GraphClient  # noqa: E402
from swimmer_ros.nodes.launching import NODE_NAMES, SINGLE_PROCESS, GraphOptions, GraphProcesses  # noqa: E402

pytestmark = pytest.mark.timeout(150)
GOAL = 0.5   # m/s


def _logs(directory) -> str:
    return "\n".join(f"--- {p.name}\n{p.read_text()[-3000:]}" for p in sorted(directory.glob("*.log")))


def test_the_four_nodes_in_one_process_swim_and_stop_cleanly(tmp_path):
    graph = GraphProcesses(GraphOptions(real_time_factor=4.0, single_process=True, log_dir=tmp_path,
                                        parameters={"plant": {"lockstep": True}}))
    context = rclpy.Context()
    rclpy.init(context=context)
    client = GraphClient("test_single_process_client", context=context)
    try:
        graph.start()
        assert list(graph.processes) == [SINGLE_PROCESS]
        assert client.spin_until(lambda: client.odometry_count >= 5, 60.0), _logs(tmp_path)
        names = {name for name, _ in client.get_node_names_and_namespaces()}
        assert set(NODE_NAMES) <= names
        client.send_speed_goal(GOAL)
        start = client.snapshot.t
        assert client.spin_until(lambda: client.snapshot.t > start + 12.0, 60.0), _logs(tmp_path)
        # the whole chain answered: goal -> speed controller -> gait generator -> plant
        assert client.snapshot.goal == GOAL
        assert client.snapshot.speed > 0.5 * GOAL, _logs(tmp_path)
        assert graph.exited() == {}, _logs(tmp_path)
    finally:
        client.destroy_node()
        rclpy.try_shutdown(context=context)
        codes = graph.stop()
    assert codes == {SINGLE_PROCESS: 0}, _logs(tmp_path)
