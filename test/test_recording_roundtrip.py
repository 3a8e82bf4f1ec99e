"""Write -> read round trips of the recording core, checked by three independent readers.

Payloads are serialized by ``rosbags`` (exact CDR) and decoded back by our reader
plus rclpy, by ``mcap``'s own reader, and by ``rosbags``' rosbag2 reader.
"""
import argparse
import hashlib
import io
import threading

import numpy as np
import pytest
import yaml
from mcap.reader import make_reader
from mcap.records import Chunk, Message
from mcap.stream_reader import StreamReader, breakup_chunk
from rclpy.serialization import deserialize_message
from rosbags.rosbag2 import Reader as RosbagsReader
from rosbags.typesys import Stores, get_typestore
from sensor_msgs.msg import JointState as RclpyJointState

from swimmer_ros.cli import info_cmd
from swimmer_ros.recording import (
    BagWriter,
    McapWriter,
    PlaybackOptions,
    Player,
    QosProfile,
    RecordingError,
    RecordingOptionError,
    RecordingReader,
)
from swimmer_ros.recording.schema import MessageDefinitions

TS = get_typestore(Stores.ROS2_KILTED)
T = TS.types
JS, ODOM = "sensor_msgs/msg/JointState", "nav_msgs/msg/Odometry"
T0 = 1_700_000_000_000_000_000  # [ns]


def _header(i):
    return T["std_msgs/msg/Header"](stamp=T["builtin_interfaces/msg/Time"](sec=i, nanosec=7),
                                    frame_id=f"f{i}")


def joint_state(i):
    return T[JS](header=_header(i), name=[f"j{k}" for k in range(3)],
                 position=np.array([0.1 * i, -0.2 * i, 0.3]), velocity=np.array([1.0, 2.0, i]),
                 effort=np.array([], dtype=np.float64))


def odometry(i):
    g = "geometry_msgs/msg/"
    pose = T[g + "Pose"](position=T[g + "Point"](x=float(i), y=2.0, z=0.0),
                         orientation=T[g + "Quaternion"](x=0.0, y=0.0, z=0.0, w=1.0))
    twist = T[g + "Twist"](linear=T[g + "Vector3"](x=0.5, y=0.0, z=0.0),
                           angular=T[g + "Vector3"](x=0.0, y=0.0, z=-float(i)))
    cov = np.arange(36, dtype=np.float64) * i
    return T[ODOM](header=_header(i), child_frame_id="base",
                   pose=T[g + "PoseWithCovariance"](pose=pose, covariance=cov),
                   twist=T[g + "TwistWithCovariance"](twist=twist, covariance=cov))


def canonical(msg):
    """Comparable fields of a JointState or Odometry from rosbags or rclpy."""
    stamp = (msg.header.stamp.sec, msg.header.stamp.nanosec, msg.header.frame_id)
    if hasattr(msg, "position"):
        return stamp + (list(msg.name), list(msg.position), list(msg.velocity),
                        list(msg.effort))
    return stamp + (msg.child_frame_id, msg.pose.pose.position.x,
                    msg.twist.twist.angular.z, list(msg.pose.covariance))


def sample(n=60):
    """``(topic, type, message, log_time_ns, publish_time_ns)`` interleaved on two topics."""
    out = []
    for i in range(n):
        out.append(("/joint_states", JS, joint_state(i), T0 + i * 10_000_000, T0 + i))
        if i % 3 == 0:
            out.append(("/odom", ODOM, odometry(i), T0 + i * 10_000_000 + 5_000_000, T0 + i))
    return out


def write_sample(writer, messages):
    writer.add_topic("/joint_states", JS, offered_qos=[QosProfile(depth=5)])
    writer.add_topic("/odom", ODOM, offered_qos=[QosProfile(reliability="best_effort"),
                                                 QosProfile(reliability="best_effort")])
    for k, (topic, typ, msg, log_t, pub_t) in enumerate(messages):
        writer.write(topic, TS.serialize_cdr(msg, typ), log_t, pub_t, sequence=k)


