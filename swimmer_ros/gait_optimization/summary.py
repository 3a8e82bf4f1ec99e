"""Study results reduced to tables, and the thesis's reported figures to compare them with.

``THESIS`` holds what the thesis *reports* (with where), only ever shown in a "thesis"
column beside a value computed here from the study outputs.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from swimmer_ros.gait_optimization.objectives import MANEUVER_TIME
from swimmer_ros.gait_optimization.readings import reading_params, reading_power
from swimmer_ros.gait_optimization.runs import RunSpec, flat_fraction
from swimmer_ros.gait_optimization.table_builder import (
    FREQUENCY_LIMIT,
    best_per_speed,
    dominated_by_acceleration,
)
from swimmer_ros.gaits.families import gait_from_dict
from swimmer_ros.physics.evaluate import (
    TRAJECTORY_STEPS,
    SimSettings,
    simulate,
    steady_state_dicts,
)
from swimmer_ros.physics.params import SwimmerParams

_AT_LIMIT = 0.99


@dataclass(frozen=True)
class EfficiencyRow:
    """One efficiency run: desired and reached speed [m/s], frequency [Hz], wavelength [m],
    transport economy [m/J] for the run's own work mode, Strouhal number, amplitudes (J,),
    time from rest to steady state [s]; ``failed`` says why the run counts as failed
    (``failure``), empty if it does not."""

    name: str
    work: str
    desired_speed: float
    speed: float
    frequency: float
    wavelength: float
    transport_economy: float
    te_abs: float
    te_net: float
    strouhal: float
    fitness: float
    amplitudes: np.ndarray
    iterations: int
    tail_gain: float          # share of the final best gained over the last quarter
    t_steady: float
    failed: str

    @property
    def at_limit(self) -> bool:
        return self.frequency >= _AT_LIMIT * FREQUENCY_LIMIT


def amplitudes(doc: dict, params: SwimmerParams = SwimmerParams()) -> np.ndarray:
    return gait_from_dict(doc["gait"]).coefficients(params).amplitude


def failure(doc: dict, accel: dict | None) -> str:
    """Why an efficiency run failed, or "" if it did not. The one rule for every table, mean
    and count of the report: penalized fitness (short of its desired speed), or a local
    optimum that the best acceleration run ``accel`` dominates (the gait table's rule,
    ``tables.dominated_by_acceleration``)."""
    if doc["best_fitness"] < 0:
        return "short of its desired speed (penalized fitness)"
    if accel is not None and dominated_by_acceleration(doc, accel):
        te = "te_abs" if doc["spec"]["work"] == "absolute" else "te_net"
        steady = accel["metrics"]["steady"]
        return (f"local optimum: the acceleration gait's steady state ({steady['speed']:.3g} m/s) "
                f"has TE {steady[te]:.3g} m/J")
    return ""


def best_acceleration(docs: dict[str, dict]) -> dict | None:
    """The fittest acceleration run document (None: no runs)."""
    return max(docs.values(), key=lambda d: d["best_fitness"]) if docs else None


def efficiency_rows(docs: dict[str, dict], work: str,
                    accel: dict | None = None) -> list[EfficiencyRow]:
    """The fittest run per desired speed in ``work`` mode (``best_per_speed``), by speed;
    ``accel``: the best acceleration run, for ``failure``."""
    rows = []
    for name, doc in best_per_speed(docs, work):
        spec, steady = doc["spec"], doc["metrics"]["steady"]
        te = steady["te_abs"] if work == "absolute" else steady["te_net"]
        rows.append(EfficiencyRow(
            name, work, spec["desired_speed"], steady["speed"], steady["frequency"],
            doc["gait"]["wavelength"], te, steady["te_abs"], steady["te_net"], steady["strouhal"],
            doc["best_fitness"], amplitudes(doc), len(doc["history"]["best_so_far"]),
            flat_fraction(doc["history"]["best_so_far"]), _time_from_rest(doc),
            failure(doc, accel)))
    return rows


def _time_from_rest(doc: dict) -> float:
    """The run's t_steady, or for a periodic-orbit run (which starts nothing from rest) its
    gait's time from rest to steady state by the thesis's 1 % rule, what the thesis reports."""
    t = doc["metrics"]["steady"]["t_steady"]
    if t is not None and math.isfinite(t):
        return t
    spec = RunSpec.from_dict(doc["spec"])
    params = reading_params(spec.reading, spec.robot.params)
    t = steady_state_dicts([gait_from_dict(doc["gait"])], params,
                           SimSettings(steady="thesis"))[0]["t_steady"]
    return math.nan if t is None else t


def limit_speed(rows: list[EfficiencyRow]) -> float:
    """Lowest desired speed whose optimum sits at the frequency limit (NaN: none does)."""
    at = [r.desired_speed for r in rows if r.at_limit]
    return min(at) if at else math.nan


def in_band(values, band: tuple[float, float], what: str) -> str:
    """Verdict from how many of ``values`` lie inside the thesis's closed ``band``, counted as
    ``what`` ("speeds", "runs"): two overlapping ranges alone prove nothing."""
    v = np.asarray(list(values), dtype=float)
    k = int(np.count_nonzero((v >= band[0]) & (v <= band[1])))
    verdict = "agrees" if k == v.size > 0 else "disagrees" if k == 0 else "partly"
    return f"{verdict}: {k} of {v.size} {what} in {band[0]:g}-{band[1]:g}"


def like_ramp(docs: dict[str, dict]) -> dict[str, dict]:
    """Acceleration runs whose ramp time lies in the thesis's range over its runs
    (``THESIS["acc_ramp"]``, 0.77-1.0 s): like for like with its Table 5.1 run 3 (1.0 s)."""
    lo, hi = THESIS["acc_ramp"][1]
    return {n: d for n, d in docs.items() if lo <= d["gait"]["ramp_time"] <= hi}


def joint_work_shares(doc: dict, params: SwimmerParams = SwimmerParams(),
                      steps_per_cycle: int = TRAJECTORY_STEPS) -> np.ndarray:
    """(J,) share of the absolute joint work, integral of |P_j| dt over the acceleration
    window (``MANEUVER_TIME``, from rest), done by each joint of the run's gait, head first."""
    gait = gait_from_dict(doc["gait"])
    traj = simulate([gait], MANEUVER_TIME + gait.period / steps_per_cycle, params,
                    steps_per_cycle)[0]
    k = int(np.searchsorted(traj.t, MANEUVER_TIME - 1e-9))
    work = np.trapezoid(np.abs(traj.joint_power[:k + 1]), traj.t[:k + 1], axis=0)
    return work / work.sum()


