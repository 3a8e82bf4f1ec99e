"""Recording benchmark: writer and recorder throughput, recorder CPU at graph rate, replay jitter.

    .venv/bin/python benchmarks/recording_bench.py [--out benchmarks/results/recording.json]

1. Writer core (no ROS): JointState and Odometry CDR written to an MCAP file (zstd).
2. Recorder node: a publisher process at rising rates, the recorder in its own
   process; the highest rate at which every message is in the file ("before any
   message is dropped"), per message type, with the recorder's CPU use.
3. Recorder CPU at a nominal graph load (joint states, odometry, gait commands).
   Every recorder run also reports the stored order (backward log-time steps within
   chunks and in file order) and publish time -> log time (send -> receive) lags.
4. Replay jitter: a recorded bag replayed by the replayer process and recorded
   again; jitter = receive-time offset minus its median, median and 99th percentile.
5. Reindex: a file cut after its last chunk (what a SIGKILL leaves) rewritten whole,
   beside reading it by recovery and, afterwards, through its index.
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

os.environ.setdefault("ROS_DOMAIN_ID", str(1 + os.getpid() % 100))
os.environ.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")

from mcap.records import Chunk, Message
from mcap.stream_reader import StreamReader, breakup_chunk

from swimmer_ros import __version__
from swimmer_ros.recording import BagWriter, McapWriter, RecordingReader
from swimmer_ros.recording.reindex import reindex

PY = sys.executable
TYPES = {"js": "sensor_msgs/msg/JointState", "odom": "nav_msgs/msg/Odometry",
         "cmd": "std_msgs/msg/Float64MultiArray"}
N_JOINTS = 12
# A nominal graph at real time [Hz]: plant joint states, odometry, gait commands.
NOMINAL = {"/joint_states": ("js", 200), "/odom": ("odom", 100), "/gait_command": ("cmd", 50)}


def _message(kind: str, i: int):
    from nav_msgs.msg import Odometry
    from sensor_msgs.msg import JointState
    from std_msgs.msg import Float64MultiArray
    if kind == "cmd":
        return Float64MultiArray(data=[0.1 * i, 0.5, 1.2, 0.0])
    if kind == "js":
        msg = JointState(name=[f"joint_{k}" for k in range(N_JOINTS)],
                         position=[0.01 * i] * N_JOINTS, velocity=[0.2] * N_JOINTS,
                         effort=[0.3] * N_JOINTS)
    else:
        msg = Odometry(child_frame_id="base_link")
        msg.pose.pose.position.x = 0.01 * i
    msg.header.stamp.sec, msg.header.stamp.nanosec = 1, i
    msg.header.frame_id = "odom"
    return msg


def _serialized(kind: str, n: int) -> list[bytes]:
    from rclpy.serialization import serialize_message
    return [serialize_message(_message(kind, i)) for i in range(n)]


def _publisher(spec: list[dict]) -> None:
    """Child: publish every topic of ``spec`` at its rate once matched; report; wait on stdin."""
    import rclpy
    from rclpy.qos import QoSProfile

    from swimmer_ros.nodes.bag_nodes import message_class
    rclpy.init()
    node = rclpy.create_node("bench_publisher")
    pubs = [node.create_publisher(message_class(TYPES[t["kind"]]), t["name"],
                                  QoSProfile(depth=t.get("depth", 1000))) for t in spec]
    while any(p.get_subscription_count() == 0 for p in pubs):
        time.sleep(0.02)
    msgs = [[_message(t["kind"], i) for i in range(min(t["count"], 1000))] for t in spec]
    events = sorted((i / t["rate"], k, i) for k, t in enumerate(spec) for i in range(t["count"]))
    print("matched", flush=True)
    start = time.perf_counter()
    for due, k, i in events:
        delay = start + due - time.perf_counter()
        if delay > 0:
            time.sleep(delay)
        pubs[k].publish(msgs[k][i % len(msgs[k])])
    print(f"done {time.perf_counter() - start:.6f}", flush=True)
    sys.stdin.read()
    node.destroy_node()
    rclpy.shutdown()


def _cpu_s(pid: int) -> float:
    """User + system CPU time of process ``pid`` [s] (Linux /proc)."""
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def _start_recorder(bag: Path, topics: list[str]) -> subprocess.Popen:
    proc = subprocess.Popen([PY, "-m", "swimmer_ros.nodes.recorder", "-o", str(bag), *topics,
                             "--flush-interval", "0.2"], stderr=subprocess.PIPE, text=True)
    assert "recording to" in proc.stderr.readline()
    return proc


def _live_counts(bag: Path) -> dict[str, int]:
    with RecordingReader(bag, recover=True) as live:
        return live.message_counts


def _stored_order(bag: Path) -> dict:
    """Backward log-time steps as stored (within each chunk, and over the file order), and
    the publish -> log time lag [ms]."""
    within = across = 0
    worst = 0
    lags = []
    for path in sorted(bag.glob("*.mcap")):
        with open(path, "rb") as f:
            chunks = [[m for m in breakup_chunk(c) if isinstance(m, Message)]
                      for c in StreamReader(f, emit_chunks=True).records if isinstance(c, Chunk)]
        times = np.array([m.log_time for c in chunks for m in c], dtype=np.int64)
        within += sum(int((np.diff([m.log_time for m in c]) < 0).sum()) for c in chunks)
        steps = np.diff(times)
        across += int((steps < 0).sum())
        worst = max(worst, int(-steps.min()) if steps.size and steps.min() < 0 else 0)
        lags.extend(m.log_time - m.publish_time for c in chunks for m in c)
    lag = np.array(lags, dtype=float) / 1e6
    return {"backward_steps_within_chunks": within, "backward_steps_in_file_order": across,
            "worst_backward_step_ms": worst / 1e6,
            "publish_to_log_ms_median": float(np.median(lag)) if lag.size else None,
            "publish_to_log_ms_p99": float(np.percentile(lag, 99)) if lag.size else None}


def _record_run(spec: list[dict], work: Path) -> dict:
    """Record one publisher run; counts what arrived and the recorder's CPU while publishing."""
    bag = work / f"bag_{time.monotonic_ns()}"
    topics = [t["name"] for t in spec]
    recorder = _start_recorder(bag, topics)
    pub = subprocess.Popen([PY, __file__, "--publisher", json.dumps(spec)],
                           stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
    try:
        assert pub.stdout.readline() == "matched\n"
        cpu0, wall0 = _cpu_s(recorder.pid), time.perf_counter()
        elapsed = float(pub.stdout.readline().split()[1])
        cpu1, wall1 = _cpu_s(recorder.pid), time.perf_counter()
        expected = sum(t["count"] for t in spec)
        last, still = -1, 0.0
        while still < 1.0:  # until everything arrived or nothing more for 1 s
            total = sum(_live_counts(bag).get(t, 0) for t in topics) if bag.exists() else 0
            if total == expected:
                break
            still = still + 0.2 if total == last else 0.0
            last = total
            time.sleep(0.2)
    finally:
        pub.stdin.close()
        pub.wait(30)
        recorder.send_signal(signal.SIGINT)
        recorder.communicate(timeout=30)
    with RecordingReader(bag) as reader:
        counts = reader.message_counts
        size = reader.size_bytes
        payload = sum(len(m.data) for m in reader.messages())
    return {"sent": expected, "recorded": sum(counts.get(t, 0) for t in topics),
            "publish_s": elapsed, "achieved_msgs_per_s": expected / elapsed,
            "payload_mb_per_s": payload / elapsed / 1e6, "file_bytes": size,
            "recorder_cpu_fraction": (cpu1 - cpu0) / (wall1 - wall0), **_stored_order(bag)}


def bench_writer(n: int) -> dict:
    """Messages and MB per second through the writer core alone (zstd, 1 MiB chunks)."""
    out = {}
    with tempfile.TemporaryDirectory() as tmp:
        for kind in ("js", "odom"):
            data = _serialized(kind, 1000)
            t0 = time.perf_counter()
            with McapWriter(Path(tmp) / f"{kind}.mcap") as writer:
                writer.add_topic("/t", TYPES[kind])
                for i in range(n):
                    writer.write("/t", data[i % 1000], 1_000_000 * i)
            wall = time.perf_counter() - t0
            size = (Path(tmp) / f"{kind}.mcap").stat().st_size
            out[TYPES[kind]] = {"messages": n, "message_bytes": len(data[0]),
                                "msgs_per_s": n / wall,
                                "mb_per_s": n * len(data[0]) / wall / 1e6,
                                "compression_ratio": n * len(data[0]) / size}
    return out


def bench_recorder(rates: list[int], seconds: float, work: Path) -> dict:
    """Per type, rising publish rates until a message is lost (or the publisher saturates)."""
    out = {}
    for kind in ("js", "odom"):
        runs = []
        for rate in rates:
            run = _record_run([{"name": "/bench", "kind": kind, "rate": rate,
                                "count": int(rate * seconds)}], work)
            run["target_msgs_per_s"] = rate
            runs.append(run)
            print(f"  {TYPES[kind]} at {rate}/s: {run['recorded']}/{run['sent']} recorded, "
                  f"published at {run['achieved_msgs_per_s']:.0f}/s, recorder CPU "
                  f"{100 * run['recorder_cpu_fraction']:.0f} %", flush=True)
            if run["recorded"] < run["sent"] or run["achieved_msgs_per_s"] < 0.9 * rate:
                break
        lossless = [r for r in runs if r["recorded"] == r["sent"]]
        best = max(lossless, key=lambda r: r["achieved_msgs_per_s"], default=None)
        out[TYPES[kind]] = {
            "runs": runs,
            "sustained_msgs_per_s": best["achieved_msgs_per_s"] if best else 0.0,
            "sustained_mb_per_s": best["payload_mb_per_s"] if best else 0.0,
            "limited_by": ("recorder (first loss at the next rate)"
                           if runs[-1]["recorded"] < runs[-1]["sent"] else
                           "publisher (could not publish faster)"
                           if runs[-1]["achieved_msgs_per_s"] < 0.9 * runs[-1][
                               "target_msgs_per_s"] else "rates tried"),
        }
    return out


def bench_nominal(seconds: float, work: Path) -> dict:
    """Recorder CPU while recording the nominal graph at real time."""
    spec = [{"name": name, "kind": kind, "rate": rate, "count": int(rate * seconds)}
            for name, (kind, rate) in NOMINAL.items()]
    run = _record_run(spec, work)
    run["topics_hz"] = {name: rate for name, (_, rate) in NOMINAL.items()}
    return run


def bench_replay(seconds: float, work: Path) -> dict:
    """Jitter of replayed messages against their recorded times, measured by re-recording."""
    from rclpy.serialization import serialize_message
    source = work / "replay_source"
    t0 = 1_000_000_000_000_000_000
    with BagWriter(source) as bag:
        bag.add_topic("/joint_states", TYPES["js"])
        bag.add_topic("/odom", TYPES["odom"])
        for i in range(int(200 * seconds)):
            bag.write("/joint_states", serialize_message(_message("js", i)), t0 + i * 5_000_000)
            if i % 2:
                bag.write("/odom", serialize_message(_message("odom", i)),
                          t0 + i * 5_000_000 + 1_000_000)
    copy = work / "replay_copy"
    recorder = _start_recorder(copy, ["/joint_states", "/odom"])
    try:
        subprocess.run([PY, "-m", "swimmer_ros.nodes.replayer", str(source),
                        "--wait-for-subscribers", "20", "--delay", "0.5",
                        "--wait-for-all-acked", "5000"], check=True, capture_output=True)
    finally:
        recorder.send_signal(signal.SIGINT)
        recorder.communicate(timeout=30)
    with RecordingReader(source) as a, RecordingReader(copy) as b:
        old, new = list(a.messages()), list(b.messages())
    assert len(old) == len(new), (len(old), len(new))
    offset = np.array([n.log_time_ns - o.log_time_ns for n, o in zip(new, old)], dtype=float)
    jitter = np.abs(offset - np.median(offset)) / 1e6
    return {"messages": len(old), "rate_hz": {"/joint_states": 200, "/odom": 100},
            "jitter_ms_median": float(np.median(jitter)),
            "jitter_ms_p99": float(np.percentile(jitter, 99)),
            "jitter_ms_max": float(jitter.max()),
            "measured_as": "receive time in a second recorder minus recorded log time, "
                           "less the median offset"}


def bench_reindex(n: int) -> dict:
    """Reindex a JointState file cut where its summary began, against reading it by recovery
    and through its index afterwards."""
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "cut.mcap"
        data = _serialized("js", 1000)
        with McapWriter(path) as writer:
            writer.add_topic("/t", TYPES["js"])
            for i in range(n):
                writer.write("/t", data[i % 1000], 1_000_000 * i)
        raw = path.read_bytes()
        footer = len(raw) - 8 - 29  # magic 8 B, footer record 29 B
        summary_start = int.from_bytes(raw[footer + 9: footer + 17], "little")
        path.write_bytes(raw[:summary_start])

        def read_all(recover: bool) -> float:
            t0 = time.perf_counter()
            with RecordingReader(path, recover=recover) as reader:
                assert sum(1 for _ in reader.messages()) == n
            return time.perf_counter() - t0

        recovered_s = read_all(True)
        t0 = time.perf_counter()
        [done] = reindex(path)
        reindex_s = time.perf_counter() - t0
        indexed_s = read_all(False)
    assert done.rewritten and done.message_count == n
    return {"messages": n, "message_bytes": len(data[0]), "reindex_s": reindex_s,
            "reindex_msgs_per_s": n / reindex_s,
            "reindex_mb_per_s": n * len(data[0]) / reindex_s / 1e6,
            "read_by_recovery_s": recovered_s, "read_indexed_s": indexed_s}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="benchmarks/results/recording.json")
    ap.add_argument("--writer-messages", type=int, default=100_000)
    ap.add_argument("--rates", type=int, nargs="+",
                    default=[1000, 2000, 4000, 8000, 12000, 16000, 24000, 32000])
    ap.add_argument("--seconds", type=float, default=2.0, help="per recorder run")
    ap.add_argument("--publisher", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.publisher:
        _publisher(json.loads(args.publisher))
        return
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        print("writer core ...", flush=True)
        writer = bench_writer(args.writer_messages)
        print("recorder node ...", flush=True)
        recorder = bench_recorder(args.rates, args.seconds, work)
        print("nominal graph ...", flush=True)
        nominal = bench_nominal(5.0, work)
        print("replay ...", flush=True)
        replay = bench_replay(3.0, work)
    print("reindex ...", flush=True)
    reindexed = bench_reindex(args.writer_messages)
    result = {"swimmer_ros": __version__, "machine": platform.machine(), "cpus": os.cpu_count(),
              "python": platform.python_version(), "joints": N_JOINTS,
              "load_average_1min_at_end": os.getloadavg()[0],
              "writer_core": writer, "recorder": recorder, "nominal_graph": nominal,
              "replay": replay, "reindex": reindexed}
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(result, indent=2) + "\n")
    for name, w in writer.items():
        print(f"writer {name}: {w['msgs_per_s']:.0f} msg/s, {w['mb_per_s']:.1f} MB/s "
              f"({w['message_bytes']} B, zstd ratio {w['compression_ratio']:.1f})")
    for name, r in recorder.items():
        print(f"recorder {name}: {r['sustained_msgs_per_s']:.0f} msg/s "
              f"({r['sustained_mb_per_s']:.2f} MB/s) without loss; limited by {r['limited_by']}")
    print(f"nominal graph {nominal['topics_hz']}: recorder CPU "
          f"{100 * nominal['recorder_cpu_fraction']:.1f} % of a core, "
          f"{nominal['recorded']}/{nominal['sent']} recorded")
    print(f"  stored order: {nominal['backward_steps_within_chunks']} backward steps within "
          f"chunks, {nominal['backward_steps_in_file_order']} in file order (worst "
          f"{nominal['worst_backward_step_ms']:.3f} ms); publish -> log median "
          f"{nominal['publish_to_log_ms_median']:.3f} ms, p99 "
          f"{nominal['publish_to_log_ms_p99']:.3f} ms")
    print(f"replay jitter: median {replay['jitter_ms_median']:.3f} ms, p99 "
          f"{replay['jitter_ms_p99']:.3f} ms (max {replay['jitter_ms_max']:.3f} ms)")
    print(f"reindex {reindexed['messages']} messages: {reindexed['reindex_s']:.2f} s "
          f"({reindexed['reindex_msgs_per_s']:.0f} msg/s, {reindexed['reindex_mb_per_s']:.1f} "
          f"MB/s); reading them by recovery {reindexed['read_by_recovery_s']:.2f} s, through "
          f"the index {reindexed['read_indexed_s']:.2f} s")
    print(f"written to {out}")


if __name__ == "__main__":
    main()