def stored_log_times(data: bytes) -> list[list[int]]:
    """Log times in the order the file stores them: one list per chunk, and one per run of
    unchunked messages."""
    groups: list[list[int]] = []
    loose = False  # the last record was an unchunked message
    for record in StreamReader(io.BytesIO(data), emit_chunks=True).records:
        if isinstance(record, Chunk):
            groups.append([m.log_time for m in breakup_chunk(record)
                           if isinstance(m, Message)])
        elif isinstance(record, Message):
            if not loose:
                groups.append([])
            groups[-1].append(record.log_time)
        loose = isinstance(record, Message)
    return groups


MODES = [(c, s) for c in ("zstd", "lz4", "none") for s in (1 << 20, 600, None)]


@pytest.mark.parametrize("compression,chunk_size", MODES)
def test_stream_round_trip_every_mode(compression, chunk_size):
    messages = sample()
    buf = io.BytesIO()
    with McapWriter(buf, compression=compression, chunk_size=chunk_size) as writer:
        write_sample(writer, messages)
    with RecordingReader(io.BytesIO(buf.getvalue())) as reader:
        assert reader.message_counts == {"/joint_states": 60, "/odom": 20}
        assert (reader.start_ns, reader.end_ns) == (T0, T0 + 590_000_000)
        assert reader.topics["/odom"].offered_qos == (QosProfile(reliability="best_effort"),) * 2
        assert reader.topics["/joint_states"].type_hash.startswith("RIHS01_")
        got = list(reader.messages())
    assert [(m.topic, m.log_time_ns, m.publish_time_ns, m.sequence) for m in got] == [
        (t, lt, pt, k) for k, (t, _, _, lt, pt) in enumerate(messages)]
    for (_, typ, msg, _, _), rec in zip(messages, got):
        assert rec.type == typ
        assert canonical(TS.deserialize_cdr(rec.data, typ)) == canonical(msg)
    first = deserialize_message(got[0].data, RclpyJointState)
    assert canonical(first) == canonical(messages[0][2])


@pytest.mark.parametrize("chunk_size", [1 << 20, 600, None])
def test_each_chunk_is_stored_in_log_time_order(chunk_size):
    """Messages handed over out of order (a recorder drains one topic's queue, then the
    next) are stored in log-time order within each chunk; equal times keep their order."""
    rng = np.random.default_rng(3)
    messages = sample()
    order = np.argsort(np.arange(len(messages)) + rng.uniform(0, 12, len(messages)))
    shuffled = [messages[k] for k in order]
    shuffled[5:5] = [shuffled[4]]  # a duplicate of the same log time
    buf = io.BytesIO()
    with McapWriter(buf, chunk_size=chunk_size) as writer:
        write_sample(writer, shuffled)
    groups = stored_log_times(buf.getvalue())
    assert sum(map(len, groups)) == len(shuffled)
    assert len(groups) > 10 if chunk_size == 600 else len(groups) == 1
    for log_times in groups:
        assert log_times == sorted(log_times)
    with RecordingReader(io.BytesIO(buf.getvalue())) as reader:
        stored = [(m.log_time_ns, m.sequence) for m in reader.messages()]
    assert stored == sorted((m[3], k) for k, m in enumerate(shuffled))  # ties: arrival order


@pytest.mark.parametrize("compression,chunk_size", [("zstd", 1 << 20), ("lz4", 600),
                                                    ("none", None)])
