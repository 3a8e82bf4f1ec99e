"""Earlier periodic-orbit solvers, for the benchmarks to time beside today's: not part of the
package.

- "today" of issue #11, BASELINE_COMMIT: forward-difference Jacobian of the coarse period map,
  a 12-step pass closed to 1e-2, 64 steps a period, the trapezoid rule over |P_j|;
- PREVIOUS_COMMIT: the monodromy solver as it stood before the stage geometry (every
  right-hand side rebuilt every link's kinematics and the mass matrix); same settings and
  results as today's default, to rounding.

Each is loaded from git (its _kernel.py and _periodic.py, compiled into a cache under the
system's temporary directory) and swapped in for ``swimmer_ros.physics.evaluate``'s solver by
``baseline(commit)``. Columns added to STEADY_COLUMNS since come back NaN.
"""
from __future__ import annotations

import contextlib
import importlib.util
import subprocess
import sys
import tempfile
from pathlib import Path
from types import SimpleNamespace

import numpy as np

from swimmer_ros.physics import evaluate
from swimmer_ros.physics.evaluate import STEADY_COLUMNS, SimSettings

BASELINE_COMMIT = "183d10ecc20c0cde36124f45b58c242a98a6c3df"
PREVIOUS_COMMIT = "8fe55de9fea396856302e97e1b34fd5b27bf621a"
# Its settings: 64 steps a period, the rest as today's defaults name them.
BASELINE_SETTINGS = SimSettings(steps_per_cycle=64)


def _load(commit: str):
    package = f"_swimmer_{commit[:12]}"
    if f"{package}._periodic" in sys.modules:
        return sys.modules[f"{package}._periodic"]
    root = Path(__file__).resolve().parent.parent
    where = Path(tempfile.gettempdir()) / f"swimmer_baseline_{commit[:12]}" / package
    where.mkdir(parents=True, exist_ok=True)
    for name in ("_kernel", "_periodic"):
        text = subprocess.run(["git", "-C", str(root), "show",
                               f"{commit}:swimmer_ros/physics/{name}.py"],
                              check=True, capture_output=True, text=True).stdout
        text = text.replace("swimmer_ros.physics._kernel", f"{package}._kernel")
        path = where / f"{name}.py"
        if not path.exists() or path.read_text() != text:
            path.write_text(text)
    (where / "__init__.py").touch()
    if str(where.parent) not in sys.path:
        sys.path.insert(0, str(where.parent))
    spec = importlib.util.find_spec(f"{package}._periodic")
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module
    spec.loader.exec_module(module)
    return module


def _padded(module):
    """The module's periodic_batch with today's STEADY_COLUMNS (missing ones NaN)."""
    columns = module.STEADY_COLUMNS
    assert tuple(STEADY_COLUMNS[:len(columns)]) == tuple(columns), columns

    def periodic_batch(*args):
        rows, cycles = module.periodic_batch(*args)
        pad = np.full((rows.shape[0], len(STEADY_COLUMNS) - len(columns)), np.nan)
        return np.hstack([rows, pad]), cycles
    return SimpleNamespace(periodic_batch=periodic_batch, N_CYCLE=module.N_CYCLE)


@contextlib.contextmanager
def baseline(commit: str = BASELINE_COMMIT):
    """Within: ``evaluate.limit_cycles`` (and everything above it) runs the solver of
    ``commit``; pass it BASELINE_SETTINGS for BASELINE_COMMIT. The thesis rule is not
    affected."""
    saved = evaluate._periodic
    evaluate._periodic = _padded(_load(commit))
    try:
        yield
    finally:
        evaluate._periodic = saved
