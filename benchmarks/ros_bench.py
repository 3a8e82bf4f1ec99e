"""ROS graph benchmark: sustained real-time factor, CPU per node, odometry -> trajectory latency.

    AMENT_PREFIX_PATH=$PWD/.venv .venv/bin/python benchmarks/ros_bench.py [--quick]

Starts the four nodes as separate processes (swimmer_ros.nodes.launching), sends a
speed goal so the whole loop works (odometry -> speed controller -> set point ->
gait generator -> trajectory -> plant), then

1. at real time: CPU of each node process (utime + stime from /proc over the
   window) and the latency the plant measures from publishing an odometry message
   to receiving the trajectory stamped with that odometry's time (median, p99);
2. raises the plant's ``real_time_factor`` parameter step by step on the running
   graph; a factor is *sustained* when the achieved factor is within 5 % of it and
   no control deadline was missed in the window: no trajectory arrived a control
   period (1 / publish_rate) or more after its stamp, none was refused, the plant
   never dropped a backlog. The highest sustained factor is reported;
3. switches the plant to lockstep (it waits for the answer to each odometry message, so no
   control period is skipped by construction) with no real-time cap: the factor achieved
   is the graph's throughput with every deadline met.

All of it runs four times in one go, side by side: separate processes on the default
EventsExecutor, the same with the gait generator's motion compiled (its ``compiled_motion``
parameter: numba, as before the nodes were slimmed), separate processes on rclpy's Python
SingleThreadedExecutor (``SWIMMER_EXECUTOR=single``), and the four nodes in one process.

First, each node's footprint: its cold start (process start to its first message, each
node started alone into a graph that already runs the ones it needs) and its memory
(VmRSS and peak VmHWM, all four nodes running a mission), beside a bare rclpy node's,
against the targets of issue #16 (speed controller and navigator <= 60 MiB, gait
generator <= 100 MiB, plant <= 200 MiB, cold start < 2 s).

Before the graph starts, two figures that explain the others: the machine's parallelism
(two CPU-bound processes against one) and the core's compute per control cycle measured
in-process (physics chunk, speed update, trajectory), so the rest of each node's CPU is
seen to be middleware.

Prints a summary and writes benchmarks/results/ros.json. The machine is shared:
the load average at start is recorded with the results.
"""
from __future__ import annotations

import argparse
import json
import math
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import rclpy
from rcl_interfaces.srv import SetParameters
from rclpy.parameter import Parameter
from std_msgs.msg import Float64MultiArray
from trajectory_msgs.msg import JointTrajectory

from swimmer_ros.gaits.table import GaitTable, GaitTableError
from swimmer_ros.nodes import qos
from swimmer_ros.nodes.client import GraphClient
from swimmer_ros.nodes.launching import GraphOptions, GraphProcesses
from swimmer_ros.resources import config_path

RESULTS = Path(__file__).resolve().parent / "results" / "ros.json"
_TICK = os.sysconf("SC_CLK_TCK")


def _cpu_seconds(pid: int) -> float:
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / _TICK


# issue #16: the most each node may hold [MiB] while swimming; cold start to first message [s]
MEMORY_TARGETS_MIB = {"plant": 200, "gait_generator": 100, "speed_controller": 60,
                      "navigator": 60}
COLD_START_TARGET_S = 2.0
# each node's first message, the graph it needs already running (the plant needs none)
_FIRST_MESSAGE = {"plant": ("odom", None), "gait_generator": ("joint_trajectory", JointTrajectory),
                  "speed_controller": ("gait/speed_command", Float64MultiArray),
                  "navigator": ("navigator/progress", None)}
_BARE_NODE = ("import rclpy, sys, time; from rclpy.node import Node; rclpy.init(); "
              "n = Node('bare_node'); print('up', flush=True); time.sleep(60)")


def _memory_mib(pid: int) -> dict[str, float]:
    """VmRSS (the issue's measure), its peak VmHWM, RssAnon (the process's own pages) and RssFile
    (mapped files, mostly the ROS and DDS libraries every node shares), and Pss (shared pages
    split among the processes mapping them) [MiB]."""
    def kib(path: str) -> dict[str, int]:
        rows = (line.split(":", 1) for line in Path(path).read_text().splitlines() if ":" in line)
        return {k: int(v.split()[0]) for k, v in rows if v.strip().endswith("kB")}
    status, rollup = kib(f"/proc/{pid}/status"), kib(f"/proc/{pid}/smaps_rollup")
    values = {**{k: status[k] for k in ("VmRSS", "VmHWM", "RssAnon", "RssFile")},
              "Pss": rollup["Pss"]}
    return {k: round(v / 1024.0, 1) for k, v in values.items()}


