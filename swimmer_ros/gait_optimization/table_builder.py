"""The controllers' gait table (thesis Ch. 5.4.1) built from efficiency and acceleration runs.

Anchors, in the order of ``GaitTable.set_points``:

- 0: the low-speed efficient profile (absolute work): the fastest efficiency run slower than
  the acceleration gait whose optimal frequency is still below the frequency limit (the
  thesis: its amplitude curves are all alike up to there), or the slowest run if every such
  run is at the limit. "Slower than the acceleration gait" changes nothing for the thesis
  robot, whose optimal frequency reaches the limit at 0.4 m/s; a robot whose fast gaits stay
  below the limit (a slimmer body beats slower at high amplitude) would otherwise get a low
  anchor above the acceleration anchor, and no table;
- in between: the absolute-work efficiency runs at ``HIGH_SPEEDS`` (0.5-1.0 m/s) that are
  faster than anchor 0 and slower than the acceleration gait, at set point v / v_accel;
- 1: the best acceleration run, whose anchor speed is its steady speed v_accel.

A high-speed run whose transport economy is below that of the acceleration gait's own
steady state is left out as an anchor (and named in the provenance): that steady state is a
feasible gait of the same family at a speed >= its desired speed, so such a run ended in a
local optimum, and the acceleration anchor above it serves that speed better.

Where a speed has several runs (restarts with other seeds), the fittest one is used.

Efficiency runs whose best gait falls short of its desired speed (negative, penalized
fitness) are left out and named in the provenance. The feedforward map is (0, 0) followed
by (desired speed, optimal frequency) of every remaining absolute-work efficiency run, held
non-decreasing (a frequency below an earlier one, from a stochastic optimum, is raised to
it; the provenance counts how many were). Profiles are the joint amplitudes of each gait;
a spline may overshoot its node bounds between nodes, so values outside [0, pi/2] rad are
clipped and counted in the provenance.

Optionally the fittest braking run (beyond the thesis, ``swimmer study braking``) becomes the
table's braking gait, clipped the same way.
"""
from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path

import numpy as np

from swimmer_ros import __version__
from swimmer_ros.gait_optimization.braking import with_brake
from swimmer_ros.gait_optimization.runs import HISTORY, read_history
from swimmer_ros.gaits.errors import GaitTableError
from swimmer_ros.gaits.families import JOINT_AMPLITUDE_RANGE, gait_from_dict
from swimmer_ros.gaits.table import GaitTable
from swimmer_ros.physics.params import SwimmerParams
from swimmer_ros.robot.description import RobotDescription, default_robot

FREQUENCY_LIMIT = 1.0      # [Hz], T >= 1 s (3.3)
HIGH_SPEEDS = (0.5, 0.6, 0.7, 0.8, 0.9, 1.0)   # [m/s] Ch. 5.4.1
_AT_LIMIT = 0.99           # a frequency above this fraction of the limit counts as at the limit


def study_docs(out: str | Path, study: str) -> dict[str, dict]:
    """History documents of the finished runs of one study, by run name (sorted)."""
    root = Path(out) / study
    if not root.is_dir():
        return {}
    return {d.name: read_history(d) for d in sorted(root.iterdir())
            if (d / HISTORY).is_file()}


def best_per_speed(docs: dict[str, dict], work: str) -> list[tuple[str, dict]]:
    """(name, doc) of the fittest efficiency run in ``work`` mode at each desired speed, by
    speed: extra runs at a speed (other seeds, e.g. ``swimmer optimize --out
    OUT/efficiency/absolute_v1.00_s2``) act as restarts of the stochastic search."""
    best: dict[float, tuple[str, dict]] = {}
    for name, doc in sorted(docs.items()):
        spec = doc["spec"]
        if spec["objective"] != "efficiency" or spec["work"] != work:
            continue
        v = spec["desired_speed"]
        if v not in best or doc["best_fitness"] > best[v][1]["best_fitness"]:
            best[v] = (name, doc)
    return [best[v] for v in sorted(best)]


def dominated_by_acceleration(doc: dict, accel: dict) -> bool:
    """An efficiency run that ended in a local optimum: the acceleration gait's own steady
    state (``accel``, a run document) is a feasible gait of the same family at least as fast
    as the run's desired speed, with a higher transport economy in the run's work mode."""
    te = "te_abs" if doc["spec"]["work"] == "absolute" else "te_net"
    steady = accel["metrics"]["steady"]
    return (doc["spec"]["desired_speed"] <= steady["speed"]
            and doc["metrics"]["steady"][te] < steady[te])


def _profile(doc: dict, params: SwimmerParams) -> tuple[np.ndarray, int]:
    amp = gait_from_dict(doc["gait"]).coefficients(params).amplitude
    clipped = np.clip(amp, *JOINT_AMPLITUDE_RANGE)
    return clipped, int(np.count_nonzero(clipped != amp))