def test_mcap_reader_sees_rosbag2_layout(compression, chunk_size):
    buf = io.BytesIO()
    with McapWriter(buf, compression=compression, chunk_size=chunk_size) as writer:
        write_sample(writer, sample())
    buf.seek(0)
    reader = make_reader(buf, validate_crcs=True)
    assert reader.get_header().profile == "ros2"
    summary = reader.get_summary()
    schemas = {s.name: s for s in summary.schemas.values()}
    assert set(schemas) == {JS, ODOM}
    assert all(s.encoding == "ros2msg" for s in schemas.values())
    assert schemas[JS].data.decode() == MessageDefinitions().definition(JS)
    channels = {c.topic: c for c in summary.channels.values()}
    assert all(c.message_encoding == "cdr" for c in channels.values())
    qos = yaml.safe_load(channels["/odom"].metadata["offered_qos_profiles"])
    assert [q["reliability"] for q in qos] == ["best_effort", "best_effort"]
    assert channels["/joint_states"].metadata["topic_type_hash"].startswith("RIHS01_")
    assert summary.statistics.message_count == 80
    if chunk_size == 600:
        assert summary.statistics.chunk_count > 10
    decoded = [(c.topic, TS.deserialize_cdr(m.data, s.name))
               for s, c, m in reader.iter_messages(log_time_order=True)]
    expected = [(t, msg) for t, _, msg, _, _ in sample()]
    assert [(t, canonical(m)) for t, m in decoded] == [(t, canonical(m)) for t, m in expected]
    [record] = [r for r in reader.iter_metadata() if r.name == "rosbag2"]
    assert yaml.safe_load(record.metadata["serialized_metadata"])["message_count"] == 80


def _rosbags_decoded(path):
    with RosbagsReader(path) as reader:
        store = get_typestore(Stores.EMPTY)
        from rosbags.typesys import get_types_from_msg
        for conn in reader.connections:
            store.register(get_types_from_msg(conn.msgdef.data, conn.msgtype))
        qos = {c.topic: [q.reliability.name for q in c.ext.offered_qos_profiles]
               for c in reader.connections}
        return [(c.topic, t, canonical(store.deserialize_cdr(raw, c.msgtype)))
                for c, t, raw in reader.messages()], qos, reader.message_count


@pytest.mark.parametrize("compression", ["zstd", "lz4", "none"])
def test_rosbags_reads_file_and_bag_directory(tmp_path, compression):
    messages = sample()
    expected = [(t, lt, canonical(m)) for t, _, m, lt, _ in messages]
    with McapWriter(tmp_path / "run.mcap", compression=compression, chunk_size=800) as writer:
        write_sample(writer, messages)
    decoded, qos, count = _rosbags_decoded(tmp_path / "run.mcap")
    assert decoded == expected and count == 80
    assert qos["/odom"] == ["BEST_EFFORT", "BEST_EFFORT"]
    with BagWriter(tmp_path / "bag", compression=compression, max_file_size=4096) as bag:
        write_sample(bag, messages)
    assert len(bag.files) > 2
    decoded, _, count = _rosbags_decoded(tmp_path / "bag")
    assert decoded == expected and count == 80


def test_bag_splits_by_duration_and_reads_back(tmp_path):
    messages = sample()
    with BagWriter(tmp_path / "bag", max_file_duration_ns=200_000_000) as bag:
        write_sample(bag, messages)
    names = sorted(p.name for p in (tmp_path / "bag").iterdir())
    assert names == ["bag_0.mcap", "bag_1.mcap", "bag_2.mcap", "metadata.yaml"]
    meta = yaml.safe_load((tmp_path / "bag" / "metadata.yaml").read_text())
    info = meta["rosbag2_bagfile_information"]
    assert [f["message_count"] for f in info["files"]] == [27, 27, 26]
    assert all(f["duration"]["nanoseconds"] < 200_000_000 for f in info["files"])
    assert info["message_count"] == 80
    assert {t["topic_metadata"]["name"]: t["message_count"]
            for t in info["topics_with_message_count"]} == {"/joint_states": 60, "/odom": 20}
    with RecordingReader(tmp_path / "bag") as reader:
        assert len(reader.files) == 3 and reader.message_count == 80
        assert [m.log_time_ns for m in reader.messages()] == [m[3] for m in messages]
        assert len(list(reader.messages(["/odom"], start_ns=T0 + 300_000_000))) == 10


