"""Gait table: ROS parameter-file round trip, interpolation, and refusal of malformed tables."""
import numpy as np
import pytest
import yaml

from swimmer_ros.gaits.errors import GaitTableError
from swimmer_ros.gaits.table import GaitTable


def _table(**changes):
    k, nj = 4, 9
    values = dict(set_points=[0.0, 0.3, 0.7, 1.0],
                  profiles=np.linspace(0.05, 0.6, k * nj).reshape(k, nj),
                  wavelengths=[1.3, 1.3, 1.35, 1.32], anchor_speeds=[0.4, 0.6, 0.9, 1.0],
                  feedforward_speeds=[0.0, 0.2, 0.4], feedforward_frequencies=[0.0, 0.5, 1.0],
                  frequency_limit=1.0, provenance={"command": "swimmer study", "seed": "3"})
    values.update(changes)
    return GaitTable(**values)


def test_yaml_round_trip(tmp_path):
    table = _table()
    path = tmp_path / "table.yaml"
    table.write_yaml(path, header="made by a test")
    text = path.read_text()
    assert text.startswith("# made by a test")
    params = yaml.safe_load(text)["/**"]["ros__parameters"]
    assert all(isinstance(v, (int, float, str, list)) for v in params.values())
    back = GaitTable.read_yaml(path)
    np.testing.assert_array_equal(back.profiles, table.profiles)
    assert back.provenance == table.provenance


def test_interpolation_hits_anchors_and_stays_between_them():
    table = _table()
    np.testing.assert_allclose(table.amplitude(0.3), table.profiles[1])
    mid = table.amplitude(0.5)
    lo = np.minimum(table.profiles[1], table.profiles[2])
    hi = np.maximum(table.profiles[1], table.profiles[2])
    assert np.all(mid >= lo - 1e-12) and np.all(mid <= hi + 1e-12)
    np.testing.assert_allclose(table.amplitude(7.0), table.profiles[-1])   # clipped set point
    assert table.feedforward(0.3) == pytest.approx(0.75)
    assert table.feedforward(5.0) == 1.0


@pytest.mark.parametrize("changes,needle", [
    ({"set_points": [0.0, 0.5, 0.4, 1.0]}, "rise strictly"),
    ({"profiles": np.full((4, 9), 2.0)}, "profiles[0]=2 is outside"),
    ({"wavelengths": [1.3, 1.3, 5.0, 1.3]}, "wavelengths[2]=5"),
    ({"wavelengths": [1.3, 1.3]}, "wavelengths has 2 rows"),
    ({"feedforward_frequencies": [0.0, 0.5, 1.5]}, "feedforward_frequencies[2]=1.5"),
    ({"feedforward_frequencies": [0.0, 0.6, 0.5]}, "must not decrease"),
    ({"anchor_speeds": [0.4, float("nan"), 0.9, 1.0]}, "non-finite"),
])
def test_malformed_tables_are_refused(changes, needle):
    with pytest.raises(GaitTableError, match=None) as info:
        _table(**changes)
    assert needle in str(info.value)


@pytest.mark.parametrize("content,needle", [
    ("a: [unclosed", "not valid YAML"),
    ("- 1\n- 2\n", "expected a mapping"),
    ("node:\n  ros__parameters:\n    x: 1\n", "no section"),
    ("node:\n  ros__parameters:\n    gait_table.n_joints: 9\n", "gait_table.profiles is missing"),
])
def test_bad_files_are_refused_with_a_message(tmp_path, content, needle):
    path = tmp_path / "bad.yaml"
    path.write_text(content)
    with pytest.raises(GaitTableError) as info:
        GaitTable.read_yaml(path)
    assert needle in str(info.value)
