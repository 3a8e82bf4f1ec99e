"""Where the package's data files (config/*.yaml) are, in a source checkout or installed."""
from __future__ import annotations

import sys
from pathlib import Path

from swimmer_ros.errors import SwimmerError

PACKAGE = "swimmer_ros"


def config_path(name: str) -> Path:
    """Path of ``config/<name>``: the checkout's own, else ``<prefix>/share/swimmer_ros/config``
    (pip data_files), else the ament index's share directory (colcon / ros2 installs)."""
    candidates = [Path(__file__).resolve().parents[1] / "config" / name,
                  Path(sys.prefix) / "share" / PACKAGE / "config" / name]
    try:
        from ament_index_python.packages import get_package_share_directory
        candidates.append(Path(get_package_share_directory(PACKAGE)) / "config" / name)
    except (ImportError, LookupError, OSError, ValueError):
        pass
    for path in candidates:
        if path.is_file():
            return path
    raise SwimmerError(f"config file {name!r} not found; looked in "
                       f"{', '.join(str(p.parent) for p in candidates)}")
