"""The thesis body with other joint limits, and the package's gait table labeled for such a
robot: what tests and benchmarks compare the plant's limits with (a robot's limits are part of
its identity, so the thesis table is refused for it as it stands; its efficient gaits are those
of the same body)."""
from __future__ import annotations

from dataclasses import replace
from pathlib import Path

from swimmer_ros.gaits.table import GaitTable
from swimmer_ros.resources import config_path
from swimmer_ros.robot.description import RobotDescription, default_robot


def thesis_with_limits(name: str, **limits: float) -> RobotDescription:
    """The thesis robot, named ``name``, with ``limits`` over its file's joint_limits."""
    doc = default_robot().document
    return RobotDescription.from_document({**doc, "name": name,
                                           "joint_limits": {**doc["joint_limits"], **limits}})


def relabelled_table(robot: RobotDescription, path: Path) -> Path:
    """config/gait_table.yaml, its provenance naming ``robot``, written to ``path``."""
    table = GaitTable.read_yaml(config_path("gait_table.yaml"))
    replace(table, provenance={**table.provenance, **robot.table_provenance()}).write_yaml(path)
    return path
