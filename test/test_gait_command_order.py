"""The gait generator node takes the speed command as one labeled message: any arrival order
and any duplication of the speed controller's and the navigator's messages gives the same
command (DDS orders nothing across topics; the old three-topic protocol relied on the
frequency arriving before the set point)."""
from __future__ import annotations

import itertools

import pytest

rclpy = pytest.importorskip("rclpy")

from rclpy.parameter import Parameter  # noqa: E402
from std_msgs.msg import Float64  # noqa: E402

from swimmer_ros.gaits.table import GaitTable  # noqa: E402
from swimmer_ros.nodes import conversions as conv  # noqa: E402
from swimmer_ros.nodes.gait_generator import GaitGeneratorNode  # noqa: E402
from swimmer_ros.resources import config_path  # noqa: E402


@pytest.fixture()
def node():
    context = rclpy.Context()
    rclpy.init(context=context)
    table = GaitTable.read_yaml(config_path("gait_table.yaml"))
    overrides = [Parameter(k, value=v) for k, v in table.to_parameters().items()]
    n = GaitGeneratorNode(context=context, parameter_overrides=overrides)
    yield n
    n.destroy_node()
    rclpy.try_shutdown(context=context)


def test_shuffled_and_duplicated_commands_give_the_same_applied_command(node):
    command = conv.to_labelled({"set_point": 0.4, "frequency": 0.9, "brake": 0.0})
    deliveries = [("speed", command), ("speed", command), ("offset", Float64(data=0.1)),
                  ("offset", Float64(data=0.1))]
    applied = set()
    for order in itertools.permutations(deliveries):
        for topic, msg in order:
            (node._on_speed_command if topic == "speed" else node._on_offset)(msg)
        node.publish_trajectory()
        applied.add(node._generator.command_value)
    assert len(applied) == 1
    (value,) = applied
    assert (value.set_point, value.frequency, value.offset, value.brake) == (0.4, 0.9, 0.1, 0.0)


def test_a_partial_command_changes_only_its_fields_and_a_bad_one_changes_nothing(node):
    node._on_speed_command(conv.to_labelled({"set_point": 0.4, "frequency": 0.9, "brake": 0.0}))
    node._on_speed_command(conv.to_labelled({"frequency": 0.7}))
    assert node._generator.command_value.frequency == 0.7
    assert node._generator.command_value.set_point == 0.4
    node._on_speed_command(conv.to_labelled({"frequency": 0.5, "speed": 3.0}))   # unknown field
    bad = conv.to_labelled({"set_point": 0.1})
    bad.layout.dim[0].label = "set_point,frequency"   # labels that do not match the data
    node._on_speed_command(bad)
    assert (node._generator.command_value.frequency, node._generator.command_value.set_point) == (
        0.7, 0.4)
