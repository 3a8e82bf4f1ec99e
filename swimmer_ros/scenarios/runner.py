"""The thesis's closed-loop scenarios, run in process: speed steps from rest (Fig. 5.9), the same
steps with the efficient-only controller, and the waypoint mission (Fig. 5.13)."""
from __future__ import annotations

import json
import math
from pathlib import Path

from swimmer_ros.control.closed_loop import ClosedLoop, LoopConfig, LoopRecord
from swimmer_ros.control.navigator import Mission
from swimmer_ros.gaits.table import GaitTable
from swimmer_ros.scenarios.metrics import mission_metrics, step_metrics
from swimmer_ros.scenarios.plots import plot_mission, plot_speed_steps

SPEED_STEPS = (0.3, 0.6, 0.9)   # [m/s] Fig. 5.9
SCENARIOS = ("steps", "efficient", "mission")


def speed_step(loop: ClosedLoop, speed: float, duration: float,
               efficient_only: bool = False) -> tuple[LoopRecord, dict]:
    r = loop.run(duration, speed_goal=lambda _t: speed, efficient_only=efficient_only)
    return r, step_metrics(r["t"], r["speed"], speed, r["power_abs"], r["x"], r["y"])


def mission(loop: ClosedLoop, plan: Mission, timeout: float) -> tuple[LoopRecord, dict]:
    r = loop.run(timeout, mission=plan)
    return r, mission_metrics(r["t"], r["x"], r["y"], r["speed"], r["desired_speed"],
                              r["cross_track"], r["complete"], r["power_abs"])


def clean_json(value):
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, dict):
        return {k: clean_json(v) for k, v in value.items()}
    if isinstance(value, list):
        return [clean_json(v) for v in value]
    return value


def run_scenarios(table: GaitTable, plan: Mission, out: Path, which: tuple[str, ...] = SCENARIOS,
                  duration: float = 20.0, timeout: float = 180.0,
                  config: LoopConfig = LoopConfig()) -> dict:
    """Run the chosen scenarios; write ``scenarios.json`` and PNG plots into ``out``."""
    out.mkdir(parents=True, exist_ok=True)
    loop = ClosedLoop(table, config)
    summary: dict = {}
    for name, efficient in (("steps", False), ("efficient", True)):
        if name not in which:
            continue
        runs = [(v, *speed_step(loop, v, duration, efficient)) for v in SPEED_STEPS]
        summary[name] = [m for _, _, m in runs]
        title = ("PID + look-up table + feedforward" if not efficient
                 else "efficient gaits only (feedforward, no amplitude burst)")
        plot_speed_steps([(f"{v} m/s", r.data) for v, r, _ in runs], out / f"speed_{name}.png", title)
    if "mission" in which:
        r, m = mission(loop, plan, timeout)
        summary["mission"] = m
        plot_mission(r.data, plan.waypoints, out / "mission.png", "Waypoint mission (Fig. 5.13)")
    summary = clean_json(summary)
    (out / "scenarios.json").write_text(json.dumps(summary, indent=2) + "\n")
    return summary
