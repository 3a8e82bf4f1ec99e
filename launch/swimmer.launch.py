"""ros2 launch swimmer_ros swimmer.launch.py [real_time_factor:=5.0] [gait_table:=/path.yaml]

The swimmer's four nodes, each in its own process, on simulated time from the
plant's /clock. (Without the ros2 CLI: ``swimmer launch``, the same graph.)
"""
import os

from ament_index_python.packages import get_package_share_directory
from launch.actions import DeclareLaunchArgument
from launch.substitutions import LaunchConfiguration
from launch_ros.actions import Node
from launch_ros.parameter_descriptions import ParameterValue

from launch import LaunchDescription


def generate_launch_description():
    config = os.path.join(get_package_share_directory("swimmer_ros"), "config")
    rtf = LaunchConfiguration("real_time_factor")
    table = LaunchConfiguration("gait_table")
    nodes_file = os.path.join(config, "nodes.yaml")
    common = {"use_sim_time": True}
    nodes = []
    for name in ("plant", "gait_generator", "speed_controller", "navigator"):
        params = [nodes_file, table, common]
        if name == "plant":
            params.append({"real_time_factor": ParameterValue(rtf, value_type=float)})
        nodes.append(Node(package="swimmer_ros", executable=name, name=name, output="screen",
                          parameters=params))
    return LaunchDescription([
        DeclareLaunchArgument("real_time_factor", default_value="1.0",
                              description="simulated seconds per wall second"),
        DeclareLaunchArgument("gait_table", default_value=os.path.join(config, "gait_table.yaml"),
                              description="gait table parameter file (the optimiser's output)"),
        *nodes,
    ])
