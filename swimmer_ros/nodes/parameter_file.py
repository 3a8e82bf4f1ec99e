"""config/nodes.yaml, generated from the nodes' parameter specs (so it cannot drift from them).

``python -m swimmer_ros.nodes.parameter_file`` rewrites the file; ``--check`` only compares
and exits 1 when it differs (the test suite does the same). The gait table (``gait_table.*``)
has no defaults and comes from its own file.
"""
from __future__ import annotations

import argparse
import sys
from collections.abc import Callable, Iterable
from pathlib import Path

import yaml

from swimmer_ros.nodes import gait_generator, navigator, plant, speed_controller
from swimmer_ros.nodes.parameters import Spec

NODES: dict[str, Callable[[], list[Spec]]] = {
    "plant": plant.parameter_specs,
    "gait_generator": gait_generator.parameter_specs,
    "speed_controller": speed_controller.parameter_specs,
    "navigator": navigator.parameter_specs,
}
SOURCE = Path(__file__).resolve().parents[2] / "config" / "nodes.yaml"

_HEADER = """\
# Parameters of the swimmer's four nodes (ROS 2 parameter-file layout), the defaults.
# Generated from the parameters' declarations by `python -m swimmer_ros.nodes.parameter_file`:
# change a default, range or description there, not here.
# The gait table (gait_table.*) comes from its own file, config/gait_table.yaml.
# (start-up) marks read-only parameters: a running node refuses to change them.
/**:
  ros__parameters:
    use_sim_time: true  # the plant publishes /clock
"""


def _scalar(value: object) -> str:
    """YAML both PyYAML and ROS read back as the same type (floats keep their point)."""
    return yaml.safe_dump(value, default_flow_style=True).removesuffix("\n...\n").strip()


def _line(spec: Spec) -> str:
    notes = [spec.description]
    if spec.constraints:
        notes.append(f"in {spec.constraints}")
    text = "; ".join(notes) + (" (start-up)" if spec.read_only else "")
    return f"    {spec.name}: {_scalar(spec.default)}  # {text}"


def _section(node: str, specs: Iterable[Spec]) -> str:
    lines = [_line(s) for s in specs if not s.name.startswith("gait_table.")]
    return "\n".join([f"{node}:", "  ros__parameters:", *lines]) + "\n"


def render() -> str:
    """The text of config/nodes.yaml."""
    return "\n".join([_HEADER, *(_section(node, specs()) for node, specs in NODES.items())])


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m swimmer_ros.nodes.parameter_file",
                                     description=__doc__.splitlines()[0])
    parser.add_argument("--output", type=Path, default=SOURCE, help="file to write or check")
    parser.add_argument("--check", action="store_true",
                        help="only compare; exit 1 if the file differs from the declarations")
    args = parser.parse_args(argv)
    text = render()
    if args.check:
        current = args.output.read_text() if args.output.is_file() else ""
        if current != text:
            print(f"{args.output} is out of date: run python -m swimmer_ros.nodes.parameter_file",
                  file=sys.stderr)
            return 1
        return 0
    args.output.write_text(text)
    print(f"wrote {args.output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