def _check_run_robot(name: str, doc: dict, robot: RobotDescription) -> None:
    """A run optimized for another robot cannot go into this robot's table (a run document
    without a robot predates robot descriptions: the thesis robot's)."""
    record = doc["spec"].get("robot")
    made_for = (RobotDescription.from_record(record, f"run {name}") if record is not None
                else default_robot())
    if made_for != robot:
        raise GaitTableError(f"gait table: run {name} was optimized for robot {made_for.label}, "
                             f"not for robot {robot.label}")


def _provenance(name: str, doc: dict) -> str:
    p = doc["provenance"]
    keep = ("command", "seed", "algorithm", "budget", "fitness", "swimmer_ros_version")
    return json.dumps({"run": name, **{k: p[k] for k in keep}}, separators=(",", ":"))


def build_table(efficiency: dict[str, dict], acceleration: dict[str, dict], *,
                command: str, robot: RobotDescription | None = None,
                high_speeds: Sequence[float] = HIGH_SPEEDS,
                braking: dict[str, dict] | None = None) -> GaitTable:
    """The gait table for ``robot`` (default the thesis's) from run documents (``study_docs``
    of the efficiency and acceleration studies, and optionally of the braking study); refuses,
    naming what is missing, when the inputs cannot make a table, and names any run that was
    optimized for another robot."""
    robot = robot or default_robot()
    params = robot.params
    for docs in (efficiency, acceleration, braking or {}):
        for name, doc in docs.items():
            _check_run_robot(name, doc, robot)
    finished = best_per_speed(efficiency, "absolute")
    runs = [(n, d) for n, d in finished if d["best_fitness"] >= 0]   # reached V_d
    if not runs:
        raise GaitTableError("gait table: no finished absolute-work efficiency runs that "
                             "reached their desired speed")
    if not acceleration:
        raise GaitTableError("gait table: no finished acceleration runs")
    accel_name, accel = max(acceleration.items(), key=lambda item: item[1]["best_fitness"])
    v_accel = accel["metrics"]["steady"]["speed"]
    below = [(n, d) for n, d in runs
             if d["metrics"]["steady"]["frequency"] < _AT_LIMIT * FREQUENCY_LIMIT
             and d["spec"]["desired_speed"] < v_accel]
    low_name, low = below[-1] if below else runs[0]
    v_low = low["spec"]["desired_speed"]
    if v_accel <= v_low:
        raise GaitTableError(
            f"gait table: the acceleration gait ({accel_name}) swims {v_accel:.3g} m/s, not faster "
            f"than the low-speed anchor ({low_name}, {v_low:g} m/s); the set points would not "
            "rise with speed (are the runs converged?)")
    high = [(n, d) for n, d in runs
            if any(abs(d["spec"]["desired_speed"] - v) < 1e-9 for v in high_speeds)
            and v_low < d["spec"]["desired_speed"] < v_accel]
    dominated = [n for n, d in high if dominated_by_acceleration(d, accel)]
    high = [(n, d) for n, d in high if n not in dominated]
    anchors = [(low_name, low, 0.0, v_low)]
    anchors += [(n, d, d["spec"]["desired_speed"] / v_accel, d["spec"]["desired_speed"])
                for n, d in high]
    anchors.append((accel_name, accel, 1.0, v_accel))

    profiles, clipped, provenance = [], 0, {}
    for k, (name, doc, _, _) in enumerate(anchors):
        amp, n_clipped = _profile(doc, params)
        profiles.append(amp)
        clipped += n_clipped
        provenance[f"anchor_{k}"] = _provenance(name, doc)
    speeds = [0.0] + [d["spec"]["desired_speed"] for _, d in runs]
    raw = [0.0] + [min(d["metrics"]["steady"]["frequency"], FREQUENCY_LIMIT) for _, d in runs]
    frequencies = np.maximum.accumulate(raw)
    for name, doc in runs:
        provenance[f"feedforward_{name}"] = _provenance(name, doc)
    provenance.update({
        "built_by": command, "swimmer_ros_version": __version__,
        "clipped_profile_values": str(clipped),
        "anchors_left_out_as_dominated": ", ".join(dominated) or "none",
        "runs_left_out_below_desired_speed": ", ".join(n for n, d in finished
                                                       if d["best_fitness"] < 0) or "none",
        "feedforward_raised_points": str(int(np.count_nonzero(frequencies != np.array(raw)))),
        **robot.table_provenance(),
        "anchor_rule": "0: fastest absolute-work run below the frequency limit and slower "
                       "than the acceleration gait; middle: "
                       "absolute-work runs at 0.5-1.0 m/s at set point v/v_accel; 1: best "
                       "acceleration run at its steady speed"})
    table = GaitTable(
        set_points=[a[2] for a in anchors], profiles=np.array(profiles),
        wavelengths=[gait_from_dict(a[1]["gait"]).wavelength for a in anchors],
        anchor_speeds=[a[3] for a in anchors], feedforward_speeds=speeds,
        feedforward_frequencies=frequencies, frequency_limit=FREQUENCY_LIMIT,
        provenance=provenance)
    if not braking:
        return table
    brake_name, brake = max(braking.items(), key=lambda item: item[1]["best_fitness"])
    table = replace(table, provenance={**table.provenance, "brake": _provenance(brake_name, brake)})
    return with_brake(table, gait_from_dict(brake["gait"]), params)
