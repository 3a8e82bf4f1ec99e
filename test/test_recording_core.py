"""Pure parts of the recording core: schema text, QoS, CDR peeks, metadata.yaml."""
import json

import pytest
import yaml

from swimmer_ros.errors import SwimmerError
from swimmer_ros.recording import (
    DefinitionNotFoundError,
    MessageDefinitions,
    QosProfile,
    RecordingError,
    RecordingOptionError,
)
from swimmer_ros.recording.metadata import (
    FileStats,
    TopicInfo,
    bag_metadata,
    read_metadata,
    write_metadata,
)
from swimmer_ros.recording.qos import (
    dump_profiles,
    parse_profiles,
    playback_profile,
    request_profile,
)
from swimmer_ros.recording.schema import (
    SEPARATOR,
    ament_share_dirs,
    normalise_type_name,
)

SHARE = ament_share_dirs()


def _msg(package: str, name: str) -> str:
    for share in SHARE:
        path = share / package / "msg" / f"{name}.msg"
        if path.is_file():
            return path.read_text()
    raise AssertionError(f"{package}/{name} not installed")


def test_joint_state_schema_has_rosbag2_layout():
    text = MessageDefinitions().definition("sensor_msgs/msg/JointState")
    expected = (_msg("sensor_msgs", "JointState")
                + f"\n{SEPARATOR}\nMSG: std_msgs/Header\n" + _msg("std_msgs", "Header")
                + f"\n{SEPARATOR}\nMSG: builtin_interfaces/Time\n"
                + _msg("builtin_interfaces", "Time"))
    assert text == expected
    assert len(SEPARATOR) == 80


def test_odometry_schema_lists_each_dependency_once_depth_first():
    text = MessageDefinitions().definition("nav_msgs/Odometry")
    names = [line[5:] for line in text.splitlines() if line.startswith("MSG: ")]
    assert names == ["geometry_msgs/PoseWithCovariance", "geometry_msgs/Pose",
                     "geometry_msgs/Point", "geometry_msgs/Quaternion",
                     "geometry_msgs/TwistWithCovariance", "geometry_msgs/Twist",
                     "geometry_msgs/Vector3", "std_msgs/Header", "builtin_interfaces/Time"]
    assert text.count(f"{SEPARATOR}\nMSG: ") == len(names)


def test_schema_from_explicit_search_path(tmp_path):
    pkg = tmp_path / "eel_msgs" / "msg"
    pkg.mkdir(parents=True)
    gait = ("# gait\nfloat64 amplitude  # [rad]\nPhase[] phases\nuint8 MODE_A=1\n"
            "string<=8 label\nbuiltin_interfaces/Time[2] window\n")
    (pkg / "Gait.msg").write_text(gait)
    (pkg / "Phase.msg").write_text("float64 value\n")
    share = SHARE[0]
    defs = MessageDefinitions([tmp_path, share])
    assert defs.definition("eel_msgs/msg/Gait") == (
        gait + f"\n{SEPARATOR}\nMSG: builtin_interfaces/Time\n" + _msg("builtin_interfaces", "Time")
        + f"\n{SEPARATOR}\nMSG: eel_msgs/Phase\nfloat64 value\n")
    # A type without a type description file still gets its hash, from the definitions.
    assert defs.type_hash("eel_msgs/msg/Gait").startswith("RIHS01_")
    (pkg / "Broken.msg").write_text("float64[ x\n")
    with pytest.raises(RecordingError, match="eel_msgs/msg/Broken cannot be parsed"):
        defs.definition("eel_msgs/msg/Broken")


def test_missing_definition_names_type_and_places(tmp_path):
    defs = MessageDefinitions([tmp_path])
    with pytest.raises(DefinitionNotFoundError) as info:
        defs.definition("sensor_msgs/msg/JointState")
    assert "sensor_msgs/msg/JointState" in str(info.value)
    assert str(tmp_path) in str(info.value)
    assert isinstance(info.value, SwimmerError)


def test_bad_type_name_is_refused():
    with pytest.raises(RecordingError, match="pkg/msg/Type"):
        normalise_type_name("JointState")
    assert normalise_type_name("sensor_msgs/JointState") == "sensor_msgs/msg/JointState"


@pytest.mark.parametrize("type_name", [
    "sensor_msgs/msg/JointState", "nav_msgs/msg/Odometry", "nav_msgs/msg/Path",
    "std_msgs/msg/Float64MultiArray", "std_msgs/msg/String", "rosgraph_msgs/msg/Clock",
    "diagnostic_msgs/msg/DiagnosticArray", "visualization_msgs/msg/MarkerArray"])