def _bare_node_mib() -> dict[str, float]:
    """A bare rclpy node: the floor under every node's memory."""
    process = subprocess.Popen([sys.executable, "-c", _BARE_NODE], stdout=subprocess.PIPE,
                               text=True)
    try:
        process.stdout.readline()
        time.sleep(1.0)
        return _memory_mib(process.pid)
    finally:
        process.kill()
        process.wait()


def footprint(table: Path, goal: float, repeats: int = 3) -> dict:
    """Cold start and memory of each node process (see the module doc). Each node is started
    ``repeats`` times (stopped in between, the last one kept running): discovery makes a single
    start vary by seconds on a loaded machine, so the median is the figure."""
    context = rclpy.Context()
    rclpy.init(context=context)
    client = GraphClient("ros_bench_footprint", context=context)
    seen: dict[str, float] = {}
    for name, (topic, kind) in _FIRST_MESSAGE.items():
        if kind is not None:
            client.create_subscription(kind, topic, lambda _m, n=name: seen.setdefault(
                n, time.monotonic()), qos.COMMAND, **qos.quiet_sub())
    graphs, cold, starts, out = [], {}, {}, {}
    log_dir = tempfile.mkdtemp(prefix="ros_bench_footprint_")
    try:
        for name in _FIRST_MESSAGE:
            starts[name] = []
            for attempt in range(repeats):
                seen.pop(name, None)
                before = (client.odometry_count, len(client.progress_log))
                first = {"plant": lambda b=before: client.odometry_count > b[0],
                         "navigator": lambda b=before: len(client.progress_log) > b[1]}
                graph = GraphProcesses(GraphOptions(real_time_factor=1.0, gait_table=table,
                                                    log_dir=log_dir, nodes=(name,)))
                start = time.monotonic()
                graph.start()
                arrived = first.get(name, lambda n=name: n in seen)
                if name == "navigator":   # it answers a mission, sent once it subscribes
                    client.send_mission([(0.0, 0.0, goal), (100.0, 0.0, goal)], timeout=30.0)
                if client.spin_until(arrived, 30.0):
                    seen.setdefault(name, time.monotonic())
                    starts[name].append(round(seen[name] - start, 3))
                else:
                    starts[name].append(math.inf)
                if attempt < repeats - 1:
                    graph.stop()
                    client.spin_until(lambda: False, 1.0)   # its endpoints gone
                else:
                    graphs.append(graph)
                    client.spin_until(lambda: False, 3.0)   # done starting up before the next one
            cold[name] = float(np.median(starts[name]))
        client.spin_until(lambda: False, 10.0)   # swimming the mission
        pids = {name: g.processes[name].pid for g in graphs for name in g.processes}
        memory = {name: _memory_mib(pid) for name, pid in pids.items()}
        out = {"cold_start_s": cold, "cold_starts_s": starts, "memory_mib": memory,
               "bare_rclpy_node_mib": _bare_node_mib(),
               "targets": {"memory_mib": MEMORY_TARGETS_MIB, "cold_start_s": COLD_START_TARGET_S},
               "met": {name: memory[name]["VmRSS"] <= MEMORY_TARGETS_MIB[name]
                       and cold[name] < COLD_START_TARGET_S for name in memory},
               "swimming": client.snapshot.speed > 0.0}
    finally:
        client.destroy_node()
        rclpy.try_shutdown(context=context)
        for graph in reversed(graphs):
            graph.stop()
    print(f"  cold start [s], median: {out.get('cold_start_s')}; each: {out.get('cold_starts_s')}",
          flush=True)
    print(f"  VmRSS [MiB]: {({n: m['VmRSS'] for n, m in out.get('memory_mib', {}).items()})}, "
          f"bare rclpy node {out.get('bare_rclpy_node_mib')}", flush=True)
    return out


