"""Study plans and the known start of the efficiency runs (studies.py), model readings
(readings.py) and the power measure of the efficiency objective."""
import json
import math
import re
from pathlib import Path

import numpy as np
import pytest

from swimmer_ros.errors import ParameterError
from swimmer_ros.gait_optimization.objectives import EfficiencyObjective
from swimmer_ros.gait_optimization.readings import READINGS, reading_params
from swimmer_ros.gait_optimization.reproduction_report import write_report
from swimmer_ros.gait_optimization.runs import RunSpec, optimize
from swimmer_ros.gait_optimization.studies import DEFAULT_BUDGETS, known_start, plan, starting
from swimmer_ros.gait_optimization.summary import sensitivity_rows
from swimmer_ros.physics.evaluate import STEADY_COLUMNS, steady_state
from swimmer_ros.physics.params import SwimmerParams

ACCEL_GAIT = {"gait": "acceleration", "period": 1.0, "ramp_time": 0.51, "wavelength": 1.309,
              "offset": 0.0, "nodes": [0.445, 0.311, 0.493, 0.596, 0.088],
              "spline_bc": "not-a-knot"}


def _finished(directory, doc):
    directory.mkdir(parents=True)
    (directory / "history.json").write_text(json.dumps(doc))
    (directory / "gait.yaml").write_text("gait: {}\n")


def _spec(speed=1.0, work="absolute", **changes):
    return RunSpec("efficiency", "spline-a", "pso", speed, work, 20, 5, 9001, **changes)


def test_known_start_is_the_best_acceleration_gait_at_its_period(tmp_path):
    assert known_start(_spec(), tmp_path) == ()                    # no acceleration runs yet
    _finished(tmp_path / "acceleration" / "run01", {"best_fitness": 0.70, "gait": {
        **ACCEL_GAIT, "wavelength": 2.0}, "problem": None})
    _finished(tmp_path / "acceleration" / "run02", {"best_fitness": 0.75, "gait": ACCEL_GAIT,
                                                    "problem": None})
    _finished(tmp_path / "acceleration" / "run03", {"best_fitness": 0.9, "gait": ACCEL_GAIT,
                                                    "problem": "penalized"})
    point = ((*ACCEL_GAIT["nodes"], 1.309, 1.0),)
    assert known_start(_spec(), tmp_path) == point
    assert known_start(_spec(0.1, "net"), tmp_path) == point
    assert known_start(RunSpec("efficiency", "exponential", "pso", 1.0, "absolute", 20, 5, 1),
                       tmp_path) == ()
    assert starting(_spec(), tmp_path / "run", tmp_path, "known").start == point
    assert starting(_spec(), tmp_path / "run", tmp_path, "random").start == ()
    with pytest.raises(ParameterError, match="start='seeded' is not one of known, random"):
        starting(_spec(), tmp_path / "run", tmp_path, "seeded")


def test_a_begun_run_keeps_the_start_its_spec_records(tmp_path):
    _finished(tmp_path / "acceleration" / "run01", {"best_fitness": 0.75, "gait": ACCEL_GAIT})
    spec = starting(_spec(), tmp_path / "run", tmp_path, "known")
    optimize(spec, tmp_path / "run", command="test")
    (tmp_path / "acceleration" / "run01" / "gait.yaml").unlink()   # the source is gone...
    again = starting(_spec(), tmp_path / "run", tmp_path, "known")
    assert again.start == spec.start and again.start                # ...the run keeps its start


def test_the_acceleration_gait_start_finds_a_cheap_1_m_s_gait(tmp_path):
    """The 1.0 m/s runs from a random start ended at 150-180 W; the acceleration gait's
    steady state swims 1.02 m/s on ~23 W."""
    _finished(tmp_path / "acceleration" / "run01", {"best_fitness": 0.75, "gait": ACCEL_GAIT})
    spec = starting(_spec(), tmp_path / "run", tmp_path, "known")
    doc = optimize(spec, tmp_path / "run", command="test")
    steady = doc["metrics"]["steady"]
    assert doc["problem"] is None and steady["speed"] >= 0.999 and steady["power_abs"] <= 25.0


def test_a_spec_written_before_readings_and_starts_reads_as_the_thesis_run():
    old = {k: v for k, v in _spec().to_dict().items() if k not in ("reading", "start", "steady")}
    spec = RunSpec.from_dict(old)
    assert (spec.reading, spec.start, spec.steady) == ("default", (), "thesis")
    with_start = _spec(start=[[0.1] * 5 + [1.3, 1.0]])
    assert RunSpec.from_dict(json.loads(json.dumps(with_start.to_dict()))) == with_start
    with pytest.raises(ParameterError, match="start points need algorithm 'pso'"):
        RunSpec("efficiency", "spline-a", "ga", 1.0, "absolute", 20, 5, 1, start=((0.1,) * 7,))
    with pytest.raises(ParameterError, match="reading='wet' is not one of default, link_frame"):
        _spec(reading="wet")


def test_sensitivity_plans_every_problem_under_every_reading_with_common_seeds():
    runs = dict(plan("sensitivity", DEFAULT_BUDGETS["sensitivity"]))
    assert len(runs) == 6 * len(READINGS)
    for reading in READINGS:
        for problem in ("exponential_v0.30", "spline-a_v0.70", "spline-a_net_v0.30",
                        "acceleration"):
            spec = runs[f"{reading}_{problem}"]
            assert spec.reading == reading and spec.start == ()
            assert spec.seed == runs[f"default_{problem}"].seed
    assert len({s.seed for s in runs.values()}) == 6