def spread(values) -> tuple[float, float, float]:
    """(min, median, max); NaNs for no values."""
    v = np.asarray(list(values), dtype=float)
    return (math.nan,) * 3 if v.size == 0 else (float(v.min()), float(np.median(v)), float(v.max()))


def by_group(docs: dict[str, dict], key) -> dict:
    """Documents grouped by ``key(doc)``, each group in name order."""
    groups: dict = {}
    for name in sorted(docs):
        groups.setdefault(key(docs[name]), []).append(docs[name])
    return groups


@dataclass(frozen=True)
class SensitivityRow:
    """One model reading re-optimized (the sensitivity study): transport economy [m/J] of the
    4-parameter (``te_exp``) and spline-A (``te_spline``) optima at 0.3 and 0.7 m/s, the
    energy-recovery ratio (net-work over absolute-work spline-A optimum at 0.3 m/s, each in
    its own work mode), the spline-A wavelengths [m] at 0.3/0.7 m/s, the spline-A frequency
    [Hz] at 0.3 m/s and the acceleration a_avg [m/s^2]; NaN where a run is missing or
    penalized. ``misfit``: mean |ours / thesis - 1| over ``SENSITIVITY_FIT``."""

    reading: str
    te_exp: tuple[float, float]
    te_spline: tuple[float, float]
    recovery: float
    wavelength: tuple[float, float]
    frequency_03: float
    accel_avg: float

    @property
    def misfit(self) -> float:
        ours = {"pso_te_0.3": self.te_exp[0], "pso_te_0.7": self.te_exp[1],
                "recovery": self.recovery, "acc_avg": self.accel_avg}
        return float(np.mean([abs(ours[k] / THESIS[k][1] - 1.0) for k in SENSITIVITY_FIT]))


SENSITIVITY_FIT = ("pso_te_0.3", "pso_te_0.7", "recovery", "acc_avg")
"""The thesis's single numbers a reading is scored against (``SensitivityRow.misfit``)."""


