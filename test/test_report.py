"""``swimmer report``: a recording made from an in-process run gives back that run's metrics."""
import json
import math

import pytest
from diagnostic_msgs.msg import DiagnosticStatus, KeyValue
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Odometry, Path
from rclpy.serialization import serialize_message
from std_msgs.msg import Float64, Float64MultiArray

from swimmer_ros.cli.main import main
from swimmer_ros.control.closed_loop import ClosedLoop
from swimmer_ros.control.mission_file import load_mission
from swimmer_ros.gaits.table import GaitTable
from swimmer_ros.recording.bag import BagWriter
from swimmer_ros.resources import config_path
from swimmer_ros.scenarios.bag_report import report
from swimmer_ros.scenarios.runner import mission, speed_schedule


def _stamp(msg, t):
    msg.header.stamp.sec = int(t)
    msg.header.stamp.nanosec = int(round((t - int(t)) * 1e9))


def _write_bag(directory, record, plan):
    """The run as the ROS graph would publish it (see swimmer_ros/nodes/conversions.py)."""
    with BagWriter(directory) as bag:
        types = {"odom": "nav_msgs/msg/Odometry", "speed_goal": "std_msgs/msg/Float64",
                 "gait/set_point": "std_msgs/msg/Float64", "gait/frequency": "std_msgs/msg/Float64",
                 "gait/offset": "std_msgs/msg/Float64", "power": "std_msgs/msg/Float64MultiArray",
                 "navigator/progress": "diagnostic_msgs/msg/DiagnosticStatus",
                 "mission": "nav_msgs/msg/Path"}
        for name, type_name in types.items():
            bag.add_topic("/" + name, type_name)
        path = Path()
        for (x, y), v in zip(plan.waypoints if plan else (), plan.speeds if plan else ()):
            pose = PoseStamped()
            pose.pose.position.x, pose.pose.position.y, pose.pose.position.z = float(x), float(y), float(v)
            path.poses.append(pose)
        if plan:
            bag.write("/mission", serialize_message(path), 1)
        for k, t in enumerate(record["t"]):
            ns = int(round(t * 1e9)) + 2
            odom = Odometry()
            _stamp(odom, t)
            odom.pose.pose.position.x, odom.pose.pose.position.y = record["x"][k], record["y"][k]
            yaw = record["head_angle"][k]
            odom.pose.pose.orientation.z, odom.pose.pose.orientation.w = math.sin(yaw / 2), math.cos(yaw / 2)
            c, s = math.cos(yaw), math.sin(yaw)
            odom.twist.twist.linear.x = c * record["vx"][k] + s * record["vy"][k]
            odom.twist.twist.linear.y = -s * record["vx"][k] + c * record["vy"][k]
            bag.write("/odom", serialize_message(odom), ns)
            for topic, key in (("speed_goal", "desired_speed"), ("gait/set_point", "set_point"),
                               ("gait/frequency", "frequency"), ("gait/offset", "offset")):
                bag.write("/" + topic, serialize_message(Float64(data=float(record[key][k]))), ns)
            bag.write("/power", serialize_message(Float64MultiArray(
                data=[record["power_net"][k], record["power_abs"][k], 0.0])), ns)
            status = DiagnosticStatus(values=[
                KeyValue(key="cross_track_error", value=repr(float(record["cross_track"][k]))),
                KeyValue(key="waypoint_index", value=str(int(record["waypoint"][k]))),
                KeyValue(key="complete", value=str(bool(record["complete"][k])).lower())])
            bag.write("/navigator/progress", serialize_message(status), ns)


def test_report_reproduces_in_process_mission_metrics(tmp_path, capsys):
    plan = load_mission(config_path("mission_fig513.yaml"))
    loop = ClosedLoop(GaitTable.read_yaml(config_path("gait_table.yaml")))
    record, expected = mission(loop, plan, 150.0)
    bag = tmp_path / "run"
    _write_bag(bag, record, plan)
    assert main(["report", str(bag), "--out", str(tmp_path / "report")]) == 0
    metrics = json.loads((tmp_path / "report" / "metrics.json").read_text())
    assert metrics["kind"] == "mission" and metrics["completed"]
    assert metrics["time_to_complete"] == pytest.approx(expected["time_to_complete"], abs=0.06)
    for key in ("cross_track_max", "path_length", "energy_per_metre"):
        assert metrics[key] == pytest.approx(expected[key], rel=1e-6), key
    # The recorded speed is re-averaged from odometry: the same filter, the same answer.
    assert metrics["speed_rms_error"] == pytest.approx(expected["speed_rms_error"], rel=1e-3)
    for png in ("path.png", "signals.png"):
        assert (tmp_path / "report" / png).stat().st_size > 10_000


def test_report_refuses_a_recording_without_odometry(tmp_path, capsys):
    bag = tmp_path / "empty"
    with BagWriter(bag) as writer:
        writer.add_topic("/chatter", "std_msgs/msg/Float64")
        writer.write("/chatter", serialize_message(Float64(data=1.0)), 5)
    assert main(["report", str(bag)]) == 2
    err = capsys.readouterr().err
    assert "no nav_msgs/msg/Odometry topic" in err and "Traceback" not in err


def test_report_refuses_a_missing_file(capsys):
    assert main(["report", "/no/such/bag.mcap"]) == 2
    assert "no such file" in capsys.readouterr().err


def test_report_gives_the_step_metrics_of_a_recorded_speed_change(tmp_path):
    """A recorded 0.3 -> 0.6 m/s run: the last change's step record, as in process."""
    loop = ClosedLoop(GaitTable.read_yaml(config_path("gait_table.yaml")))
    record, records = speed_schedule(loop, (0.3, 0.6), 10.0)
    _write_bag(tmp_path / "run", record, None)
    metrics = report(tmp_path / "run", tmp_path / "report")
    assert metrics["kind"] == "speed" and metrics["start_speed"] == 0.3
    for key in ("step_time", "time_to_90_percent", "speed_ripple_percent", "set_point_ripple",
                "undershoot_percent", "overshoot_percent", "steady_energy_per_metre"):
        assert metrics[key] == pytest.approx(records[-1][key], rel=1e-3, abs=1e-9), key
