"""ros2 launch swimmer_ros swimmer.launch.py [real_time_factor:=5.0] [gait_table:=/path.yaml]
[robot:=/path/robot.yaml] [network:=true]

The swimmer's four nodes, each in its own process, on simulated time from the
plant's /clock. (Without the ros2 CLI: ``swimmer launch``, the same graph.)

The parameter files and the environment are those of ``swimmer launch``
(swimmer_ros.nodes.launching): the launch arguments go into an overrides file
keyed by node, passed last, so they beat config/nodes.yaml (a dict in
``parameters=`` would be written under ``/**`` by launch_ros and lose to the
file's node-specific entries). Discovery stays on this machine unless
``network:=true``.
"""
import tempfile
from pathlib import Path

from launch.actions import DeclareLaunchArgument, OpaqueFunction
from launch.substitutions import LaunchConfiguration
from launch_ros.actions import Node

from launch import LaunchDescription
from swimmer_ros.nodes.isolation import graph_environment
from swimmer_ros.nodes.launching import NODE_NAMES, GraphOptions, parameter_files
from swimmer_ros.resources import config_path


def _nodes(context):
    value = LaunchConfiguration("real_time_factor").perform(context)
    try:
        rtf = float(value)
    except ValueError:
        raise ValueError(f"real_time_factor:={value!r} is not a number") from None
    options = GraphOptions(real_time_factor=rtf,
                           gait_table=LaunchConfiguration("gait_table").perform(context),
                           robot=LaunchConfiguration("robot").perform(context))
    files = [str(f) for f in parameter_files(options, Path(tempfile.mkdtemp(prefix="swimmer_")))]
    network = LaunchConfiguration("network").perform(context).lower() in ("true", "1")
    env = graph_environment(network=network)
    return [Node(package="swimmer_ros", executable=name, name=name, output="screen",
                 parameters=files, additional_env=env) for name in NODE_NAMES]


def generate_launch_description():
    return LaunchDescription([
        DeclareLaunchArgument("real_time_factor", default_value="1.0",
                              description="simulated seconds per wall second"),
        DeclareLaunchArgument("gait_table", default_value=str(config_path("gait_table.yaml")),
                              description="gait table parameter file (the optimizer's output)"),
        DeclareLaunchArgument("robot", default_value=str(config_path("robots/thesis.yaml")),
                              description="robot description file (docs/own_robot.md)"),
        DeclareLaunchArgument("network", default_value="false",
                              description="let hosts on the network discover the nodes"),
        OpaqueFunction(function=_nodes),
    ])
