"""Replayer node: republishes a recording through :class:`Player` with the recorded QoS.

One publisher per replayed topic (remappable), with the QoS the recorded
publishers offered (rosbag2's choice, :func:`playback_profile`); raw CDR is
published as recorded, never re-serialized. With ``--clock``, ``/clock`` carries
the recorded clock when the bag holds one, else the bag time at the rate asked
(:class:`Player`), so nodes with ``use_sim_time`` follow the recording. Playback
runs in its own thread; the file is only read.
"""
from __future__ import annotations

import sys
import threading
import time
from collections.abc import Mapping, Sequence
from typing import Any

import rclpy
from rclpy.duration import Duration
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from rclpy.signals import SignalHandlerOptions
from rosgraph_msgs.msg import Clock

from swimmer_ros.nodes import qos
from swimmer_ros.nodes.bag_nodes import message_class, node_main, stop_on_signals
from swimmer_ros.nodes.bag_options import REPLAY_HELP, ReplayOptions, add_replay_arguments
from swimmer_ros.recording.errors import RecordingError, RecordingOptionError
from swimmer_ros.recording.playback import CLOCK_TOPIC, PlaybackOptions, Player
from swimmer_ros.recording.qos import playback_profile
from swimmer_ros.recording.reader import RecordedMessage, RecordingReader


class ReplayerNode(Node):
    """Publishes the messages of ``reader`` at their recorded relative times.

    :param reader: an open recording (the caller closes it).
    :param options: rate, loop, start offset, /clock rate, delay.
    :param topics: topics to replay (default all); unknown names are refused.
    :param remap: recorded topic name -> published name.
    :param wait_for_subscribers_s: before playing, wait up to this long [s] until every
        replayed topic (and ``/clock``) has a subscriber.
    """

    def __init__(self, reader: RecordingReader, options: PlaybackOptions, *,
                 topics: Sequence[str] | None = None, remap: Mapping[str, str] | None = None,
                 wait_for_subscribers_s: float = 0.0, node_name: str = "swimmer_replayer",
                 **node_kwargs: Any) -> None:
        super().__init__(node_name, **node_kwargs)
        self._wait_s = wait_for_subscribers_s
        remap = dict(remap or {})
        selected = sorted(reader.topics) if topics is None else list(topics)
        for name in [*selected, *remap]:
            if name not in reader.topics:
                raise RecordingOptionError(f"topic {name} is not in the recording; it has "
                                           f"{sorted(reader.topics)}")
        self.player = Player(reader, options, self._publish, publish_clock=self._publish_clock,
                             topics=selected)
        self._topic_pubs = {}
        for name in self.player.topics:
            info = reader.topics[name]
            try:
                cls = message_class(info.type)
            except ImportError as exc:
                raise RecordingError(f"cannot replay {name}: {exc}") from None
            self._topic_pubs[name] = self.create_publisher(
                cls, remap.get(name, name), qos.to_rclpy_qos(playback_profile(info.offered_qos)))
        self._clock_pub = (self.create_publisher(Clock, CLOCK_TOPIC, qos.CLOCK)
                           if self.player.clock_source == "generated" else None)
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._play, name="replay", daemon=True)
        self.error: Exception | None = None

    def _publish(self, message: RecordedMessage) -> None:
        self._topic_pubs[message.topic].publish(message.data)

    def _publish_clock(self, bag_time_ns: int) -> None:
        assert self._clock_pub is not None
        msg = Clock()
        msg.clock.sec, msg.clock.nanosec = divmod(bag_time_ns, 1_000_000_000)
        self._clock_pub.publish(msg)

    def _wait_for_subscribers(self) -> None:
        pubs = [*self._topic_pubs.values(), *filter(None, [self._clock_pub])]
        deadline = time.monotonic() + self._wait_s
        while time.monotonic() < deadline and any(p.get_subscription_count() == 0 for p in pubs):
            if self._stop.wait(0.02):
                return

    def _play(self) -> None:
        try:
            self._wait_for_subscribers()
            self.player.run(self._stop)
        except Exception as exc:
            self.error = exc

    def start(self) -> None:
        """Start playing in a background thread."""
        self._thread.start()

    def stop(self) -> None:
        """Ask the playback to stop and wait for its thread."""
        self._stop.set()
        if self._thread.is_alive():
            self._thread.join()

    @property
    def done(self) -> bool:
        """Whether playback has ended (or failed, see :attr:`error`)."""
        return self._thread.ident is not None and not self._thread.is_alive()

    def wait_for_acked(self, timeout_s: float) -> None:
        """Wait until reliable subscribers acknowledged everything, at most ``timeout_s`` each."""
        for pub in self._topic_pubs.values():
            pub.wait_for_all_acked(Duration(seconds=timeout_s))


def run_replayer(options: ReplayOptions, ros_args: Sequence[str] | None = None) -> int:
    """Replay as ``options`` say, until the end (or forever with ``loop``) or SIGINT/SIGTERM."""
    o = options
    with RecordingReader(o.bag, recover=o.recover) as reader:
        stop, restore = stop_on_signals()
        rclpy.init(args=ros_args, signal_handler_options=SignalHandlerOptions.NO)
        try:
            node = ReplayerNode(reader, o.playback, topics=o.topics, remap=o.remap,
                                wait_for_subscribers_s=o.wait_for_subscribers_s)
            if o.playback.clock_hz and node.player.clock_source == "recorded":
                print(f"{CLOCK_TOPIC}: replaying the recorded clock (the rate "
                      f"{o.playback.clock_hz:g} Hz applies to recordings without one)",
                      file=sys.stderr)
            executor = SingleThreadedExecutor()
            executor.add_node(node)
            node.start()
            try:
                while not stop.is_set() and not node.done:
                    executor.spin_once(timeout_sec=0.05)
                node.stop()
                if o.wait_for_all_acked_s is not None:
                    node.wait_for_acked(o.wait_for_all_acked_s)
            finally:
                executor.shutdown()
                node.destroy_node()
        finally:
            restore()
            rclpy.try_shutdown()
        if node.error is not None:
            raise node.error
        print(f"replayed {node.player.published} messages from {o.bag}", file=sys.stderr)
    return 0


def main(args: list[str] | None = None) -> int:
    """Console entry point (``ros2 run swimmer_ros replayer FILE [options] [--ros-args ...]``)."""
    return node_main("replayer", REPLAY_HELP, add_replay_arguments,
                     lambda ns, ros_args: run_replayer(ReplayOptions.from_args(ns), ros_args),
                     args)


if __name__ == "__main__":
    sys.exit(main())
