"""``swimmer replay``: republish a recording with its timing and QoS (like ``ros2 bag play``)."""
from __future__ import annotations

import argparse

from swimmer_ros.recording.errors import RecordingOptionError

NAME = "replay"
HELP = "republish an MCAP file or bag directory with its original relative timing"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of the replayer (shared by ``swimmer replay`` and the replayer node's main)."""
    parser.add_argument("bag", metavar="FILE_OR_DIR", help="MCAP file or bag directory")
    parser.add_argument("-r", "--rate", type=float, default=1.0,
                        help="speed factor (default 1.0)")
    parser.add_argument("-l", "--loop", action="store_true", help="start over at the end")
    parser.add_argument("--start-offset", type=float, default=0.0, metavar="SECONDS",
                        help="skip this much of the recording's start")
    parser.add_argument("--topics", nargs="+", metavar="TOPIC", help="replay only these topics")
    parser.add_argument("-m", "--remap", action="append", default=[], metavar="FROM:=TO",
                        help="publish topic FROM as TO (repeatable)")
    parser.add_argument("--clock", nargs="?", type=float, const=40.0, default=0.0, metavar="HZ",
                        help="publish one /clock: the recorded one when the recording holds "
                             "/clock, else the bag time at HZ (default 40 Hz when given)")
    parser.add_argument("--delay", type=float, default=0.0, metavar="SECONDS",
                        help="wait this long after creating publishers before playing")
    parser.add_argument("--wait-for-subscribers", type=float, default=0.0, metavar="SECONDS",
                        help="before playing, wait up to this long until every replayed topic "
                             "has a subscriber")
    parser.add_argument("--wait-for-all-acked", type=float, metavar="MS",
                        help="at the end, wait up to MS for reliable subscribers to "
                             "acknowledge every message (default: do not wait)")
    parser.add_argument("--recover", action="store_true",
                        help="read the completed chunks of a file whose recorder was killed")


def parse_remaps(items: list[str]) -> dict[str, str]:
    """``{"/a": "/b"}`` from ``["/a:=/b"]``; a malformed item is refused, naming it."""
    remaps = {}
    for item in items:
        source, sep, target = item.partition(":=")
        if not sep or not source or not target:
            raise RecordingOptionError(f"--remap {item!r} is not of the form FROM:=TO")
        remaps[source] = target
    return remaps


def run(args: argparse.Namespace) -> int:
    """Replay until the end (or forever with --loop) or until interrupted."""
    from swimmer_ros.nodes.replayer import run_replayer
    return run_replayer(args)