def _table() -> tuple[Path, str, float]:
    """The project's gait table if it loads, else a fixed small one; and a goal speed."""
    try:
        path = config_path("gait_table.yaml")
        table = GaitTable.read_yaml(path)
        source = str(path)
    except (GaitTableError, OSError, Exception):
        nj = 9
        table = GaitTable(set_points=[0.0, 1.0],
                          profiles=[np.linspace(0.05, 0.35, nj), np.linspace(0.1, 0.5, nj)],
                          wavelengths=[1.0, 1.0], anchor_speeds=[0.6, 0.7],
                          feedforward_speeds=[0.0, 0.3, 0.6, 0.9],
                          feedforward_frequencies=[0.0, 0.49, 0.98, 1.47], frequency_limit=1.5)
        path = Path(tempfile.mkdtemp(prefix="ros_bench_")) / "gait_table.yaml"
        table.write_yaml(path, header="ros_bench fallback table")
        source = "fallback table (config/gait_table.yaml missing or invalid)"
    goal = 0.6 * float(table.feedforward_speeds[-1])
    return path, source, goal


def _busy_loop(_: int = 0) -> float:
    t0 = time.perf_counter()
    x = 0
    for i in range(5_000_000):
        x += i
    return time.perf_counter() - t0


def _parallelism() -> dict:
    """Throughput of two CPU-bound processes against one: ~2 on two free cores, ~1 when the
    two vCPUs share one core's worth of time (then the graph's nodes queue for it)."""
    import multiprocessing as mp
    alone = min(_busy_loop() for _ in range(2))
    with mp.get_context("spawn").Pool(2) as pool:
        pool.map(_busy_loop, range(2))     # warm the workers
        pair = max(pool.map(_busy_loop, range(2)))
    return {"one_process_s": round(alone, 3), "two_processes_s": round(pair, 3),
            "throughput_ratio": round(2.0 * alone / pair, 2)}


def _compute_per_cycle(table_path: Path) -> dict:
    """The core's share of one control cycle (in-process, microseconds, best of 200): the
    plant's physics chunk, the speed controller's update, the gait generator's trajectory;
    the rest of each node's CPU is rclpy and DDS."""
    from swimmer_ros.control.feedback import SwimmerFeedback
    from swimmer_ros.control.gait_generator import GaitGenerator
    from swimmer_ros.control.speed import make_speed_controller
    from swimmer_ros.control.trajectory import Trajectory, TrajectoryFollower
    from swimmer_ros.nodes import conversions as conv
    from swimmer_ros.physics.simulator import Swimmer

    table = GaitTable.read_yaml(table_path)
    names = conv.joint_names("joint_", table.n_joints)
    generators = {compiled: GaitGenerator(table, compiled=compiled) for compiled in (False, True)}
    for generator in generators.values():
        generator.command(0.0, 0.5, 0.8, 0.0)
    follower = TrajectoryFollower(table.n_joints)
    swimmer = Swimmer()
    controller = make_speed_controller(table)
    feedback = SwimmerFeedback()
    clock = {"t": 0.0}

    def gait(compiled: bool = False) -> None:   # plain Python, as the node runs by default
        msg = conv.to_joint_trajectory(
            Trajectory.from_motion(generators[compiled].joints_at, clock["t"], 0.6, 0.2,
                                   include_start=False), names)
        follower.set_trajectory(conv.from_joint_trajectory(msg, names), clock["t"])

    def plant() -> None:
        swimmer.advance(0.005, 10, follower.sample)
        clock["t"] = swimmer.t

    def speed() -> None:
        fb = feedback.update(clock["t"], 0.5, 0.0, 0.0, 0.8)
        controller.update(0.6, fb.speed, clock["t"])

    best = {"gait_generator_trajectory": math.inf, "plant_physics_chunk": math.inf,
            "speed_controller_update": math.inf, "gait_generator_trajectory_compiled": math.inf}
    for _ in range(200):   # one cycle after another, so the plant follows a fresh trajectory
        for name, fn in zip(best, (gait, plant, speed, lambda: gait(compiled=True))):
            t0 = time.perf_counter()
            fn()
            best[name] = min(best[name], time.perf_counter() - t0)
    return {name: round(1e6 * value, 1) for name, value in best.items()}


def _plant(client: GraphClient) -> dict[str, float]:
    return {k: float(v) for k, v in (client.snapshot.plant or {}).items()}


def _wait_for_diagnostics(client: GraphClient, after: float, timeout: float = 10.0) -> dict:
    """The first plant diagnostics published after wall time ``after``."""
    client.snapshot.plant = None
    client.spin_until(lambda: client.snapshot.plant is not None and time.monotonic() > after,
                      timeout)
    return _plant(client)