def test_writer_refuses_bad_options_and_misuse(tmp_path):
    with pytest.raises(RecordingOptionError, match="compression='gzip'"):
        McapWriter(io.BytesIO(), compression="gzip")
    with pytest.raises(RecordingOptionError, match="max_file_size=10 B"):
        BagWriter(tmp_path / "b", max_file_size=10)
    (tmp_path / "taken").mkdir()
    with pytest.raises(RecordingError, match="exists already"):
        BagWriter(tmp_path / "taken")
    (tmp_path / "f.mcap").write_bytes(b"keep")
    with pytest.raises(RecordingError, match="f.mcap"):
        McapWriter(tmp_path / "f.mcap")
    assert (tmp_path / "f.mcap").read_bytes() == b"keep"
    writer = McapWriter(io.BytesIO())
    writer.add_topic("/a", JS)
    with pytest.raises(RecordingError, match="/b was not added"):
        writer.write("/b", b"", 1)
    with pytest.raises(RecordingError, match="already recorded as sensor_msgs/msg/JointState"):
        writer.add_topic("/a", ODOM)
    writer.close()
    with pytest.raises(RecordingError, match="closed"):
        writer.write("/a", b"", 1)


def test_info_report_lists_topics_counts_and_duration(tmp_path, capsys):
    with BagWriter(tmp_path / "bag", max_file_size=4096, ros_distro="kilted") as bag:
        write_sample(bag, sample())
    parser = argparse.ArgumentParser()
    info_cmd.add_arguments(parser)
    assert info_cmd.run(parser.parse_args([str(tmp_path / "bag")])) == 0
    out = capsys.readouterr().out
    assert "Files:             bag_0.mcap\n" in out
    assert "Duration:          0.590000000s" in out
    assert "Messages:          80" in out
    assert "ROS Distro:        kilted" in out
    assert "Topic: /joint_states | Type: sensor_msgs/msg/JointState | Count: 60 | " \
           "Serialization Format: cdr" in out
    assert "Topic: /odom | Type: nav_msgs/msg/Odometry | Count: 20" in out


def _recorded_bytes(tmp_path):
    with McapWriter(tmp_path / "play.mcap", chunk_size=2000) as writer:
        write_sample(writer, sample(30))
    return tmp_path / "play.mcap"


class FakeClock:
    """Monotonic time [ns] that moves only when the player waits: timing without load."""

    def __init__(self, t0=5_000_000_000):
        self.t = t0

    def now_ns(self):
        return self.t

    def wait(self, stop, timeout_s):
        self.t += round(timeout_s * 1e9)
        return stop.is_set()


def test_player_keeps_relative_timing_at_rate(tmp_path):
    path = _recorded_bytes(tmp_path)
    digest = hashlib.sha256(path.read_bytes()).hexdigest()
    fake = FakeClock()
    seen = []
    clock = []
    with RecordingReader(path) as reader:
        player = Player(reader, PlaybackOptions(rate=4.0, clock_hz=200.0, delay_s=0.5),
                        lambda m: seen.append((fake.now_ns(), m)),
                        publish_clock=lambda t: clock.append((fake.now_ns(), t)),
                        now_ns=fake.now_ns, wait=fake.wait)
        assert player.run() == 40 and player.clock_source == "generated"
    assert hashlib.sha256(path.read_bytes()).hexdigest() == digest
    wall = np.array([w for w, _ in seen])
    bag = np.array([m.log_time_ns for _, m in seen])
    assert wall[0] == 5_500_000_000  # after the delay
    assert np.abs((wall - wall[0]) - (bag - bag[0]) / 4.0).max() <= 1  # [ns]
    # Every 5 ms of wall time, the bag time at 4x, up to the last message (290 ms of bag).
    assert [w - wall[0] for w, _ in clock] == [5_000_000 * k for k in range(len(clock))]
    assert [t for _, t in clock] == [T0 + 20_000_000 * k for k in range(len(clock))]
    assert len(clock) == 290 // 20 + 1