def sensitivity_rows(docs: dict[str, dict], readings) -> list[SensitivityRow]:
    """One row per reading in ``readings`` that has runs, from the sensitivity study's
    documents (run names ``<reading>_<problem>``, ``studies._SENSITIVITY_PROBLEMS``)."""
    def doc(reading: str, problem: str) -> dict | None:
        d = docs.get(f"{reading}_{problem}")
        return d if d is not None and d.get("problem") is None and d["best_fitness"] > 0 else None

    def steady(reading: str, problem: str, key: str) -> float:
        d = doc(reading, problem)
        return math.nan if d is None else float(d["metrics"]["steady"][key])

    def te_abs(reading: str, problem: str) -> float:
        """Transport economy under the reading's own absolute-work power measure."""
        power = "power_abs" if reading_power(reading) == "per_joint" else "power_abs_total"
        return steady(reading, problem, "speed") / steady(reading, problem, power)

    def wavelength(reading: str, problem: str) -> float:
        d = doc(reading, problem)
        return math.nan if d is None else float(d["gait"]["wavelength"])

    rows = []
    for reading in readings:
        if not any(name.startswith(f"{reading}_") for name in docs):
            continue
        accel = doc(reading, "acceleration")
        rows.append(SensitivityRow(
            reading,
            (te_abs(reading, "exponential_v0.30"), te_abs(reading, "exponential_v0.70")),
            (te_abs(reading, "spline-a_v0.30"), te_abs(reading, "spline-a_v0.70")),
            steady(reading, "spline-a_net_v0.30", "te_net") / te_abs(reading, "spline-a_v0.30"),
            (wavelength(reading, "spline-a_v0.30"), wavelength(reading, "spline-a_v0.70")),
            steady(reading, "spline-a_v0.30", "frequency"),
            math.nan if accel is None else float(accel["metrics"]["maneuver"]["accel_avg"])))
    return rows


# What the thesis reports: (label, value or (low, high), unit, where).
THESIS = {
    "pso_te_0.3": ("PSO transport economy, 4-parameter gait, 0.3 m/s", 4.0, "m/J", "Ch. 3.4, Fig. 3.9"),
    "pso_te_0.7": ("PSO transport economy, 4-parameter gait, 0.7 m/s", 0.52, "m/J", "Ch. 3.4, Fig. 3.9"),
    "ga_pso_0.3": ("best GA / best PSO transport economy, 0.3 m/s", 1.0, "x",
                   "Ch. 3.4 ('roughly equivalent')"),
    "ga_pso_0.7": ("best GA / best PSO transport economy, 0.7 m/s", 1.0, "x",
                   "Ch. 3.4 ('roughly equivalent')"),
    "limit_abs": ("1 Hz limit first reached (absolute work)", 0.4, "m/s", "Ch. 4.2, Fig. 4.5"),
    "limit_net": ("1 Hz limit first reached (net work)", 0.6, "m/s", "Ch. 4.2, Fig. 4.5"),
    "wl_abs": ("wavelength, absolute work, all speeds", (1.3, 1.4), "m", "Ch. 4.2, Fig. 4.6"),
    "wl_net": ("wavelength, net work, below the limit", (0.55, 0.6), "m", "Ch. 4.2, Fig. 4.6"),
    "st_abs": ("Strouhal number, absolute work, below the limit", 0.33, "", "Ch. 4.2, Fig. 4.8"),
    "st_net": ("Strouhal number, net work, below the limit", 0.4, "", "Ch. 4.2, Fig. 4.8"),
    "st_high": ("Strouhal number beyond the limit (both)", 0.5, "", "Ch. 4.2, Fig. 4.8"),
    "t_steady": ("time from rest to steady state, efficient gaits (longest)", 30.0, "s",
                 "Ch. 5 intro ('up to thirty seconds')"),
    "recovery": ("transport economy with / without energy recovery, below the limit", 10.0, "x",
                 "Ch. 4.3.3"),
    "acc_avg": ("acceleration: average over 1.5 s", 0.76, "m/s^2", "Table 5.1"),
    "acc_spread": ("acceleration: average, spread over 10 runs", (0.75, 0.77), "m/s^2", "Ch. 5.3.1"),
    "acc_peak": ("acceleration: peak", 2.8, "m/s^2", "Table 5.1"),
    "acc_vpeak": ("acceleration: peak velocity", 1.15, "m/s", "Table 5.1"),
    "acc_pavg": ("acceleration: average power (sum over joints)", 18.0, "W", "Table 5.1"),
    "acc_ppeak": ("acceleration: peak power (sum over joints)", 42.0, "W", "Table 5.1"),
    "acc_wl": ("acceleration: wavelength over the runs", (1.3, 1.4), "m", "Ch. 5.3.1, Fig. 5.2"),
    "acc_ramp": ("acceleration: ramp times over the runs", (0.77, 1.0), "s", "Ch. 5.3.1, Fig. 5.2"),
    "acc_steady": ("acceleration gait's steady speed", 1.03, "m/s", "Ch. 5.3.2"),
    "acc_specific": ("acceleration: specific power (average power / swimmer mass)", 4.6, "W/kg",
                     "Ch. 5.3.2 (18 W / 3.9 kg, Table 5.1)"),
    "acc_top4": ("acceleration: share of the absolute joint work in the 4 busiest of 9 joints",
                 80.0, "%", "Ch. 5.3.2, Fig. 5.5"),
}