def test_each_reading_changes_the_model_it_names():
    default = SwimmerParams()
    assert reading_params("default") == default
    changed = {name: reading_params(name) for name in READINGS}
    assert changed["link_frame"].accel_perp == "link_frame"
    assert changed["strip"].lateral_drag == "strip"
    assert changed["rod"].inertia == "rod"
    assert changed["cm0"].moment_coefficient == 0.0
    assert changed["power_abs_total"] == default       # an objective option, not a model change


def test_total_power_lies_between_net_and_per_joint_power():
    rng = np.random.default_rng(4)
    space = EfficiencyObjective("spline-a", 0.3).space
    x = space.bounds.low + rng.random((12, space.dims)) * space.bounds.span * 0.5
    rows = steady_state(space.coefficients(x, SwimmerParams()))
    c = {n: rows[:, STEADY_COLUMNS.index(n)] for n in ("power_abs", "power_net", "power_abs_total")}
    assert np.all(c["power_abs_total"] <= c["power_abs"] * (1 + 1e-12))
    assert np.all(c["power_abs_total"] >= np.abs(c["power_net"]) * (1 - 1e-12))
    per_joint = EfficiencyObjective("spline-a", 0.3)
    total = EfficiencyObjective("spline-a", 0.3, power="total")
    ok = rows[:, STEADY_COLUMNS.index("speed")] >= 0.3
    assert ok.any()
    np.testing.assert_allclose(total.fitness_from(rows)[ok],
                               (rows[:, 0] / c["power_abs_total"])[ok])
    assert np.all(total.fitness_from(rows)[ok] >= per_joint.fitness_from(rows)[ok])
    with pytest.raises(ParameterError, match="power='sum' is not one of per_joint, total"):
        EfficiencyObjective("spline-a", 0.3, power="sum")


_RUN = {"spec": {"population": 4, "iterations": 2}, "provenance": {"compute_seconds": 1.0},
        "history": {"best_so_far": [0.5, 1.0]}, "problem": None}


def _sensitivity_doc(te_abs=None, te_net=None, accel=None, wavelength=2.0, frequency=0.8,
                     total=None):
    if accel is not None:
        return {**_RUN, "best_fitness": accel, "gait": {"wavelength": wavelength},
                "metrics": {"maneuver": {"accel_avg": accel}}}
    steady = {"speed": 0.3, "power_abs": 0.3 / te_abs if te_abs else 1.0,
              "power_abs_total": 0.3 / total if total else 1.0, "te_abs": te_abs,
              "te_net": te_net, "frequency": frequency}
    return {**_RUN, "best_fitness": 1.0, "gait": {"wavelength": wavelength},
            "metrics": {"steady": steady}}


def test_sensitivity_rows_read_each_reading_and_score_it_against_the_thesis(tmp_path):
    docs = {"cm0_exponential_v0.30": _sensitivity_doc(4.4), "cm0_exponential_v0.70":
            _sensitivity_doc(0.52), "cm0_spline-a_v0.30": _sensitivity_doc(2.0, frequency=0.7),
            "cm0_spline-a_net_v0.30": _sensitivity_doc(te_net=30.0),
            "cm0_acceleration": _sensitivity_doc(accel=0.38),
            "power_abs_total_exponential_v0.30": _sensitivity_doc(1.0, total=3.0)}
    rows = {r.reading: r for r in sensitivity_rows(docs, READINGS)}
    assert set(rows) == {"cm0", "power_abs_total"}          # readings without runs: no row
    cm0 = rows["cm0"]
    assert cm0.te_exp == (4.4, 0.52) and cm0.recovery == 15.0 and cm0.frequency_03 == 0.7
    assert np.isnan(cm0.te_spline[1]) and np.isnan(cm0.wavelength[1])
    assert cm0.misfit == pytest.approx((0.1 + 0.0 + 0.5 + 0.5) / 4)
    assert rows["power_abs_total"].te_exp[0] == pytest.approx(3.0)   # in its own power measure
    for name, doc in docs.items():
        _finished(tmp_path / "sensitivity" / name, doc)
    report = write_report(tmp_path, tmp_path / "r.md", tmp_path / "figures", command="test")
    text = report.read_text()
    assert "| cm0 | 4.4 | 0.52 | 2 | n/a | 15 | 2 / n/a | 0.7 | 0.38 | 0.28 |" in text
    assert "| power_abs_total (experiment) | 3 |" in text
    assert "Closest to the thesis's numbers among the readings: **cm0**" in text


def test_the_committed_report_links_only_committed_figures():
    """The #16 rename moved docs/figures/fig_4_4_parameterizations_relative.png but the report
    still wrote and linked the old spelling."""
    root = Path(__file__).resolve().parents[1] / "docs"
    names = re.findall(r"\]\(figures/([^)]+)\)", (root / "reproduction.md").read_text())
    assert names and [n for n in names if not (root / "figures" / n).is_file()] == []


def test_a_periodic_run_reports_its_gait_s_time_from_rest_by_the_thesis_rule():
    """The periodic solver starts nothing from rest (t_steady NaN); the report's "time from
    rest to steady state" row then comes from the gait under the thesis's 1 % rule."""
    import json

    from swimmer_ros.gait_optimization.summary import efficiency_rows
    from swimmer_ros.resources import config_path

    run = config_path("gait_table.yaml").parents[1] / "studies" / "efficiency" / "absolute_v0.30"
    doc = json.loads((run / "history.json").read_text())
    assert doc["spec"]["steady"] == "periodic" and math.isnan(doc["metrics"]["steady"]["t_steady"])
    (row,) = efficiency_rows({"absolute_v0.30": doc}, "absolute")
    assert 5.0 < row.t_steady < 120.0
