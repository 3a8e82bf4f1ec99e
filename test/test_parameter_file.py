"""The nodes' parameters as ROS sees them: config/nodes.yaml is what the declarations
generate, the descriptors carry the core's ranges, and a node's one declared narrowing is
enforced by real rclpy while the core's own reasons still refuse the rest."""
from __future__ import annotations

import math
from pathlib import Path

import pytest
import yaml

rclpy = pytest.importorskip("rclpy")

from rclpy.node import Node  # noqa: E402
from rclpy.parameter import Parameter  # noqa: E402

from swimmer_ros.control.pid import PidGains  # noqa: E402
from swimmer_ros.errors import ParameterError  # noqa: E402
from swimmer_ros.nodes import parameter_file  # noqa: E402
from swimmer_ros.nodes.parameters import (  # noqa: E402
    ParameterBinding,
    build_dataclass,
    dataclass_specs,
)
from swimmer_ros.nodes.plant import PlantSettings  # noqa: E402
from swimmer_ros.params_spec import static_bounds  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


def test_the_committed_config_nodes_yaml_is_the_generated_one():
    committed = (ROOT / "config" / "nodes.yaml").read_text()
    assert committed == parameter_file.render(), (
        "config/nodes.yaml is stale: run python -m swimmer_ros.nodes.parameter_file")


def test_the_generated_file_reads_back_as_every_node_s_defaults_with_their_types():
    data = yaml.safe_load(parameter_file.render())
    assert data["/**"]["ros__parameters"] == {"use_sim_time": True}
    for node, specs in parameter_file.NODES.items():
        section = data[node]["ros__parameters"]
        declared = {s.name: s.default for s in specs() if not s.name.startswith("gait_table.")}
        assert section == declared
        assert {k: type(v) for k, v in section.items()} == {k: type(v) for k, v in declared.items()}


def test_check_mode_reports_a_stale_file_and_passes_a_fresh_one(tmp_path, capsys):
    target = tmp_path / "nodes.yaml"
    target.write_text(parameter_file.render().replace("real_time_factor: 1.0", "real_time_factor: 2.0"))
    assert parameter_file.main(["--check", "--output", str(target)]) == 1
    assert "out of date" in capsys.readouterr().err
    assert parameter_file.main(["--output", str(target)]) == 0
    assert parameter_file.main(["--check", "--output", str(target)]) == 0


def test_descriptors_carry_the_core_ranges_and_a_moving_bound_s_widest_value():
    specs = {s.name: s for s in dataclass_specs(PlantSettings)}
    marker = specs["marker_rate"].descriptor()
    assert marker.floating_point_range[0].to_value == static_bounds(PlantSettings, "publish_rate")[1]
    assert marker.additional_constraints == "[0, publish_rate]"
    heading = specs["initial_heading"].descriptor().floating_point_range[0]
    assert (heading.from_value, heading.to_value) == (-math.pi, math.pi)
    kp = {s.name: s for s in dataclass_specs(PidGains, "pid.")}["pid.kp"].descriptor()
    assert kp.floating_point_range[0].to_value >= 1e300   # the core has no upper bound


def test_a_narrowing_must_lie_within_the_core_range():
    with pytest.raises(ParameterError, match=r"pid.kp: the node's range \[-1, 1\] is not within"):
        dataclass_specs(PidGains, "pid.", narrow={"kp": (-1.0, 1.0)})
    with pytest.raises(ParameterError, match=r"PidGains has no parameter field\(s\) \['gain'\]"):
        dataclass_specs(PidGains, "pid.", narrow={"gain": (0.0, 1.0)})


class _PidNode(Node):
    def __init__(self, **kwargs):
        super().__init__("narrowing_test", **kwargs)
        specs = dataclass_specs(PidGains, "pid.", exclude=("integral_limit",),
                                narrow={"output_min": (0.0, 1.0), "output_max": (0.0, 1.0)})
        self.binding = ParameterBinding(self, specs,
                                        lambda v: build_dataclass(PidGains, v, "pid."))


def test_a_narrowed_range_is_refused_by_rclpy_and_the_core_refuses_the_rest():
    ctx = rclpy.Context()
    rclpy.init(context=ctx)
    node = _PidNode(context=ctx)
    try:
        assert not node.has_parameter("pid.integral_limit")
        narrowed = node.set_parameters([Parameter("pid.output_min", value=-0.5)])[0]
        assert not narrowed.successful and "out of range" in narrowed.reason
        crossed = node.set_parameters_atomically([Parameter("pid.output_min", value=0.8),
                                                  Parameter("pid.output_max", value=0.5)])
        assert not crossed.successful and "output_max=0.5 is outside (0.8, inf)" in crossed.reason
        assert node.binding.config == PidGains()   # both refusals left the config alone
        assert node.set_parameters([Parameter("pid.kp", value=5000.0)])[0].successful
        assert node.binding.config == PidGains(kp=5000.0)
    finally:
        node.destroy_node()
        rclpy.try_shutdown(context=ctx)


def test_a_start_up_value_outside_the_narrowed_range_stops_the_node_with_one_line():
    ctx = rclpy.Context()
    rclpy.init(context=ctx, args=["x", "--ros-args", "-p", "pid.output_min:=-0.5"])
    try:
        with pytest.raises(ParameterError) as err:
            _PidNode(context=ctx)
        message = str(err.value)
        assert message.startswith("narrowing_test: parameters refused:") and "\n" not in message
        assert "pid.output_min" in message and "-0.5" in message and "Max: 1.0" in message
    finally:
        rclpy.try_shutdown(context=ctx)
