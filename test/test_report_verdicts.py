"""The reproduction report's verdicts: band counts, the one failure rule, Table 5.1 like for like."""
import copy
import json
from pathlib import Path

import numpy as np
import pytest

from swimmer_ros.gait_optimization.objectives import MANEUVER_TIME
from swimmer_ros.gait_optimization.reproduction_report import _difference, _Values
from swimmer_ros.gait_optimization.summary import (
    efficiency_rows,
    failure,
    in_band,
    joint_work_shares,
    like_ramp,
)
from swimmer_ros.gait_optimization.table_builder import study_docs
from swimmer_ros.gaits.families import gait_from_dict
from swimmer_ros.physics.evaluate import maneuver_metrics, simulate

STUDIES = Path(__file__).resolve().parents[1] / "studies"


def _doc(work="absolute", v=1.0, fitness=0.01, te=0.01, speed=1.0):
    return {"spec": {"work": work, "desired_speed": v, "objective": "efficiency"},
            "best_fitness": fitness,
            "metrics": {"steady": {"te_abs": te, "te_net": te, "speed": speed}}}


@pytest.mark.parametrize("values, verdict", [
    ([1.31, 1.4, 1.3], "agrees: 3 of 3 runs in 1.3-1.4"),
    ([1.12, 1.35, 3.0], "partly: 1 of 3 runs in 1.3-1.4"),
    ([1.42, 1.52, 1.48], "disagrees: 0 of 3 runs in 1.3-1.4"),
])
def test_a_band_verdict_counts_values_inside_not_overlap(values, verdict):
    assert in_band(values, (1.3, 1.4), "runs") == verdict
    assert _difference(_Values(tuple(values), "runs"), (1.3, 1.4)) == verdict


def test_a_number_against_a_number_gives_the_signed_gap():
    assert _difference(0.418, 0.5) == "-0.082 (-16 %)"
    assert _difference(0.4, 0.4) == "equal"
    assert _difference(_Values((), "runs"), (1.3, 1.4)) == "not computed (no runs)"


def test_failure_is_penalised_fitness_or_a_run_the_acceleration_gait_dominates():
    accel = _doc(te=0.044, speed=1.02)
    assert failure(_doc(te=0.0069), accel).startswith("local optimum")
    assert failure(_doc(fitness=-3.0, te=0.05), accel).startswith("short of its desired speed")
    assert failure(_doc(te=0.05), accel) == ""
    assert failure(_doc(v=1.1, te=0.0069), accel) == ""     # faster than the acceleration gait
    assert failure(_doc(te=0.0069), None) == ""


def test_failed_runs_are_marked_in_the_efficiency_rows():
    slow, stuck = _doc(v=0.5, te=0.9), _doc(v=1.0, te=0.007)
    for d in (slow, stuck):
        d["metrics"]["steady"].update(speed=d["spec"]["desired_speed"], frequency=1.0,
                                      strouhal=0.4, t_steady=3.0)
    docs = {"a": slow, "b": stuck}
    gait = json.loads(json.dumps(study_docs(STUDIES, "efficiency")["absolute_v0.50"]))
    for d in docs.values():
        d.update(gait=gait["gait"], history=gait["history"])
    rows = efficiency_rows(docs, "absolute", _doc(te=0.044, speed=1.02))
    assert [bool(r.failed) for r in rows] == [False, True]


def test_like_ramp_keeps_the_runs_with_a_ramp_in_the_thesis_range():
    docs = {f"run{k}": {"gait": {"ramp_time": r}} for k, r in enumerate((0.5, 0.77, 0.9, 1.0))}
    assert sorted(like_ramp(docs)) == ["run1", "run2", "run3"]


def test_joint_work_shares_are_of_the_stored_manoeuvre():
    doc = copy.deepcopy(study_docs(STUDIES, "acceleration")["run03"])
    shares = joint_work_shares(doc)
    assert shares.shape == (9,) and np.all(shares >= 0) and shares.sum() == pytest.approx(1.0)
    # The simulated maneuver is the run's own: the same average power as its stored metrics.
    gait = gait_from_dict(doc["gait"])
    traj = simulate([gait], MANEUVER_TIME + gait.period / 64)[0]
    m = maneuver_metrics(traj, MANEUVER_TIME)
    assert m["window_power_avg"] == pytest.approx(doc["metrics"]["maneuver"]["window_power_avg"],
                                                  rel=1e-6)
