"""``swimmer launch``: the four nodes as separate processes (as ``ros2 launch swimmer_ros
swimmer.launch.py``)."""
from __future__ import annotations

import argparse
import signal
import sys

from swimmer_ros.nodes.launching import NODE_NAMES, GraphOptions, GraphProcesses

NAME = "launch"
HELP = "Start the plant, gait generator, speed controller and navigator; Ctrl-C stops them all."


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--real-time-factor", "-r", type=float, default=1.0,
                   help="simulated seconds per wall second (default 1)")
    p.add_argument("--gait-table", metavar="FILE", help="gait table parameter file "
                   "(default config/gait_table.yaml)")
    p.add_argument("--params-file", action="append", default=[], metavar="FILE",
                   help="extra ROS 2 parameter file, after config/nodes.yaml (repeatable)")
    p.add_argument("--namespace", default="", help="ROS namespace of every node")
    p.add_argument("--nodes", nargs="+", choices=NODE_NAMES, default=list(NODE_NAMES),
                   help="start only these nodes")
    p.add_argument("--lockstep", action="store_true",
                   help="the plant waits for each control answer before stepping on "
                        "(deterministic under load; --real-time-factor is then an upper bound)")
    p.add_argument("--single-process", action="store_true",
                   help="all four nodes in one process on one executor")
    p.add_argument("--log-dir", metavar="DIR", help="write <node>.log files there instead of "
                   "printing the nodes' output")


def run(args: argparse.Namespace) -> int:
    options = GraphOptions(real_time_factor=args.real_time_factor, gait_table=args.gait_table,
                           params_files=args.params_file, nodes=args.nodes,
                           namespace=args.namespace, log_dir=args.log_dir,
                           single_process=args.single_process,
                           parameters={"plant": {"lockstep": True}} if args.lockstep else {})
    graph = GraphProcesses(options)
    stopping = []

    def request_stop(signum, frame):
        stopping.append(signum)
        raise KeyboardInterrupt

    previous = {s: signal.signal(s, request_stop) for s in (signal.SIGINT, signal.SIGTERM)}
    status = 0
    try:
        graph.start()
        started = ", ".join(f"{n} (pid {p.pid})" for n, p in graph.processes.items())
        print(f"swimmer launch: started {started}; "
              f"real-time factor {args.real_time_factor:g}; Ctrl-C to stop", file=sys.stderr)
        name, code = graph.wait()
        print(f"swimmer launch: {name} exited with status {code}; stopping the others",
              file=sys.stderr)
        status = 1 if code else 0
    except KeyboardInterrupt:
        pass
    finally:
        for s in previous:   # a second Ctrl-C must not abandon half-stopped nodes
            signal.signal(s, lambda *_: None)
        codes = graph.stop()
        for s, handler in previous.items():
            signal.signal(s, handler)
        if stopping:
            print("swimmer launch: stopped " + ", ".join(f"{n} ({c})" for n, c in codes.items()),
                  file=sys.stderr)
    return status
