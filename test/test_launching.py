"""The launcher's pieces without processes: parameter precedence, isolation, messages.

Precedence is checked the way rcl resolves it: the files the launcher (and
launch/swimmer.launch.py) passes are given to a real rclpy context and the node's
resolved overrides are read back, in the root namespace and in another one.
"""
from __future__ import annotations

import socket

import numpy as np
import pytest

from swimmer_ros.errors import ParameterError, check_range, number
from swimmer_ros.nodes import isolation
from swimmer_ros.nodes.errors import IsolationError, LaunchError
from swimmer_ros.nodes.isolation import DomainClaim, claim_free_domain, domain_in_use, graph_environment
from swimmer_ros.nodes.launching import GraphOptions, GraphProcesses, NodeEvent
from swimmer_ros.nodes.launching import parameter_files as launch_files
from swimmer_ros.resources import config_path

rclpy = pytest.importorskip("rclpy")

from rclpy.node import Node  # noqa: E402

from swimmer_ros.nodes.graph import command_line_overrides  # noqa: E402
from swimmer_ros.nodes.publisher_watch import duplicate_publishers  # noqa: E402


def _resolved(args: list[str], name: str = "plant", namespace: str = "") -> dict:
    """The parameter overrides node ``name`` gets from ``args``, as rclpy resolves them."""
    context = rclpy.Context()
    rclpy.init(context=context, args=["x", "--ros-args", *args])
    try:
        node = Node(name, namespace=namespace, context=context,
                    parameter_overrides=command_line_overrides(["x", "--ros-args", *args]))
        values = {k: p.value for k, p in node._parameter_overrides.items()}
        node.destroy_node()
        return values
    finally:
        rclpy.try_shutdown(context=context)


@pytest.mark.parametrize("namespace", ["", "/lab"])
def test_launcher_overrides_beat_the_node_sections_of_config_nodes_yaml(tmp_path, namespace):
    robot = config_path("robots/eel12.yaml")
    files = launch_files(GraphOptions(real_time_factor=3.0, robot=robot,
                                      parameters={"plant": {"lockstep": True},
                                                  "navigator": {"k_gamma": 0.3}}), tmp_path)
    args = [a for f in files for a in ("--params-file", str(f))]
    plant = _resolved(args, "plant", namespace)
    assert plant["real_time_factor"] == 3.0 and plant["lockstep"] is True
    assert plant["use_sim_time"] is True
    navigator = _resolved(args, "navigator", namespace)
    assert navigator["k_gamma"] == 0.3
    assert plant["robot"] == navigator["robot"] == str(robot.resolve())   # not nodes.yaml's ''


def test_a_bare_p_beats_a_node_specific_file_entry(tmp_path):
    nodes_yaml = launch_files(GraphOptions(), tmp_path)[0]   # plant: real_time_factor: 1.0
    assert _resolved(["--params-file", str(nodes_yaml)])["real_time_factor"] == 1.0
    args = ["--params-file", str(nodes_yaml), "-p", "real_time_factor:=2.0"]
    assert _resolved(args)["real_time_factor"] == 2.0
    # -p before the file wins too: a bare -p is an explicit override, not a file entry
    args = ["-p", "real_time_factor:=2.5", "--params-file", str(nodes_yaml)]
    assert _resolved(args)["real_time_factor"] == 2.5


def test_command_line_overrides_parse_only_bare_rules_inside_ros_args():
    got = command_line_overrides(["prog", "-p", "a:=1", "--ros-args", "-p", "b:=2.0", "--param",
                                  "c:=[1, 2]", "-p", "plant:d:=3", "-r", "x:=y", "--", "-p",
                                  "e:=4"])
    assert [(p.name, list(p.value) if p.name == "c" else p.value) for p in got] == \
        [("b", 2.0), ("c", [1, 2])]


def test_a_missing_parameter_file_and_a_bad_respawn_delay_are_refused(tmp_path):
    with pytest.raises(LaunchError, match="nope.yaml does not exist"):
        launch_files(GraphOptions(params_files=[tmp_path / "nope.yaml"]), tmp_path)
    with pytest.raises(ParameterError, match=r"respawn_delay=-1.0 s is outside \[0, 3600\] s"):
        GraphProcesses(GraphOptions(respawn_delay=-1.0))