def _set_rtf(client: GraphClient, rtf: float) -> bool:
    return _set(client, [Parameter("real_time_factor", value=float(rtf))])


def _set(client: GraphClient, params: list[Parameter]) -> bool:
    srv = client.create_client(SetParameters, "/plant/set_parameters")
    try:
        client.spin_until(srv.service_is_ready, 10.0)
        future = srv.call_async(SetParameters.Request(
            parameters=[p.to_parameter_msg() for p in params]))
        client.spin_until(future.done, 10.0)
        return bool(future.done() and all(r.successful for r in future.result().results))
    finally:
        client.destroy_client(srv)


def _lockstep(client: GraphClient, window: float) -> dict:
    """Throughput with the plant in lockstep (no control period skipped by construction)."""
    if not _set(client, [Parameter("lockstep", value=True),
                         Parameter("real_time_factor", value=1000.0)]):
        return {"error": "could not switch the plant to lockstep"}
    client.spin_until(lambda: False, 1.5)
    start = _wait_for_diagnostics(client, time.monotonic())
    w0 = time.monotonic()
    client.spin_until(lambda: False, window)
    end = _wait_for_diagnostics(client, time.monotonic())
    w = time.monotonic() - w0
    out = {"achieved_real_time_factor": round((end["sim_time"] - start["sim_time"]) / w, 2),
           "lockstep_timeouts": int(end["lockstep_timeouts"] - start["lockstep_timeouts"]),
           "refused": int(end["refused"] - start["refused"])}
    print(f"  lockstep: achieved {out['achieved_real_time_factor']}, timeouts "
          f"{out['lockstep_timeouts']}", flush=True)
    return out


def measure(quick: bool, single_process: bool = False, parameters: dict | None = None) -> dict:
    table, source, goal = _table()
    window_rt = 8.0 if quick else 20.0
    window_fast = 4.0 if quick else 6.0
    factors = [2, 4, 6, 8, 10, 12, 15, 20, 25, 30]
    result: dict = {"machine": {"cpus": os.cpu_count(), "python": platform.python_version(),
                                "load_average_at_start": os.getloadavg()},
                    "gait_table": source, "speed_goal": goal}
    log_dir = tempfile.mkdtemp(prefix="ros_bench_logs_")
    options = GraphOptions(real_time_factor=1.0, gait_table=table, log_dir=log_dir,
                           single_process=single_process, parameters=parameters or {})
    with GraphProcesses(options) as graph:
        context = rclpy.Context()
        rclpy.init(context=context)
        client = GraphClient("ros_bench", context=context)
        try:
            if not client.spin_until(lambda: client.odometry_count > 0, 30.0):
                raise RuntimeError(f"no odometry; see the logs in {log_dir}")
            client.send_speed_goal(goal)
            client.spin_until(lambda: False, 3.0)     # let the loop settle at real time
            pids = {name: p.pid for name, p in graph.processes.items()}
            cpu0 = {name: _cpu_seconds(pid) for name, pid in pids.items()}
            wall0 = time.monotonic()
            client.spin_until(lambda: False, window_rt)
            wall = time.monotonic() - wall0
            cpu = {name: (_cpu_seconds(pid) - cpu0[name]) / wall for name, pid in pids.items()}
            diag = _wait_for_diagnostics(client, time.monotonic())
            result["real_time"] = {
                "window_s": round(wall, 2),
                "cpu_percent": {name: round(100.0 * value, 1) for name, value in cpu.items()},
                "cpu_percent_total": round(100.0 * sum(cpu.values()), 1),
                "latency_ms": {"median": diag.get("latency_median_ms"),
                               "p99": diag.get("latency_p99_ms"),
                               "what": "plant: odometry published -> trajectory stamped with "
                                       "that odometry's time received (last <=4096 samples)"},
                "achieved_real_time_factor": diag.get("achieved_real_time_factor"),
            }
            steps = []
            best = 1.0
            for rtf in factors:
                if not _set_rtf(client, rtf):
                    break
                client.spin_until(lambda: False, 1.5)   # settle at the new rate
                start = _wait_for_diagnostics(client, time.monotonic())
                w0 = time.monotonic()
                client.spin_until(lambda: False, window_fast)
                end = _wait_for_diagnostics(client, time.monotonic())
                w = time.monotonic() - w0
                achieved = (end["sim_time"] - start["sim_time"]) / w if w > 0 else math.nan
                missed = {k: int(end[k] - start[k]) for k in ("late", "refused", "overruns")}
                ok = achieved >= 0.95 * rtf and not any(missed.values())
                count = int(end["trajectories"] - start["trajectories"])
                late_fraction = (missed["late"] + missed["refused"]) / max(count + missed["refused"], 1)
                steps.append({"target": rtf, "achieved": round(achieved, 3), **missed,
                              "trajectories": count, "late_fraction": round(late_fraction, 4),
                              "sustained": ok,
                              "sustained_1_percent": achieved >= 0.95 * rtf
                              and late_fraction <= 0.01})
                print(f"  rtf {rtf:>4}: achieved {achieved:6.2f}  late {missed['late']} "
                      f"({100 * late_fraction:.1f} %)  "
                      f"refused {missed['refused']}  overruns {missed['overruns']}"
                      f"  {'ok' if ok else 'NOT sustained'}", flush=True)
                if ok:
                    best = rtf
                elif achieved < 0.8 * rtf:
                    break
            result["real_time_factor_steps"] = steps
            result["highest_sustained_real_time_factor"] = best
            result["highest_real_time_factor_within_1_percent_late"] = max(
                [1.0] + [st["target"] for st in steps if st["sustained_1_percent"]])
            result["lockstep"] = _lockstep(client, window_fast)
        finally:
            client.destroy_node()
            rclpy.try_shutdown(context=context)
        result["shutdown_exit_codes"] = graph.stop()
    return result