def _clock_bag(path, *, with_clock):
    """/odom at 50 Hz of log time (wall) and, with ``with_clock``, /clock at 100 Hz carrying
    the sim time, which starts at 0 as a plant's does."""
    clock_type = "rosgraph_msgs/msg/Clock"
    with BagWriter(path) as bag:
        bag.add_topic("/odom", ODOM)
        if with_clock:
            bag.add_topic("/clock", clock_type)
        for i in range(100):
            if with_clock:
                sim = T["builtin_interfaces/msg/Time"](sec=i // 100, nanosec=i % 100 * 10**7)
                bag.write("/clock", TS.serialize_cdr(T[clock_type](clock=sim), clock_type),
                          T0 + i * 10_000_000)
            if i % 2 == 0:
                bag.write("/odom", TS.serialize_cdr(odometry(i), ODOM), T0 + i * 10_000_000 + 1)


@pytest.mark.parametrize("topics", [None, ["/odom"]])
def test_player_replays_the_recorded_clock_and_no_other(tmp_path, topics):
    """A recording that holds /clock gives one clock on replay, the recorded one, also when
    only other topics are asked for; a second, generated clock would interleave with it."""
    _clock_bag(tmp_path / "sim", with_clock=True)
    fake = FakeClock()
    seen, generated = [], []
    with RecordingReader(tmp_path / "sim") as reader:
        player = Player(reader, PlaybackOptions(rate=2.0, clock_hz=40.0), seen.append,
                        publish_clock=generated.append, topics=topics,
                        now_ns=fake.now_ns, wait=fake.wait)
        assert player.clock_source == "recorded" and player.topics == ["/clock", "/odom"]
        assert player.run() == 150
    assert generated == []
    clock = [TS.deserialize_cdr(m.data, m.type).clock for m in seen if m.topic == "/clock"]
    assert [c.sec * 10**9 + c.nanosec for c in clock] == [i * 10_000_000 for i in range(100)]
    with RecordingReader(tmp_path / "sim") as reader:
        player = Player(reader, PlaybackOptions(), seen.append, publish_clock=generated.append,
                        topics=["/odom"])
        assert player.clock_source is None and player.topics == ["/odom"]


def test_player_generates_a_clock_for_a_recording_without_one(tmp_path):
    _clock_bag(tmp_path / "wall", with_clock=False)
    fake = FakeClock()
    generated = []
    with RecordingReader(tmp_path / "wall") as reader:
        player = Player(reader, PlaybackOptions(rate=2.0, clock_hz=40.0), lambda m: None,
                        publish_clock=generated.append, now_ns=fake.now_ns, wait=fake.wait)
        assert player.clock_source == "generated" and player.topics == ["/odom"]
        assert player.run() == 50
    # 25 ms of wall time per tick, 50 ms of bag time at 2x, over the bag's 980 ms.
    assert generated == [T0 + 1 + 50_000_000 * k for k in range(980 // 50 + 1)]


def test_player_start_offset_topics_and_loop(tmp_path):
    path = _recorded_bytes(tmp_path)
    with RecordingReader(path) as reader:
        seen = []
        Player(reader, PlaybackOptions(rate=100.0, start_offset_s=0.2), seen.append,
               topics=["/odom"]).run()
        assert [m.log_time_ns for m in seen] == [T0 + i * 10_000_000 + 5_000_000
                                                 for i in (21, 24, 27)]
        stop = threading.Event()
        looped = []

        def publish(m):
            looped.append(m)
            if len(looped) == 95:
                stop.set()
        Player(reader, PlaybackOptions(rate=1000.0, loop=True), publish).run(stop)
        assert len(looped) == 95
        assert [m.sequence for m in looped[40:80]] == [m.sequence for m in looped[:40]]
        with pytest.raises(RecordingError, match="not in the recording"):
            list(reader.messages(["/nope"]))
    with pytest.raises(RecordingOptionError, match="rate=0"):
        PlaybackOptions(rate=0)
