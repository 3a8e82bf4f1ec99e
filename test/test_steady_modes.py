"""The steady-state mode reaches every caller: `swimmer evaluate/optimize --steady`, RunSpec
(old run directories were run with the thesis rule), and the warm-started objective."""
import json

import numpy as np
import pytest

from swimmer_ros.cli.main import main
from swimmer_ros.errors import ParameterError
from swimmer_ros.gait_optimization.objectives import EfficiencyObjective
from swimmer_ros.gait_optimization.runs import RunSpec
from swimmer_ros.gait_optimization.warm import NearestCycles
from swimmer_ros.physics.evaluate import N_CYCLE, STEADY_COLUMNS, SimSettings

SLOW = ["--gait", "exponential", "--period", "2", "--amplitude", "0.002", "--exponent", "5",
        "--wavelength", "1.3", "--json"]


def test_evaluate_reports_the_orbit_by_default_and_the_thesis_rule_on_request(capsys):
    rows = {}
    for mode in ("periodic", "thesis"):
        assert main(["evaluate", *SLOW, "--steady", mode]) == 0
        rows[mode] = json.loads(capsys.readouterr().out)
    assert rows["periodic"]["status"] == rows["thesis"]["status"] == "limit_cycle"
    assert rows["periodic"]["residual"] <= SimSettings().orbit_tol and rows["periodic"]["t_steady"] is None
    assert rows["thesis"]["speed"] < 0.99 * rows["periodic"]["speed"]


def test_evaluate_refuses_a_bad_orbit_tolerance_by_name(capsys):
    assert main(["evaluate", *SLOW, "--orbit-tol", "1"]) == 2
    err = capsys.readouterr().err
    assert "orbit_tol=1.0 is outside" in err and "Traceback" not in err


def test_optimize_records_the_mode_and_old_specs_read_as_thesis(tmp_path):
    out = tmp_path / "run"
    assert main(["optimize", "--speed", "0.3", "--population", "4", "--iterations", "2",
                 "--no-progress", "--steady", "thesis", "--out", str(out)]) == 0
    spec = json.loads((out / "spec.json").read_text())
    assert spec["steady"] == "thesis"
    history = json.loads((out / "history.json").read_text())
    assert "cycles" in history["metrics"]["steady"] and history["metrics"]["steady"]["t_steady"] > 0
    del spec["steady"]                       # as written before the periodic solver existed
    assert RunSpec.from_dict(spec).steady == "thesis"
    assert RunSpec("efficiency", "spline-a", "pso", 0.3, "absolute", 4, 2, 1).steady == "periodic"


def test_warm_started_objective_scores_like_a_cold_one_for_less():
    cold = EfficiencyObjective("spline-a", 0.5)
    warm = EfficiencyObjective("spline-a", 0.5, warm_start=True)
    space = cold.space
    rng = np.random.default_rng(3)
    x = np.array(space.low) + rng.random((6, space.dims)) * (np.array(space.high) - np.array(space.low))
    moved = np.clip(x + 0.002 * (np.array(space.high) - np.array(space.low)), space.low, space.high)
    warm.details(x)                                         # remembers these limit cycles
    cycles = warm.details(moved)[:, 11]
    np.testing.assert_allclose(warm.details(moved)[:, :3], cold.details(moved)[:, :3], rtol=1e-6)
    assert cycles.mean() < cold.details(moved)[:, 11].mean()
    with pytest.raises(ParameterError, match="warm_start needs settings.steady='periodic'"):
        EfficiencyObjective("spline-a", 0.5, settings=SimSettings(steady="thesis"), warm_start=True)


def test_nearest_cycles_hands_out_the_nearest_converged_cycle_within_the_radius():
    warm = NearestCycles([0.0, 0.0], [1.0, 2.0], radius=0.25)
    assert np.isnan(warm.guess(np.zeros((2, 2)))).all()          # nothing kept yet
    rows = np.zeros((3, len(STEADY_COLUMNS)))
    rows[:2, STEADY_COLUMNS.index("converged")] = 1.0            # the third did not converge
    cycles = np.arange(3.0 * N_CYCLE).reshape(3, N_CYCLE)
    warm.keep(np.array([[0.1, 0.2], [0.9, 1.8], [0.5, 1.0]]), rows, cycles)
    got = warm.guess(np.array([[0.12, 0.22], [0.85, 1.9], [0.5, 1.0], [0.5, 0.2]]))
    np.testing.assert_array_equal(got[0], cycles[0])
    np.testing.assert_array_equal(got[1], cycles[1])
    assert np.isnan(got[2]).all() and np.isnan(got[3]).all()   # unconverged / too far