def test_type_hash_equals_rosidls(type_name):
    """The hash computed from the definitions is the one rosidl wrote at build time."""
    package, _, name = type_name.split("/")
    path = next((share / package / "msg" / f"{name}.json" for share in SHARE
                 if (share / package / "msg" / f"{name}.json").is_file()), None)
    if path is None:
        pytest.skip(f"{type_name} is not installed")
    hashes = json.loads(path.read_text())["type_hashes"]
    expected = next(h["hash_string"] for h in hashes if h["type_name"] == type_name)
    assert MessageDefinitions().type_hash(type_name) == expected


def test_qos_round_trip_through_channel_yaml():
    profiles = [QosProfile(reliability="best_effort", depth=5, deadline_ns=2**63 - 1),
                QosProfile(durability="transient_local", lifespan_ns=1_500_000_000)]
    text = dump_profiles(profiles)
    loaded = yaml.safe_load(text)
    assert loaded[0]["reliability"] == "best_effort"
    assert loaded[0]["deadline"] == {"sec": 9223372036, "nsec": 854775807}
    assert loaded[1]["lifespan"] == {"sec": 1, "nsec": 500_000_000}
    assert parse_profiles(text, where="t") == profiles


def test_qos_version_8_integers_parse():
    v8 = ("- history: 1\n  depth: 7\n  reliability: 2\n  durability: 1\n"
          "  deadline: {sec: 0, nsec: 0}\n  lifespan: {sec: 0, nsec: 0}\n  liveliness: 1\n"
          "  liveliness_lease_duration: {sec: 0, nsec: 0}\n"
          "  avoid_ros_namespace_conventions: false\n")
    [p] = parse_profiles(v8, where="t")
    assert (p.history, p.depth, p.reliability, p.durability, p.liveliness) == (
        "keep_last", 7, "best_effort", "transient_local", "automatic")


def test_bad_qos_is_refused_naming_where():
    with pytest.raises(RecordingError, match="topic /x"):
        parse_profiles("- history: keep_last\n", where="topic /x")
    with pytest.raises(RecordingOptionError, match="reliability='sometimes'"):
        QosProfile(reliability="sometimes")
    assert parse_profiles("", where="t") == []


def test_request_and_playback_profiles_follow_rosbag2():
    reliable = QosProfile()
    best = QosProfile(reliability="best_effort")
    latched = QosProfile(durability="transient_local")
    assert request_profile([reliable, reliable], 100).reliability == "reliable"
    assert request_profile([reliable, best], 100).reliability == "best_effort"
    assert request_profile([latched], 100).durability == "transient_local"
    assert request_profile([latched, reliable], 100).durability == "volatile"
    assert request_profile([reliable], 100).depth == 100
    assert playback_profile([best, best]) == QosProfile(reliability="best_effort")
    assert playback_profile([QosProfile(depth=1, history="keep_all")]) == QosProfile()
    assert playback_profile([best, latched]) == QosProfile()
    assert playback_profile([]) == QosProfile()


def test_metadata_yaml_round_trip(tmp_path):
    topics = [TopicInfo("/a", "std_msgs/msg/String", (QosProfile(depth=3),), "RIHS01_x"),
              TopicInfo("/b", "sensor_msgs/msg/JointState")]
    files = [FileStats("bag_0.mcap", 100, 200, 3), FileStats("bag_1.mcap", 250, 400, 2)]
    write_metadata(tmp_path, bag_metadata(topics, {"/a": 4, "/b": 1}, files,
                                          ros_distro="kilted"))
    raw = yaml.safe_load((tmp_path / "metadata.yaml").read_text())["rosbag2_bagfile_information"]
    assert raw["version"] == 9 and raw["storage_identifier"] == "mcap"
    assert raw["duration"] == {"nanoseconds": 300}
    assert raw["starting_time"] == {"nanoseconds_since_epoch": 100}
    assert [f["message_count"] for f in raw["files"]] == [3, 2]
    meta = read_metadata(tmp_path / "metadata.yaml")
    assert meta.relative_file_paths == ("bag_0.mcap", "bag_1.mcap")
    assert meta.topics == tuple(topics)
    assert dict(meta.message_counts) == {"/a": 4, "/b": 1}
    assert (meta.start_ns, meta.duration_ns, meta.ros_distro) == (100, 300, "kilted")


@pytest.mark.parametrize("text,field", [
    ("not: [valid", "cannot read"),
    ("other: 1\n", "rosbag2_bagfile_information"),
    ("rosbag2_bagfile_information: {storage_identifier: sqlite3}\n", "sqlite3"),
    ("rosbag2_bagfile_information: {storage_identifier: mcap}\n", "relative_file_paths"),
])
def test_bad_metadata_yaml_names_file_and_field(tmp_path, text, field):
    path = tmp_path / "metadata.yaml"
    path.write_text(text)
    with pytest.raises(RecordingError) as info:
        read_metadata(path)
    assert str(path) in str(info.value) and field in str(info.value)
