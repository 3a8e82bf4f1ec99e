"""What the recorder and the replayer nodes share: their console entry point, SIGINT and
SIGTERM as an event, and message classes by type name."""
from __future__ import annotations

import argparse
import importlib
import signal
import sys
import threading
from collections.abc import Callable, Sequence

from rclpy.executors import ExternalShutdownException

from swimmer_ros.recording.errors import RecordingError


def message_class(type_name: str) -> type:
    """The Python class of ``pkg/msg/Type``; raises ``ImportError`` when it is not installed."""
    package, _, name = type_name.rpartition("/")
    package = package.split("/", 1)[0]
    try:
        return getattr(importlib.import_module(f"{package}.msg"), name)
    except AttributeError:
        raise ImportError(f"{package}.msg has no message {name}") from None


def split_ros_args(argv: Sequence[str]) -> tuple[list[str], list[str]]:
    """``(options, ros_args)``: what precedes ``--ros-args`` (program name dropped), and the
    program name plus ``--ros-args ...`` for ``rclpy.init``. Unlike ``remove_ros_args`` this
    keeps options such as ``--remap /a:=/b`` that look like legacy remapping rules.
    """
    argv = list(argv)
    cut = argv.index("--ros-args") if "--ros-args" in argv else len(argv)
    return argv[1:cut], argv[:1] + argv[cut:]


def stop_on_signals() -> tuple[threading.Event, Callable[[], None]]:
    """An event that SIGINT and SIGTERM set, and a function restoring the previous handlers."""
    stop = threading.Event()
    previous = {sig: signal.signal(sig, lambda *_: stop.set())
                for sig in (signal.SIGINT, signal.SIGTERM)}

    def restore() -> None:
        for sig, handler in previous.items():
            signal.signal(sig, handler)
    return stop, restore


def node_main(prog: str, description: str,
              add_arguments: Callable[[argparse.ArgumentParser], None],
              run: Callable[[argparse.Namespace, list[str]], int],
              args: Sequence[str] | None) -> int:
    """A bag node's console entry point: its options before ``--ros-args``, ROS arguments
    after; ``run(options, ros_args)`` does the work. A bad bag or option is one line on
    stderr and status 2."""
    own, ros_args = split_ros_args(sys.argv if args is None else args)
    parser = argparse.ArgumentParser(prog=prog, description=description)
    add_arguments(parser)
    options = parser.parse_args(own)
    try:
        return run(options, ros_args)
    except (KeyboardInterrupt, ExternalShutdownException):
        return 130
    except RecordingError as exc:
        print(f"{prog}: error: {exc}", file=sys.stderr)
        return 2
