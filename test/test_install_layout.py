"""The ament layout that ``ros2 run swimmer_ros <node>`` needs, found as ros2run finds it.

``ros2 run PKG EXE`` runs ``get_package_prefix(PKG)/lib/PKG/EXE``; ``ros2 launch`` reads
``get_package_share_directory(PKG)/launch``. Checked on a layout written into a temporary
prefix, and on the install ``bash dev.sh`` made (``SWIMMER_DEV_PREFIX``, as in CI).
"""
from __future__ import annotations

import os
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from swimmer_ros.ament_layout import PACKAGE, console_scripts, lay_out

NODES = ("plant", "gait_generator", "speed_controller", "navigator", "graph", "recorder",
         "replayer")


def _lookup(prefix: Path) -> subprocess.CompletedProcess:
    """What ros2run / ros2launch look up, with only ``prefix`` on AMENT_PREFIX_PATH."""
    code = ("from ament_index_python.packages import get_package_prefix as p, "
            "get_package_share_directory as s; "
            f"print(p('{PACKAGE}')); print(s('{PACKAGE}'))")
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          env={**os.environ, "AMENT_PREFIX_PATH": str(prefix)}, timeout=60)


def _check_layout(prefix: Path) -> None:
    found = _lookup(prefix)
    assert found.returncode == 0, found.stderr
    assert found.stdout.split() == [str(prefix), str(prefix / "share" / PACKAGE)]
    share = prefix / "share" / PACKAGE
    assert ET.parse(share / "package.xml").getroot().findtext("name") == PACKAGE
    assert (share / "launch" / "swimmer.launch.py").is_file()
    assert (share / "config" / "nodes.yaml").is_file()
    for exe in NODES:
        path = prefix / "lib" / PACKAGE / exe
        assert path.is_file() and os.access(path, os.X_OK), path


def test_the_layout_is_what_ros2_run_looks_up(tmp_path):
    assert set(NODES) <= set(console_scripts())
    prefix = tmp_path / "prefix"
    assert _lookup(prefix).returncode != 0          # nothing there yet
    lay_out(prefix, scripts_dir=Path(sys.executable).parent)
    lay_out(prefix, scripts_dir=Path(sys.executable).parent)   # again: idempotent
    _check_layout(prefix)


def test_the_executable_runs_the_node(tmp_path):
    """lib/swimmer_ros/plant is the node: a refused parameter is its one-line error."""
    prefix = tmp_path / "prefix"
    lay_out(prefix, scripts_dir=Path(sys.executable).parent)
    out = subprocess.run([str(prefix / "lib" / PACKAGE / "plant"), "--ros-args", "-p",
                          "real_time_factor:=-1.0"], capture_output=True, text=True, timeout=60)
    assert out.returncode == 2 and "real_time_factor out of range" in out.stderr, out.stderr
    assert "Traceback" not in out.stderr


@pytest.mark.skipif(not os.environ.get("SWIMMER_DEV_PREFIX"),
                    reason="checks the install bash dev.sh made (SWIMMER_DEV_PREFIX)")
def test_the_dev_sh_install_has_the_layout():
    _check_layout(Path(os.environ["SWIMMER_DEV_PREFIX"]))
