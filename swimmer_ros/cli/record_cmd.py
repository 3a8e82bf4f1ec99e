"""``swimmer record``: record topics to a rosbag2-compatible MCAP bag (like ``ros2 bag record``)."""
from __future__ import annotations

import argparse

from swimmer_ros.recording.writer import COMPRESSIONS, DEFAULT_CHUNK_SIZE

NAME = "record"
HELP = "record topics (or --all) to an MCAP bag directory until Ctrl-C or SIGTERM"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of the recorder (shared by ``swimmer record`` and the recorder node's main)."""
    parser.add_argument("topics", nargs="*", metavar="TOPIC", help="topics to record")
    parser.add_argument("-a", "--all", action="store_true",
                        help="record every topic, also those that appear later")
    parser.add_argument("-o", "--output", metavar="DIR",
                        help="bag directory to create (default rosbag2_<date>-<time>)")
    parser.add_argument("--include-hidden-topics", action="store_true",
                        help="with --all, also record hidden topics (a name part starting '_')")
    parser.add_argument("--compression", choices=sorted(COMPRESSIONS), default="zstd",
                        help="chunk compression (default zstd)")
    parser.add_argument("--chunk-size", type=int, default=DEFAULT_CHUNK_SIZE, metavar="BYTES",
                        help=f"uncompressed chunk size (default {DEFAULT_CHUNK_SIZE})")
    parser.add_argument("-b", "--max-bag-size", type=int, metavar="BYTES",
                        help="start a new file when the current one reaches this size")
    parser.add_argument("-d", "--max-bag-duration", type=float, metavar="SECONDS",
                        help="start a new file when the current one spans this long")
    parser.add_argument("--queue-depth", type=int, default=1000, metavar="N",
                        help="subscription queue per topic, absorbing bursts (default 1000)")
    parser.add_argument("--polling-interval", type=float, default=100.0, metavar="MS",
                        help="how often to look for new topics (default 100 ms)")
    parser.add_argument("--flush-interval", type=float, default=1.0, metavar="SECONDS",
                        help="close the open chunk this often, bounding the loss to a "
                             "SIGKILL (default 1 s)")


def run(args: argparse.Namespace) -> int:
    """Record until interrupted; prints the bag's path and message counts."""
    from swimmer_ros.nodes.recorder import run_recorder
    return run_recorder(args)
