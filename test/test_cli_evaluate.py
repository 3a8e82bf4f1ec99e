"""``swimmer evaluate`` as a user runs it: JSON keys, batches, clear errors, no tracebacks."""
import json
import subprocess
import sys

import pytest

from swimmer_ros.cli.main import main

KEYS = {"speed", "power_abs", "power_net", "te_abs", "te_net", "strouhal"}   # t_steady: NaN on the orbit


def _run(capsys, *argv):
    code = main(list(argv))
    out = capsys.readouterr()
    return code, out.out, out.err


def test_fig26_gait_json(capsys):
    code, out, _ = _run(capsys, "evaluate", "--gait", "exponential", "--period", "1", "--amplitude",
                        "0.001", "--exponent", "7", "--wavelength", "1", "--json")
    assert code == 0
    row = json.loads(out)
    assert KEYS <= set(row)
    assert row["speed"] > 0.1 and row["te_abs"] == pytest.approx(row["speed"] / row["power_abs"])


def test_the_default_gait_is_fig26_with_its_5_s_ramp(capsys):
    _, out, _ = _run(capsys, "evaluate", "--json")
    assert json.loads(out)["gait"] == {"gait": "exponential", "period": 1.0, "ramp_time": 5.0,
                                       "wavelength": 1.0, "offset": 0.0, "amplitude": 0.001,
                                       "exponent": 7.0}
    _, out, _ = _run(capsys, "evaluate", "--gait", "spline", "--json")
    assert json.loads(out)["gait"]["ramp_time"] == 1.0


@pytest.mark.parametrize("option,value", [("--drag-coefficient", "1.0"),
                                          ("--added-mass-coefficient", "0.5"),
                                          ("--moment-coefficient", "0")])
def test_fluid_coefficients_reach_the_model(capsys, option, value):
    rows = []
    for argv in ((), (option, value)):
        _, out, _ = _run(capsys, "evaluate", "--gait", "spline", "--wavelength", "1.3", *argv,
                         "--json")
        rows.append(json.loads(out))
    assert rows[1]["speed"] != pytest.approx(rows[0]["speed"], rel=1e-3)


def test_acceleration_gait_reports_window_metrics(capsys):
    code, out, _ = _run(capsys, "evaluate", "--gait", "acceleration", "--nodes",
                        "0.3,0.2,0.5,0.4,0.6", "--wavelength", "1.3", "--json")
    row = json.loads(out)
    assert code == 0 and row["accel_avg"] > 0 and row["window_joint_power_peak"] > 0


def test_batch_matches_single_evaluations(tmp_path, capsys):
    lines = [{"gait": "spline", "period": 1, "wavelength": 1.32, "nodes": [0.05, 0.1, 0.2, 0.35, 0.5]},
             {"gait": "serpenoid", "amplitude": 0.2, "wavelength": 0.8}]
    path = tmp_path / "gaits.jsonl"
    path.write_text("\n".join(json.dumps(x) for x in lines) + "\n")
    code, out, _ = _run(capsys, "evaluate", "--batch", str(path))
    rows = [json.loads(x) for x in out.splitlines()]
    assert code == 0 and len(rows) == 2
    code, out, _ = _run(capsys, "evaluate", "--gait", "serpenoid", "--amplitude", "0.2",
                        "--wavelength", "0.8", "--json")
    assert json.loads(out)["speed"] == rows[1]["speed"]


@pytest.mark.parametrize("argv,needle", [
    (["--wavelength", "9"], "wavelength=9.0 m is outside [0.2, 3] m"),
    (["--gait", "spline", "--exponent", "3"], "--exponent does not apply"),
    (["--batch", "/no/such/file"], "cannot open"),
    (["--links", "1"], "n_links=1"),
    (["--tol", "0"], "tol=0.0"),
    (["--drag-coefficient", "-1"], "drag_coefficient=-1.0 is outside [0, 100]"),
    (["--moment-coefficient", "nan"], "moment_coefficient=nan"),
])
def test_bad_options_give_one_clear_line(capsys, argv, needle):
    code, _, err = _run(capsys, "evaluate", *argv)
    assert code == 2
    assert needle in err
    assert "Traceback" not in err