def _summary(name: str, result: dict) -> None:
    rt = result["real_time"]
    print(f"[{name}] CPU at real time [%]: {rt['cpu_percent']} (total {rt['cpu_percent_total']})")
    print(f"[{name}] latency odometry -> trajectory at real time: median "
          f"{rt['latency_ms']['median']} ms, p99 {rt['latency_ms']['p99']} ms")
    print(f"[{name}] highest sustained real-time factor: "
          f"{result['highest_sustained_real_time_factor']} (free-running); lockstep throughput "
          f"{result['lockstep'].get('achieved_real_time_factor')}")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="shorter windows")
    parser.add_argument("--skip-single-process", action="store_true",
                        help="only the separate-process graph")
    parser.add_argument("--out", type=Path, default=RESULTS)
    parser.add_argument("--footprint-only", action="store_true",
                        help="only the nodes' cold start and memory, printed (nothing written)")
    args = parser.parse_args(argv)
    load = os.getloadavg()
    print(f"node footprint (load average {load[0]:.2f}):", flush=True)
    os.environ["SWIMMER_EXECUTOR"] = "events"
    table_path, _, goal = _table()
    node_footprint = {**footprint(table_path, goal), "load_average_at_start": load}
    if args.footprint_only:
        print(json.dumps(node_footprint, indent=2))
        return 0
    machine = {"parallelism": _parallelism(), "core_compute_per_cycle_us": _compute_per_cycle(_table()[0])}
    print(f"machine: {machine}", flush=True)
    compiled = {"gait_generator": {"compiled_motion": True}}
    modes = [("separate", "separate processes (one per node), EventsExecutor", False, "events",
              None),
             ("separate_compiled_motion", "separate processes, EventsExecutor, gait generator "
              "motion compiled (numba)", False, "events", compiled),
             ("separate_python_executor", "separate processes, rclpy SingleThreadedExecutor", False,
              "single", None)]
    if not args.skip_single_process:
        modes.append(("single_process", "single process (four nodes on one EventsExecutor)", True,
                      "events", None))
    result: dict = {}
    for key, title, single_process, executor, parameters in modes:
        print(f"{title}:", flush=True)
        os.environ["SWIMMER_EXECUTOR"] = executor   # the node processes inherit it
        measured = {**measure(args.quick, single_process, parameters), "mode": title}
        if not result:
            result = measured
            result["machine"].update(machine)
            result["node_footprint"] = node_footprint
        else:
            result[key] = measured
    print(f"gait table: {result['gait_table']}; speed goal {result['speed_goal']:.2f} m/s")
    for key, *_ in modes:
        _summary(key, result if key == "separate" else result[key])
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(result, indent=2) + "\n", encoding="utf-8")
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
