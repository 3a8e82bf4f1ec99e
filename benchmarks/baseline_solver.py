"""The periodic-orbit solver as it was before the monodromy Jacobian (issue #11), for the
benchmarks to time beside today's: not part of the package.

That solver (forward-difference Jacobian of the coarse period map, a 12-step pass closed to
1e-2, 64 steps a period, the trapezoid rule over |P_j|) is loaded from git at BASELINE_COMMIT
(its _kernel.py and _periodic.py, compiled into a cache under the system's temporary directory)
and swapped in for ``swimmer_ros.physics.evaluate``'s solver by ``baseline()``.
"""
from __future__ import annotations

import contextlib
import importlib.util
import subprocess
import sys
import tempfile
from pathlib import Path

from swimmer_ros.physics import evaluate
from swimmer_ros.physics.evaluate import SimSettings

BASELINE_COMMIT = "183d10ecc20c0cde36124f45b58c242a98a6c3df"
# Its settings: 64 steps a period, the rest as today's defaults name them.
BASELINE_SETTINGS = SimSettings(steps_per_cycle=64)
_PACKAGE = "_swimmer_baseline"


def _load():
    if f"{_PACKAGE}._periodic" in sys.modules:
        return sys.modules[f"{_PACKAGE}._periodic"]
    root = Path(__file__).resolve().parent.parent
    where = Path(tempfile.gettempdir()) / f"swimmer_baseline_{BASELINE_COMMIT[:12]}" / _PACKAGE
    where.mkdir(parents=True, exist_ok=True)
    for name in ("_kernel", "_periodic"):
        text = subprocess.run(["git", "-C", str(root), "show",
                               f"{BASELINE_COMMIT}:swimmer_ros/physics/{name}.py"],
                              check=True, capture_output=True, text=True).stdout
        text = text.replace("swimmer_ros.physics._kernel", f"{_PACKAGE}._kernel")
        path = where / f"{name}.py"
        if not path.exists() or path.read_text() != text:
            path.write_text(text)
    (where / "__init__.py").touch()
    sys.path.insert(0, str(where.parent))
    spec = importlib.util.find_spec(f"{_PACKAGE}._periodic")
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module
    spec.loader.exec_module(module)
    return module


@contextlib.contextmanager
def baseline():
    """Within: ``evaluate.limit_cycles`` (and everything above it) runs the baseline solver;
    pass it BASELINE_SETTINGS. The thesis rule is not affected."""
    saved = evaluate._periodic
    evaluate._periodic = _load()
    try:
        yield
    finally:
        evaluate._periodic = saved
