"""The swimmer's node graph as separate processes (what ``ros2 launch`` would do here).

``GraphProcesses(GraphOptions(real_time_factor=5.0)).start()`` runs each node as
``python -m swimmer_ros.nodes.<node> --ros-args --params-file config/nodes.yaml
--params-file <gait table> --params-file <overrides>`` in its own session, so
only this process forwards signals. ``stop()`` sends SIGINT (rclpy turns it
into a clean shutdown), then SIGTERM, then SIGKILL after the grace periods.
Used as a context manager it always stops what it started.

Parameter precedence is that of ``ros2 launch``: later files win, so the
overrides file (``use_sim_time: true`` for every node, the plant's
``real_time_factor``, and ``parameters`` given here per node) comes last.
"""
from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import IO, Any

import yaml

from swimmer_ros.errors import SwimmerError
from swimmer_ros.resources import config_path

NODE_NAMES = ("plant", "gait_generator", "speed_controller", "navigator")


class LaunchError(SwimmerError, RuntimeError):
    """A node could not be started, or exited while the graph was running."""


@dataclass(frozen=True)
class GraphOptions:
    """real_time_factor of the plant; gait_table file (default config/gait_table.yaml);
    params_files added after config/nodes.yaml; parameters {node: {name: value}} written
    to the overrides file; nodes to start; namespace ("" = none); log_dir for one
    <node>.log each (None: inherit this process's stdout/stderr); ros_args appended to
    every node's command line; single_process: all nodes in one process on one executor
    (swimmer_ros.nodes.graph, named "graph"; ``nodes`` is then ignored)."""

    real_time_factor: float = 1.0
    gait_table: str | Path | None = None
    params_files: Sequence[str | Path] = ()
    parameters: Mapping[str, Mapping[str, Any]] = field(default_factory=dict)
    nodes: Sequence[str] = NODE_NAMES
    namespace: str = ""
    log_dir: str | Path | None = None
    ros_args: Sequence[str] = ()
    single_process: bool = False


def node_command(name: str, files: Sequence[Path], options: GraphOptions) -> list[str]:
    """The command line of one node."""
    cmd = [sys.executable, "-m", f"swimmer_ros.nodes.{name}", "--ros-args"]
    for path in files:
        cmd += ["--params-file", str(path)]
    if options.namespace:
        cmd += ["-r", f"__ns:={options.namespace}"]
    return cmd + list(options.ros_args)


class GraphProcesses:
    """Start, watch and stop the node processes (see the module doc)."""

    def __init__(self, options: GraphOptions = GraphOptions()) -> None:
        unknown = sorted(set(options.nodes) - set(NODE_NAMES))
        if unknown:
            raise LaunchError(f"unknown node(s) {unknown}; valid: {', '.join(NODE_NAMES)}")
        self.options = options
        self.processes: dict[str, subprocess.Popen] = {}
        self._logs: list[IO] = []
        self._tmp: str | None = None

    def __enter__(self) -> GraphProcesses:
        self.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self.stop()

    def parameter_files(self) -> list[Path]:
        """config/nodes.yaml, the gait table, the extra files, the overrides (written now)."""
        o = self.options
        table = Path(o.gait_table) if o.gait_table is not None else config_path("gait_table.yaml")
        files = [config_path("nodes.yaml"), table, *(Path(p) for p in o.params_files)]
        for path in files:
            if not path.is_file():
                raise LaunchError(f"parameter file {path} does not exist")
        overrides: dict[str, Any] = {"/**": {"ros__parameters": {"use_sim_time": True}},
                                     "plant": {"ros__parameters": {
                                         "real_time_factor": float(o.real_time_factor)}}}
        for node, values in o.parameters.items():
            section = overrides.setdefault(node, {"ros__parameters": {}})["ros__parameters"]
            section.update(values)
        self._tmp = tempfile.mkdtemp(prefix="swimmer_launch_")
        path = Path(self._tmp) / "overrides.yaml"
        path.write_text(yaml.safe_dump(overrides, sort_keys=False), encoding="utf-8")
        return files + [path]

    def start(self) -> None:
        """Start the nodes (a second call while they run does nothing)."""
        if any(p.poll() is None for p in self.processes.values()):
            return
        self.processes = {}
        files = self.parameter_files()
        log_dir = Path(self.options.log_dir) if self.options.log_dir else None
        if log_dir:
            log_dir.mkdir(parents=True, exist_ok=True)
        env = dict(os.environ)
        env.setdefault("PYTHONUNBUFFERED", "1")
        names = ["graph"] if self.options.single_process else self.options.nodes
        for name in names:
            out = None
            if log_dir:
                out = open(log_dir / f"{name}.log", "w", encoding="utf-8")
                self._logs.append(out)
            try:
                self.processes[name] = subprocess.Popen(
                    node_command(name, files, self.options), stdout=out,
                    stderr=subprocess.STDOUT if out else None, env=env, start_new_session=True)
            except OSError as exc:
                self.stop()
                raise LaunchError(f"cannot start {name}: {exc}") from None

    def exited(self) -> dict[str, int]:
        """Nodes that have exited, with their exit status."""
        return {name: p.returncode for name, p in self.processes.items() if p.poll() is not None}

    def wait(self, poll: float = 0.2) -> tuple[str, int]:
        """Block until a node exits; return its name and status."""
        while True:
            done = self.exited()
            if done:
                return next(iter(done.items()))
            time.sleep(poll)

    def stop(self, grace: float = 5.0) -> dict[str, int]:
        """Stop every node (SIGINT, then SIGTERM, then SIGKILL); return their exit statuses."""
        for sig, wait in ((signal.SIGINT, grace), (signal.SIGTERM, 2.0), (signal.SIGKILL, 2.0)):
            alive = [p for p in self.processes.values() if p.poll() is None]
            if not alive:
                break
            for p in alive:
                try:
                    p.send_signal(sig)
                except ProcessLookupError:
                    pass
            deadline = time.monotonic() + wait
            for p in alive:
                try:
                    p.wait(max(deadline - time.monotonic(), 0.01))
                except subprocess.TimeoutExpired:
                    pass
        for log in self._logs:
            log.close()
        self._logs.clear()
        if self._tmp:
            shutil.rmtree(self._tmp, ignore_errors=True)
            self._tmp = None
        return {name: p.returncode for name, p in self.processes.items()}