@pytest.mark.parametrize("content,needle", [
    ('{"gait": ["spline"]}\n', "line 1: gait=['spline'] is not one of"),
    ('{"gait": {"a": 1}}\n', "line 1: gait={'a': 1} is not one of"),
    ('[1, 2]\n', "line 1: expected an object"),
    (b'{"gait": "spline"}\n\xff\xfe\n', "line 2: not UTF-8 text"),
    ('{"gait": "spline", "nodes": [0.05, 9]}\n', "line 1: SplineA: nodes[1]=9.0"),
    ('{"gait": "spline"}\nnot json\n', "line 2: not valid JSON"),
    ('{"gait": "spline", "color": 3}\n', "line 1: unknown field(s) color"),
    ("\n", "no gaits"),
])
def test_bad_batch_lines_are_named(tmp_path, capsys, content, needle):
    path = tmp_path / "bad.jsonl"
    path.write_bytes(content if isinstance(content, bytes) else content.encode())
    code, out, err = _run(capsys, "evaluate", "--batch", str(path))
    assert code == 2 and needle in err and out == ""


def test_console_script_exits_nonzero_without_traceback():
    proc = subprocess.run([sys.executable, "-m", "swimmer_ros.cli.main", "evaluate", "--period", "9"],
                          capture_output=True, text=True)
    assert proc.returncode == 2
    assert "period=9.0 s is outside [1, 5] s" in proc.stderr and "Traceback" not in proc.stderr


DIVERGENT = ["--gait", "exponential", "--amplitude", "0.334", "--exponent", "9.03"]


def test_a_gait_beyond_the_joint_limit_is_refused_before_simulating(capsys):
    code, out, err = _run(capsys, "evaluate", *DIVERGENT)
    assert code == 2 and out == ""
    assert "exceeds max_joint_angle=2 rad; not simulated" in err and "Traceback" not in err


def test_refused_gaits_in_a_batch_carry_no_numbers(tmp_path, capsys):
    path = tmp_path / "gaits.jsonl"
    path.write_text('{"gait": "exponential", "amplitude": 0.334, "exponent": 9.03}\n'
                    '{"gait": "exponential"}\n')
    code, out, _ = _run(capsys, "evaluate", "--batch", str(path))
    refused, steady = (json.loads(line) for line in out.splitlines())
    assert code == 0 and refused["status"] == "joint_limit" and steady["status"] == "limit_cycle"
    assert all(refused[k] is None for k in KEYS) and "max_joint_angle" in refused["reason"]
    assert all(isinstance(steady[k], float) for k in KEYS)


def test_the_gait_yaml_optimize_writes_evaluates_again(tmp_path, capsys):
    out = tmp_path / "run"
    assert main(["optimize", "--speed", "0.3", "--population", "6", "--iterations", "3",
                 "--no-progress", "--out", str(out)]) in (0, 3)
    stored = json.loads((out / "history.json").read_text())["metrics"]["steady"]
    capsys.readouterr()
    code, text, _ = _run(capsys, "evaluate", "--gait-file", str(out / "gait.yaml"), "--json")
    row = json.loads(text)
    assert code == 0 and row["speed"] == stored["speed"] and row["te_abs"] == stored["te_abs"]
    gait_json = tmp_path / "gait.json"
    gait_json.write_text(json.dumps(row["gait"]))
    code, again, _ = _run(capsys, "evaluate", "--gait-file", str(gait_json), "--json")
    assert code == 0 and json.loads(again) == row


@pytest.mark.parametrize("content, needle", [
    ("gait: [1, 2]\n", "is not one of"), ("[1, 2]\n", "expected an object"),
    ("{", "not valid YAML"),
    ("gait: {gait: spline, nodes: [9]}\n", "nodes[0]=9.0"),
])
def test_a_bad_gait_file_is_one_line(tmp_path, capsys, content, needle):
    path = tmp_path / "gait.yaml"
    path.write_text(content)
    code, _, err = _run(capsys, "evaluate", "--gait-file", str(path))
    assert code == 2 and needle in err and "Traceback" not in err