def test_node_events_read_as_sentences():
    assert NodeEvent("speed_controller", status=-9).describe(None) == \
        "speed_controller was killed by SIGKILL; the others keep running"
    assert NodeEvent("plant", status=2).describe(1.0) == \
        "plant exited with status 2; respawning it in 1 s"
    assert NodeEvent("plant", pid=42).describe(1.0) == "plant respawned (pid 42)"


# -- isolation -----------------------------------------------------------------------------

def _unicast_port(domain_id: int, participant: int = 0) -> int:
    return 7400 + 250 * domain_id + 10 + 2 * participant


@pytest.mark.parametrize("participant", [0, 3])
def test_a_bound_discovery_port_marks_the_domain_in_use(tmp_path, participant):
    domain = next(d for d in isolation.DOMAIN_IDS if not domain_in_use(d))
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as held:
        held.bind(("0.0.0.0", _unicast_port(domain, participant)))
        assert domain_in_use(domain)
        # ... so a claim passes it over
        other = domain + 1 if domain + 1 in isolation.DOMAIN_IDS else domain - 1
        with claim_free_domain([domain, other], lock_dir=tmp_path) as claim:
            assert claim.domain_id != domain
    assert not domain_in_use(domain)


def test_two_claims_never_share_a_domain(tmp_path):
    free = [d for d in isolation.DOMAIN_IDS if not domain_in_use(d)][:2]
    with claim_free_domain(free, lock_dir=tmp_path) as first:
        with claim_free_domain(free, lock_dir=tmp_path) as second:
            assert {first.domain_id, second.domain_id} == set(free)
            with pytest.raises(IsolationError, match="no free ROS domain id among the 2 tried"):
                claim_free_domain(free, lock_dir=tmp_path)
    with DomainClaim(free[0], lock_dir=tmp_path):   # released: claimable again
        pass


def test_the_test_run_holds_its_own_domain_so_isolated_graphs_never_land_on_it():
    """conftest claims the run's ROS_DOMAIN_ID (a process-id-derived one, unclaimed, was
    picked by a test's `swimmer launch --isolated` once: the test failed on 73 == 73)."""
    import os

    with pytest.raises(OSError):   # the lock is held, whether or not DDS is up on it yet
        DomainClaim(int(os.environ["ROS_DOMAIN_ID"]))


def test_graph_environment_is_local_unless_asked_and_keeps_the_users_profile():
    env = graph_environment(base={})
    assert env["ROS_AUTOMATIC_DISCOVERY_RANGE"] == "LOCALHOST" and "ROS_DOMAIN_ID" not in env
    assert env["FASTDDS_DEFAULT_PROFILES_FILE"].endswith("fastdds_lease.xml")
    env = graph_environment(7, network=True, base={"FASTRTPS_DEFAULT_PROFILES_FILE": "/my.xml"})
    assert env == {"ROS_AUTOMATIC_DISCOVERY_RANGE": "SUBNET", "ROS_DOMAIN_ID": "7"}
    with pytest.raises(IsolationError, match=r"ROS domain id 250 is outside \[0, 101\]"):
        graph_environment(250)


# -- messages for people -------------------------------------------------------------------

def test_refusals_print_numbers_not_numpy_reprs():
    with pytest.raises(ParameterError) as err:
        check_range("Gait", "period", np.float64(0.2), 0.5, 2.0, "s")
    assert str(err.value) == "Gait: period=0.2 s is outside [0.5, 2] s"
    assert [number(v) for v in (np.float64(1e300), np.int64(3), 0.1, True, "x")] == \
        ["1e+300", "3", "0.1", "True", "'x'"]


def test_a_second_publisher_is_reported_with_who_and_what_to_do():
    assert duplicate_publishers("/clock", ["/plant"], 0) is None
    text = duplicate_publishers("/odom", ["/plant", "/replayer"], 5)
    assert "/odom has 2 publishers (/plant, /replayer) on ROS domain 5" in text
    assert "swimmer launch --isolated" in text
